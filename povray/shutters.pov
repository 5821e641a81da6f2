// Wood shutters peeling on their louvre slats (Figure 9): two leaves of 20
// slats, each slat a surface of scenes/shutters.scene.
// `make shutters.png` (and shutters_close.png); PAINT=, BASE= as usual.
#version 3.7;
#include "peel.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/weathered.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/wood.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("shutters")
#declare Peel_Depth = 0.006;

global_settings { assumed_gamma 1.0 max_trace_level 8 }

#ifndef (Shutters_Close) #declare Shutters_Close = 0; #end
#if (Shutters_Close)
  camera { location <0.30, 0.52, -0.42> look_at <0.24, 0.62, 0> angle 42 right x * image_width / image_height }
  light_source { <-1.2, 1.6, -0.8> color rgb 1.5 area_light <0.15, 0, 0>, <0, 0.15, 0>, 3, 3 adaptive 0 }
  light_source { <1.5, 0.6, -1.5> color rgb 0.3 shadowless }
#else
  camera { location <0.49, 0.70, -2.75> look_at <0.49, 0.70, 0> angle 40 right x * image_width / image_height }
  light_source { <-1.5, 3.0, -3.0> color rgb 1.4 area_light <0.3, 0, 0>, <0, 0.3, 0>, 3, 3 adaptive 0 }
  light_source { <3.0, 1.0, -4.0> color rgb 0.3 shadowless }
#end
background { rgb <0.60, 0.66, 0.72> }

#declare Slat_Tilt = 38;
// one leaf: stiles and rails painted, 20 slats tilted like louvres; the
// slats are the surfaces named Prefix01 ... Prefix20 of shutters.inc
#macro Leaf(Prefix, X0)
  union {
    union {
      box { <0, 0, -0.01>, <0.04, 1.40, 0.04> }
      box { <0.42, 0, -0.01>, <0.46, 1.40, 0.04> }
      box { <0.04, 0, -0.01>, <0.42, 0.07, 0.04> }
      box { <0.04, 1.30, -0.01>, <0.42, 1.40, 0.04> }
      texture { Peel_Paint }
    }
    #for (i, 1, 20)
      object {
        shutters_Object(Peel_Index(shutters_Names, concat(Prefix, str(i, -2, 0))), Peel_Paint, Peel_Base, Peel_Underside)
        rotate x * Slat_Tilt translate <0.04, 0.08 + (i - 1) * 0.059, 0.01>
      }
    #end
    translate <X0, 0, 0>
  }
#end

Leaf("l", 0.0)
Leaf("r", 0.52)
// dark room behind the louvres, and the wall around
box { <-0.05, 0, 0.06>, <1.03, 1.40, 0.10> pigment { rgb 0.03 } }
box { <-2, -1, 0.10>, <3, 3, 0.3> pigment { rgb <0.72, 0.66, 0.58> } normal { granite 0.2 scale 0.05 } }
