// scenes/ball.scene: a painted ball on a floor, a sphere shape (make ball.png).
#version 3.7;
#include "peel.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/gloss.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/metal.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("ball")
global_settings { assumed_gamma 1.0 }
camera { location <0.25, 0.45, -0.7> look_at <0, 0.15, 0> angle 40 right x * image_width / image_height }
light_source { <-1.5, 2.5, -2.0> color rgb 1.3 area_light <0.3, 0, 0>, <0, 0.3, 0>, 3, 3 adaptive 0 }
light_source { <2.0, 1.0, -1.5> color rgb 0.35 shadowless }
background { rgb <0.5, 0.55, 0.6> }
plane { y, 0 pigment { rgb <0.35, 0.33, 0.3> } finish { diffuse 0.8 } }
// the sphere is about the origin: stood on the floor
object { ball_ball_Object(Peel_Paint, Peel_Base, Peel_Underside) translate y * 0.15 }
