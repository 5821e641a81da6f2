// Wood shutters peeling on their louvre slats (Figure 9): two leaves of 20
// slats, each slat a surface of scenes/shutters.scene.
// `make shutters.png` (and shutters_close.png); PAINT=, BASE= as usual.
#version 3.7;
// dark, dirty cracks and dirt along their lips (peel.inc, "Crevices")
#ifndef (Peel_Crevice) #declare Peel_Crevice = 0.85; #end
#ifndef (Peel_Lips) #declare Peel_Lips = 0.5; #end
// the reach of the crevices' darkening: wider from afar, where a crack is
// a pixel or two and must read as a dark line; up close the wood's grain
// shows in the wider openings
#ifndef (Shutters_Close) #declare Shutters_Close = 0; #end
#ifndef (Peel_Crevice_Radius) #declare Peel_Crevice_Radius = (Shutters_Close ? 0.003 : 0.005); #end
// dirt run down from every crack and opening, darkest on its lower lip
// (peel_flat.inc, "Runs")
#ifndef (Peel_Runs) #declare Peel_Runs = 0.6; #end
#include "peel.inc"
// the sun low and to the side (Peel_Daylight below), grazing the paint
// so its relief shows; brighter than daylight.inc's to keep the lit
// face's exposure (a sun at a lower angle to the face lights it less)
#ifndef (Shutters_Close) #declare Shutters_Close = 0; #end
#ifndef (Peel_Sun_Colour) #declare Peel_Sun_Colour = rgb <1.45, 1.36, 1.2> * (Shutters_Close ? 1.15 : 1.15); #end
#include "daylight.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/chalkblue.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/oldwood.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
// from afar the curls are specks that change the bounced light nowhere:
// tools/render.sh's radiosity pass (Peel_Rad_Pass) leaves them out, and
// parses in a fraction of the time; the bands have them
#ifndef (Shutters_Close) #declare Shutters_Close = 0; #end
#ifdef (Peel_Rad_Pass) #if (!Shutters_Close & Peel_Rad_Pass) #declare Peel_No_Curls = 1; #end #end
#include Peel_Inc("shutters")
// a slat 10 mm thick (its edge shows below each: edges.inc), its long
// arrises worn round (a 2 mm bead: the light catches them)
#declare Peel_Depth = 0.010;
#ifndef (Peel_Edge_Round) #declare Peel_Edge_Round = 0.002; #end

global_settings { assumed_gamma 1.0 max_trace_level 8 }

#ifndef (Shutters_Close) #declare Shutters_Close = 0; #end
#if (Shutters_Close)
  // the left leaf's lower slats, where the weather has peeled them most
  camera { location <0.30, 0.22, -0.42> look_at <0.24, 0.32, 0> angle 42 right x * image_width / image_height }
  Peel_Daylight(62, 30)
#else
  camera { location <0.49, 0.70, -2.75> look_at <0.49, 0.70, 0> angle 40 right x * image_width / image_height }
  // from afar a penumbra is a pixel or two: a 3 x 3 sun is enough
  #ifndef (Peel_Sun_Samples) #declare Peel_Sun_Samples = 3; #end
  Peel_Daylight(58, 32)
#end

// the frame's crazing finer than the door's: its stiles are 4 cm wide,
// and the slats' cracks run close along them
#ifndef (Peel_Crazed_Cell) #declare Peel_Crazed_Cell = 0.012; #end
#ifndef (Shutters_Close) #declare Shutters_Close = 0; #end
// up close the frame's hairlines fine (from afar a line a pixel wide)
#ifndef (Peel_Crazed_Width) #declare Peel_Crazed_Width = (Shutters_Close ? 0.015 : 0.045); #end
// from afar straighter and lighter: the wander and the contrast cost
// anti-aliasing samples the far view's budget has not got
#ifndef (Peel_Crazed_Wander) #declare Peel_Crazed_Wander = (Shutters_Close ? 0.3 : 0.1); #end
#ifndef (Peel_Crazed_Dark) #declare Peel_Crazed_Dark = (Shutters_Close ? 0.75 : 0.55); #end
#include "crazed.inc"
#include "edges.inc"
#declare Slat_Tilt = 38;
// the grain (and the brush marks) run along the slats: the materials' y
// turned onto x
#declare Slat_Paint = texture { Peel_Paint rotate z * 90 }
#declare Slat_Base = texture { Peel_Base rotate z * 90 }
// Each slat its own paint (weather.inc; a paint that reads it,
// chalkblue.inc, is included again for each): slats are replaced, sanded
// and touched up one by one, and each faces the sun at its own height, so
// one is faded chalky, the next a deeper blue from a later tin, a third
// greyer and dirtier along its lower edge; and each its own stretch of
// the paint's streaks (every slat alike read as one stamped sheet). The
// weather's foot and top across the slat (Up x: the paint is turned a
// quarter about z onto the slat after). Shutters_Weather 0: all alike.
#include "weather.inc"
#ifndef (Shutters_Weather) #declare Shutters_Weather = 1; #end
#declare Slat_Paint0 = texture { Peel_Paint }
#declare Slat_Rng = seed(1931);
#declare Slat_Tints = array[5] {rgb <0.16, 0.22, 0.3>, rgb <0.03, 0.06, 0.17>, rgb <0.11, 0.115, 0.12>,
                                rgb <0.05, 0.13, 0.16>, rgb <0.07, 0.1, 0.18>}
#macro Slat_Paint_Of(Height)
  #if (Shutters_Weather)
    #local Slat_Fade = 0.02 + 0.8 * pow(rand(Slat_Rng), 1.5);
    #local Slat_Tint = Slat_Tints[min(4, floor(5 * rand(Slat_Rng)))];
    #local Slat_TintW = 0.3 + 1.2 * rand(Slat_Rng);
    #local Slat_Dirt = 0.5 * rand(Slat_Rng);
    Peel_Weather_Set(Height, Slat_Fade, Slat_Tint, Slat_TintW, Slat_Dirt, 0,
                     <3.1 * rand(Slat_Rng), 2.3 * rand(Slat_Rng), 0.7 * rand(Slat_Rng)>, x)
    #include Peel_Paint_File
    #undef Peel_Weather
    texture { Peel_Paint rotate z * 90 }
  #else
    texture { Slat_Paint }
  #end
#end
// one leaf: stiles and rails painted, 20 slats tilted like louvres; the
// slats are the surfaces named Prefix01 ... Prefix20 of shutters.inc
#macro Leaf(Prefix, X0)
  union {
    // (the same paint as the slats, crazed with age along the stiles'
    // grain and the rails': crazed.inc)
    union {
      box { <0, 0, -0.01>, <0.04, 1.40, 0.04> }
      box { <0.42, 0, -0.01>, <0.46, 1.40, 0.04> }
      texture { Peel_Crazed(Peel_Paint, 1) }
    }
    union {
      box { <0.04, 0, -0.01>, <0.42, 0.07, 0.04> }
      box { <0.04, 1.30, -0.01>, <0.42, 1.40, 0.04> }
      texture { Peel_Crazed(Slat_Paint, 0) }
    }
    #for (i, 1, 20)
      object {
        #local Slat_I = Peel_Index(shutters_Names, concat(Prefix, str(i, -2, 0)));
        #local Slat_P = Slat_Paint_Of(shutters_Heights[Slat_I])
        union {
          shutters_Object(Slat_I, Slat_P, Slat_Base, Peel_Underside)
          Peel_Board_Edges(shutters_Widths[Slat_I], shutters_Heights[Slat_I], Peel_Depth, shutters_Masks[Slat_I], Slat_P, Slat_Base)
        }
        rotate x * Slat_Tilt translate <0.04, 0.08 + (i - 1) * 0.059, 0.01>
      }
    #end
    #declare Peel_Paint = texture { Slat_Paint0 }
    translate <X0, 0, 0>
  }
#end

Leaf("l", 0.0)
Leaf("r", 0.52)
// each leaf hangs on two strap hinges across its rails, their pintles
// driven into the wall (the right leaf's mirrored)
#include "hardware.inc"
#macro Shutter_Hinge(X, Y, Side)
  union {
    object { Peel_Strap_Hinge(0.30, 0.035) }
    object { Peel_Pintle(0.035) }
    cylinder { <-0.018, -0.035, -0.002>, <-0.018, -0.035, 0.11>, 0.006 texture { Peel_Iron } }
    scale <Side, 1, 1> translate <X, Y, -0.01>
  }
#end
#for (k, 0, 1)
  Shutter_Hinge(0.004, (k ? 1.35 : 0.035), 1)
  Shutter_Hinge(0.976, (k ? 1.35 : 0.035), -1)
#end
// behind the louvres, the window they close: a casement of old white-painted
// timber (frame, a mullion between the leaves, glazing bars) in the
// reveal, its panes dark glass that reflects the street and the sky, a
// net curtain dim behind them. What shows through the slats' gaps is
// that, lit by the sun and the sky through the gaps (a black void read as
// a hole in the picture); the rendered wall round it.
#declare Window_Paint = texture {
  pigment { bozo turbulence 0.5 scale <0.02, 0.2, 0.02>
    color_map { [0 rgb <0.42, 0.41, 0.37>] [1 rgb <0.52, 0.51, 0.47>] } }
  normal { bumps 0.05 scale 0.002 }
  finish { ambient 0 diffuse 0.8 }
}
#declare Window_Glass = texture {
  // a dim room behind the glass: a net curtain in folds of uneven width
  // (a fold's light side, its shade), its mesh, and darker where it
  // hangs away from the glass; lit a little from the room's other
  // windows (emission), the street and the sky in the glass
  pigment { average pigment_map {
    [3 gradient x triangle_wave turbulence <0.9, 0.15, 0> octaves 4 lambda 3 scale 0.055
       color_map { [0 rgb <0.012, 0.012, 0.011>] [0.35 rgb <0.035, 0.034, 0.031>] [0.5 rgb <0.07, 0.068, 0.062>] [1 rgb <0.02, 0.02, 0.018>] }]
    [1 bozo scale <0.12, 0.3, 0.12> color_map { [0 rgb 0.0] [1 rgb <0.09, 0.085, 0.078>] }]
    [1 cells scale 0.0025 color_map { [0 rgb 0.01] [1 rgb <0.06, 0.058, 0.052>] }]
  } }
  finish { ambient 0 emission 0.12 diffuse 0.35 specular 0.3 roughness 0.003
    reflection { 0.05, 0.4 falloff 3 } }
}
union {
  // the panes, then the frame round them and their bars
  box { <-0.05, 0, 0.085>, <1.03, 1.40, 0.09> texture { Window_Glass } }
  union {
    box { <-0.05, 0, 0.062>, <0.02, 1.40, 0.10> }      // the jambs
    box { <0.96, 0, 0.062>, <1.03, 1.40, 0.10> }
    box { <-0.05, 0, 0.062>, <1.03, 0.06, 0.10> }      // the sill rail and the head
    box { <-0.05, 1.34, 0.062>, <1.03, 1.40, 0.10> }
    box { <0.455, 0, 0.062>, <0.525, 1.40, 0.10> }     // the casements' meeting stiles
    #for (k, 1, 2)                                    // the glazing bars
      box { <-0.05, 0.06 + k * 0.427 - 0.012, 0.070>, <1.03, 0.06 + k * 0.427 + 0.012, 0.085> }
    #end
    box { <0.228, 0, 0.070>, <0.252, 1.40, 0.085> }
    box { <0.728, 0, 0.070>, <0.752, 1.40, 0.085> }
    texture { Window_Paint }
  }
}
box { <-2, -1, 0.10>, <3, 3, 0.3> texture { Peel_Render_Wall } }
// a sill of stone under the window, and the ground far below it
box { <-0.10, -0.06, -0.10>, <1.08, 0.0, 0.10> texture { Peel_Concrete } }
object { Peel_Ground(<-20, -20>, <20, 20>) translate -y * 1.0 }
