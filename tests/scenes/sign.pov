// Renders tests/scenes/sign.scene or sign_mm.scene (Declare=Peel_Unit=0.001
// for the millimetres): the same picture, lengths in either unit.
#version 3.7;
#include "peel.inc"
#include "materials/gloss.inc"
#include "materials/wood.inc"
#include "sign.inc"
global_settings { assumed_gamma 1.0 }
#declare M = 1 / Peel_Unit; // scene units per metre
camera { location <0.2, 0.1, -0.35> * M look_at <0.25, 0.2, 0> * M angle 50 right x * image_width / image_height }
light_source { <-0.6, 0.8, -0.5> * M color rgb 1.4 }
background { rgb 0.2 }
object { sign_board_Object(Peel_Paint, Peel_Base, Peel_Underside) }
