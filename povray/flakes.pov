// scenes/flakes.scene: a board of brittle paint, standing on the ground,
// the pieces that broke off lying in front of it (README, "Flakes").
// make flakes.png (PAINT=, BASE= as for the figures).
#version 3.7;
#include "peel.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/gloss.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/wood.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("flakes")
global_settings { assumed_gamma 1.0 }
camera { location <0.6, 0.95, -1.75> look_at <0.6, 0.36, 0> angle 52 right x * image_width / image_height }
light_source { <-1.2, 2.4, -2.2> color rgb 1.25 area_light <0.4, 0, 0>, <0, 0.4, 0>, 3, 3 adaptive 0 }
light_source { <2.5, 1.0, -2.0> color rgb 0.3 shadowless }
background { rgb <0.55, 0.6, 0.65> }
// the board stands 2 cm above the ground; the pieces lie on it (its y = 0
// is the board's y = -0.02)
#declare Flakes_Lift = 0.02;
union {
  object { flakes_Object(0, Peel_Paint, Peel_Base, Peel_Underside) }
  #ifdef (flakes_board_Flakes_Mesh) flakes_board_Flakes(-Flakes_Lift, Peel_Paint, Peel_Underside) #end
  translate y * Flakes_Lift
}
plane { y, 0 pigment { rgb <0.36, 0.35, 0.33> } normal { granite 0.2 scale 0.1 } finish { diffuse 0.8 } }
