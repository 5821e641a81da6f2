// tests/scenes/layers.scene in flat colours seen straight on, one pixel a
// mask pixel: the top layer red, layer 2 green, layer 3 blue, the base
// black (tests/e2e.sh checks where each shows). Declare Layers_Curls = 1
// for the curls.
#version 3.7;
#ifndef (Layers_Curls) #declare Layers_Curls = 0; #end
#if (!Layers_Curls) #declare Peel_No_Curls = 1; #end
#include "peel.inc"
#include "layers.inc"
global_settings { assumed_gamma 1.0 }
#macro Flat(C) texture { pigment { rgb C } finish { ambient 1 diffuse 0 } } #end
#declare T = array[4]
#declare T[0] = Flat(<1, 0, 0>);
#declare T[1] = Flat(<0, 1, 0>);
#declare T[2] = Flat(<0, 0, 1>);
#declare T[3] = Flat(<0, 0, 0>);
camera { orthographic location <0.3, 0.2, -1> direction z right x * 0.6 up y * 0.4 }
object { layers_board_Layered(T, Flat(<1, 1, 1>)) }
