// Large peels over a painted plaster wall (Figure 10).
// `make wall.png` (and wall_close.png); PAINT=, BASE= as usual.
#version 3.7;
#include "peel.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/weathered.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/plaster.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("wall")

global_settings { assumed_gamma 1.0 max_trace_level 8 }

#ifndef (Wall_Close) #declare Wall_Close = 0; #end
#if (Wall_Close)
  camera { location <1.55, 0.35, -0.65> look_at <1.62, 0.52, 0> angle 45 right x * image_width / image_height }
  light_source { <-1.5, 2.0, -1.0> color rgb 1.5 area_light <0.2, 0, 0>, <0, 0.2, 0>, 3, 3 adaptive 0 }
  light_source { <2.5, 0.5, -2.0> color rgb 0.25 shadowless }
#else
  camera { location <1.0, 0.75, -2.45> look_at <1.0, 0.75, 0> angle 46 right x * image_width / image_height }
  light_source { <-2.0, 3.0, -2.5> color rgb 1.4 area_light <0.4, 0, 0>, <0, 0.4, 0>, 3, 3 adaptive 0 }
  light_source { <3.5, 1.0, -3.0> color rgb 0.3 shadowless }
#end
background { rgb 0.5 }

object { wall_Object(Peel_Index(wall_Names, "wall"), Peel_Paint, Peel_Base, Peel_Underside) }
// the rest of the room: skirting board and floor
box { <-1, -0.12, -0.02>, <3, 0.0, 0.05> pigment { rgb <0.85, 0.84, 0.80> } finish { specular 0.2 } }
plane { y, -0.12 pigment { rgb <0.40, 0.30, 0.22> } }
