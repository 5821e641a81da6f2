// scenes/vase.scene: a painted vase, a mesh shape (make vase.png).
#version 3.7;
#include "peel.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/gloss.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/plaster.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("vase")
global_settings { assumed_gamma 1.0 }
camera { location <0.25, 0.42, -0.85> look_at <0, 0.17, 0> angle 36 right x * image_width / image_height }
light_source { <-1.2, 1.8, -1.4> color rgb 1.3 area_light <0.25, 0, 0>, <0, 0.25, 0>, 3, 3 adaptive 0 }
light_source { <1.5, 0.8, -1.2> color rgb 0.35 shadowless }
background { rgb <0.52, 0.55, 0.58> }
plane { y, 0 pigment { rgb <0.36, 0.33, 0.30> } finish { diffuse 0.8 } }
object { vase_vase_Object(Peel_Paint, Peel_Base, Peel_Underside) }
