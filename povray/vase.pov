// scenes/vase.scene: a painted vase, a mesh shape (make vase.png).
#version 3.7;
// dark, dirty cracks and dirt along their lips (peel.inc, "Crevices")
#ifndef (Peel_Crevice) #declare Peel_Crevice = 0.85; #end
#ifndef (Peel_Lips) #declare Peel_Lips = 0.5; #end
#include "peel.inc"
#include "daylight.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/rollerpaint.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/limeplaster.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("vase")
global_settings { assumed_gamma 1.0 }
camera { location <0.25, 0.42, -0.85> look_at <0, 0.17, 0> angle 36 right x * image_width / image_height }
Peel_Daylight(45, 38)
object { Peel_Ground(<-20, -20>, <20, 20>) }
object { vase_vase_Object(Peel_Paint, Peel_Base, Peel_Underside) }
