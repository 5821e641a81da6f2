// tests/scenes/tiny.scene's film, through frames.inc (Peel_Inc with
// Peel_Animate): peel-film's checks (tests/e2e/frames_run.sh, farm.sh).
#version 3.7;
#include "peel.inc"
#include "materials/primer.inc"
#include "materials/wood.inc"
#include Peel_Inc("tiny")
global_settings { assumed_gamma 1.0 }
camera { location <0.26, 0.1, -0.45> look_at <0.26, 0.1, 0> }
light_source { <-0.6, 0.8, -0.5> color rgb 1.4 }
background { rgb 0.2 }
object { tiny_a_Object(Peel_Paint, Peel_Base, Peel_Underside) }
object { tiny_b_Object(Peel_Paint, Peel_Base, Peel_Underside) translate <0.32, 0, 0> }
