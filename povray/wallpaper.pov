// The wall of paint over wallpaper over plaster (scenes/wallpaper.scene,
// docs/reference.md, "Layers"): the paint peels, the wallpaper shows in its openings,
// torn in its turn to the plaster. `make wallpaper.png` (and
// wallpaper_close.png); PAINT=, BASE= choose the top coat and the base.
#version 3.7;
// the lips' dirt on the curls where they turn up (peel.inc, "The curls"):
// a layered surface's flat top coat has none, but clean, the lifted paint
// tilted to the sun read as a pale rim round every lift
#ifndef (Peel_Lips) #declare Peel_Lips = 0.4; #end
// the top coat's stuck cracks drawn dark, as on the wall (peel_layered.inc)
#ifndef (Peel_Layers_Hairline) #declare Peel_Layers_Hairline = 1; #end
#ifndef (Wallpaper_Close) #declare Wallpaper_Close = 0; #end
// the thin cracks (the hairlines, the stuck cross-cracks) as even dark
// lines (peel_flat.inc, "Lines"): from afar about a pixel (2.6 mm), up close two mask pixels (1 mm each)
#ifndef (Peel_Line_Width) #declare Peel_Line_Width = (Wallpaper_Close ? 0.002 : 0.0026); #end
#ifndef (Peel_Line) #declare Peel_Line = 0.85; #end
#include "peel.inc"
#include "daylight.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/weathered.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/plaster.inc"; #end
#include "materials/wallpaper.inc"
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("wallpaper")

global_settings { assumed_gamma 1.0 max_trace_level 8 }

#ifndef (Wallpaper_Close) #declare Wallpaper_Close = 0; #end
#if (Wallpaper_Close)
  camera { location <1.55, 0.35, -0.65> look_at <1.62, 0.52, 0> angle 45 right x * image_width / image_height }
  Peel_Daylight(58, 30)
#else
  camera { location <1.0, 0.75, -2.45> look_at <1.0, 0.75, 0> angle 46 right x * image_width / image_height }
  Peel_Daylight(45, 38)
#end

// top coat, wallpaper, plaster
#declare Wallpaper_T = array[3]
#declare Wallpaper_T[0] = Peel_Paint;
// the paper with an older cream distemper left on it in patches, and a
// grey one before that (peel_layered.inc, "Older coats"; Wallpaper_Older 0: the
// paper alone)
#ifndef (Wallpaper_Older) #declare Wallpaper_Older = 1; #end
#if (Wallpaper_Older) #declare Wallpaper_T[1] = Peel_Older_Coats(Peel_Wallpaper_Paint, Peel_Old_Cream, Peel_Old_Distemper, 0.5, 0.02)
#else #declare Wallpaper_T[1] = Peel_Wallpaper_Paint; #end
#declare Wallpaper_T[2] = Peel_Base;
// the paper's torn edge where it has gone to the plaster (peel_layered.inc,
// "Edges between coats"; Wallpaper_Edges 0: none)
#ifndef (Wallpaper_Edges) #declare Wallpaper_Edges = 1; #end
#if (Wallpaper_Edges)
  #declare Peel_Layer_Edges = array[3];
  #declare Peel_Layer_Edges[1] = Peel_Wallpaper_Edge;
#end
object { wallpaper_Layered(Peel_Index(wallpaper_Names, "wall"), Wallpaper_T, Peel_Underside) }
// the rest of the room: more of the same wall round the simulated panel
// (its top coat over it, sound: a grey border of another texture read as
// a picture's mat), a painted skirting board along its foot with a
// rounded top, a floor of boards
box { <-3, 0, 0.0005>, <5, 4, 0.3> texture { Peel_Paint } }
#declare Wallpaper_Skirting = texture {
  pigment { average pigment_map {
    [3 bozo scale <0.3, 0.05, 0.05> color_map { [0 rgb <0.42, 0.40, 0.36>] [1 rgb <0.5, 0.48, 0.44>] }]
    // dust on its top, scuffs low on its face
    [1 gradient y scale 0.12 translate -y * 0.12 color_map { [0 rgb <0.2, 0.18, 0.15>] [0.3 rgb <0.46, 0.44, 0.4>] [0.9 rgb <0.46, 0.44, 0.4>] [1 rgb <0.3, 0.28, 0.24>] }]
  } }
  normal { bumps 0.05 scale <0.02, 0.003, 0.003> }
  finish { ambient 0.04 diffuse 0.8 specular 0.08 roughness 0.05 }
}
union {
  box { <-3, -0.12, -0.018>, <5, -0.006, 0.05> }
  cylinder { <-3, -0.006, -0.012>, <5, -0.006, -0.012>, 0.006 }
  box { <-3, -0.012, -0.012>, <5, 0.0, 0.05> }
  texture { Wallpaper_Skirting }
}
box { <-3, -0.22, -3>, <5, -0.12, 0.05>
  texture { pigment { gradient x scale 0.14 pigment_map {
    [0 wood turbulence 0.1 scale <0.02, 0.02, 1> rotate x * 90 color_map { [0 rgb <0.13, 0.08, 0.045>] [1 rgb <0.2, 0.13, 0.075>] }]
    [0.97 wood turbulence 0.1 scale <0.02, 0.02, 1> rotate x * 90 color_map { [0 rgb <0.13, 0.08, 0.045>] [1 rgb <0.2, 0.13, 0.075>] }]
    [0.97 rgb 0.02] [1 rgb 0.02] } }
  finish { ambient 0.04 diffuse 0.8 } } }
