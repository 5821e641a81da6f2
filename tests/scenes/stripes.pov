// The tiny scene's first surface painted in stripes, seen low and close:
// the curls carry the stripes they peeled from (their uvs are where the
// paint lay, peel.inc maps them with uv_mapping). Rendered by tests/e2e.sh.
#version 3.7;
#include "peel.inc"
#include "materials/wood.inc"
#include "tiny.inc"
global_settings { assumed_gamma 1.0 }
#declare Stripes = texture {
  pigment { gradient x color_map { [0.5 rgb <0.8, 0.1, 0.1>] [0.5 rgb <0.95, 0.95, 0.9>] } scale 0.01 }
  finish { diffuse 0.8 }
}
#declare Back = texture { pigment { rgb <0.6, 0.55, 0.5> } }
camera { location <0.15, 0.04, -0.12> look_at <0.15, 0.1, 0> angle 50 right x * image_width / image_height }
light_source { <-0.4, 0.6, -0.5> color rgb 1.3 }
light_source { <0.6, 0.2, -0.6> color rgb 0.4 shadowless }
background { rgb 0.2 }
object { tiny_a_Object(Stripes, Peel_Base, Back) }
