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
#declare Wallpaper_T[1] = Peel_Wallpaper_Paint;
#declare Wallpaper_T[2] = Peel_Base;
object { wallpaper_Layered(Peel_Index(wallpaper_Names, "wall"), Wallpaper_T, Peel_Underside) }
// the rest of the room: skirting board and floor
box { <-3, -0.12, 0.0005>, <5, 4, 0.3> texture { Peel_Render_Wall } }
box { <-3, -0.12, -0.02>, <5, 0.0, 0.05> texture { Peel_Render_Wall } }
object { Peel_Ground(<-20, -20>, <20, 20>) translate -y * 0.12 }
