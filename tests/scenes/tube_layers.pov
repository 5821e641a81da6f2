// tests/scenes/tube_layers.scene in flat colours: Declare=Tube_Mode=0 the
// surface's Object (the top layer over the base), 1 its Layered with the
// layer below in the base's colour (the same picture), 2 with the layer
// below in yellow.
#version 3.7;
#include "peel.inc"
#include "tubel.inc"
#ifndef (Tube_Mode) #declare Tube_Mode = 0; #end
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.15, -0.5> look_at <0, 0.15, 0> angle 40 }
background { rgb <0, 0, 1> }
#declare T_P = texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
#declare T_B = texture { pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }
#declare T_L = texture { pigment { rgb <1, 1, 0> } finish { ambient 1 diffuse 0 } }
#declare T_U = texture { pigment { rgb <0, 1, 0> } finish { ambient 1 diffuse 0 } }
#switch (Tube_Mode)
  #case (0) object { tubel_t_Object(T_P, T_B, T_U) } #break
  #case (1) #declare T_S = array[3] { T_P, T_B, T_B } object { tubel_t_Layered(T_S, T_U) } #break
  #else #declare T_S = array[3] { T_P, T_L, T_B } object { tubel_t_Layered(T_S, T_U) }
#end
