// scenes/vase.scene: a painted vase, a mesh shape (make vase.png).
#version 3.7;
// dark, dirty cracks and dirt along their lips (peel.inc, "Crevices")
#ifndef (Peel_Crevice) #declare Peel_Crevice = 0.85; #end
#ifndef (Peel_Lips) #declare Peel_Lips = 0.5; #end
// the lathe's chart closes round: no seam of broken pattern where it meets
// (peel.inc, "Seams")
#ifndef (Peel_Chart_Wraps) #declare Peel_Chart_Wraps = 1; #end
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
// The body is a lathe of 48 flat facets shaded with smooth normals: where
// the smooth shading still faces the sun, a facet's shadow ray can meet
// the next facet, and the terminator came out in ragged steps (the paint's
// speckle hid them before). So the body casts no shadow itself; a copy
// 1.5 % narrower (more than a facet's 0.2 mm sagitta at the belly, unseen,
// left out of the bounced light) casts the vase's, and the curls cast
// theirs as they are.
object { vase_vase_Object(Peel_Paint, Peel_Base, Peel_Underside) no_shadow }
union {
  object { vase_vase_Body scale <0.985, 1, 0.985> }
  #if (vase_vase_HasCurls) object { vase_vase_Curls } #end
  no_image no_reflection no_radiosity
}
