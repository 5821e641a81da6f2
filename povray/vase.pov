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
// the sun low from the left, across the camera's line (from over its
// shoulder the lit side filled the view and the pale paint, near white,
// showed no turning away from the sun where the shadow fell): the left lit,
// the right in the sky's shade, the shadow thrown to the right
Peel_Daylight(80, 32)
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
// The inside and the lip. The body is one sheet, so through the mouth its
// inside showed the outside's paint and cracks, lit as brightly. A copy 6 %
// narrower (its wall 5 mm thick at the rim) is the inside: bare, dusty
// plaster in the mouth's shade (the shadow copy above keeps the sun out
// but for the patch that falls in through the mouth); a rounded lip of the
// paint closes the gap between the two at the rim.
#declare Vase_Inside = texture {
  pigment { granite scale 0.004 color_map { [0 rgb <0.10, 0.095, 0.085>] [1 rgb <0.16, 0.15, 0.13>] } }
  normal { granite 0.1 scale 0.003 }
  finish { ambient 0 diffuse 0.7 }
}
// (no shadow of its own: the shadow copy, outside it, casts the mouth's)
object { vase_vase_Body scale <0.94, 1, 0.94> texture { Vase_Inside } no_shadow }
torus { 0.0796, 0.0026 scale <1, 0.8, 1> translate y * 0.36 texture { Peel_Paint } }
// where the foot meets the ground: the sky's light shut out in a thin dark
// ring round it (radiosity's samples, 6 near a point, miss so thin a gap;
// the lit left side stood on the ground with no contact at all)
disc { y * 0.0002, y, 0.074
  pigment { cylindrical scale 0.074
    color_map { [0 rgbt <0.03, 0.03, 0.03, 1>] [0.13 rgbt <0.03, 0.03, 0.03, 0.75>] [0.22 rgbt <0.02, 0.02, 0.02, 0.3>] [1 rgbt <0.02, 0.02, 0.02, 0.3>] } }
  finish { ambient 0 diffuse 0.8 }
  no_shadow no_radiosity }
