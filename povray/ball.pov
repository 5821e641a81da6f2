// scenes/ball.scene: a painted ball on a floor, a sphere shape (make ball.png).
#version 3.7;
#include "peel.inc"
#include "daylight.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/gloss.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/metal.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("ball")
global_settings { assumed_gamma 1.0 }
camera { location <0.25, 0.45, -0.7> look_at <0, 0.15, 0> angle 40 right x * image_width / image_height }
Peel_Daylight(45, 38)
object { Peel_Ground(<-20, -20>, <20, 20>) }
// the sphere is about the origin: stood on the floor
object { ball_ball_Object(Peel_Paint, Peel_Base, Peel_Underside) translate y * 0.15 }
