// scenes/plain.scene: a board with only a name and a size, the defaults'
// look. make plain.png (PAINT=, BASE= as for the figures).
#version 3.7;
#include "peel.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/gloss.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/wood.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("plain")
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 0.28, -1.25> look_at <0.5, 0.375, 0> angle 50 right x * image_width / image_height }
light_source { <-1.2, 2.0, -2.5> color rgb 1.25 area_light <0.4, 0, 0>, <0, 0.4, 0>, 3, 3 adaptive 0 }
light_source { <2.5, 0.8, -2.0> color rgb 0.3 shadowless }
background { rgb <0.55, 0.6, 0.65> }
object { plain_Object(0, Peel_Paint, Peel_Base, Peel_Underside) }
