// scenes/flakes.scene: a board of brittle paint, standing on the ground,
// the pieces that broke off lying in front of it (docs/reference.md, "Flakes").
// make flakes.png (PAINT=, BASE= as for the figures).
#version 3.7;
// dark, dirty cracks and dirt along their lips (peel.inc, "Crevices")
#ifndef (Peel_Crevice) #declare Peel_Crevice = 0.85; #end
#ifndef (Peel_Lips) #declare Peel_Lips = 0.5; #end
#include "peel.inc"
#include "daylight.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/chalkgreen.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/oldwood.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("flakes")
global_settings { assumed_gamma 1.0 }
camera { location <0.6, 0.95, -1.75> look_at <0.6, 0.36, 0> angle 52 right x * image_width / image_height }
Peel_Daylight(45, 38)
// the board stands 2 cm above the ground; the pieces lie on it (its y = 0
// is the board's y = -0.02)
#declare Flakes_Lift = 0.02;
union {
  object { flakes_Object(0, Peel_Paint, Peel_Base, Peel_Underside) }
  #ifdef (flakes_board_Flakes_Mesh) flakes_board_Flakes(-Flakes_Lift, Peel_Paint, Peel_Underside) #end
  translate y * Flakes_Lift
}
object { Peel_Ground(<-20, -20>, <20, 20>) }
