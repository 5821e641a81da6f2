// Renders tests/scenes/tiny.scene for the image regression test.
#version 3.7;
#include "peel.inc"
#include "materials/primer.inc"
#include "materials/wood.inc"
#include "tiny.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0.26, 0.02, -0.32> look_at <0.26, 0.1, 0> angle 55 right x * image_width / image_height }
light_source { <-0.6, 0.8, -0.5> color rgb 1.4 }
light_source { <1.0, 0.3, -1.0> color rgb 0.3 shadowless }
background { rgb 0.2 }
object { tiny_a_Object(Peel_Paint, Peel_Base, Peel_Underside) }
object { tiny_b_Object(Peel_Paint, Peel_Base, Peel_Underside) translate <0.32, 0, 0> }
