// scenes/ball.scene: a painted ball on a floor, a sphere shape (make ball.png).
#version 3.7;
// dark, dirty cracks and dirt along their lips (peel.inc, "Crevices")
#ifndef (Peel_Crevice) #declare Peel_Crevice = 0.85; #end
#ifndef (Peel_Lips) #declare Peel_Lips = 0.5; #end
#include "peel.inc"
#include "daylight.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/rollerpaint.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/rust.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("ball")
global_settings { assumed_gamma 1.0 }
camera { location <0.25, 0.45, -0.7> look_at <0, 0.15, 0> angle 40 right x * image_width / image_height }
// the sun low from the left, across the camera's line (from over its
// shoulder the lit side filled the view and the pale paint, near white,
// showed no turning away from the sun where the shadow fell): the left lit,
// the right in the sky's shade, the shadow thrown to the right
Peel_Daylight(80, 32)
object { Peel_Ground(<-20, -20>, <20, 20>) }
// the sphere is about the origin: stood on the floor
object { ball_ball_Object(Peel_Paint, Peel_Base, Peel_Underside) translate y * 0.15 }
