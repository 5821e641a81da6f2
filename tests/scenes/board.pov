// tests/scenes/board.scene, one surface: Declare=Board_Mesh=1 the mesh
// shape's, else the plane's; flat colours, lit, seen square on. With
// Declare=Board_Layered=1, board_layers.scene's (simulated with --prefix
// board) through the _Layered macros.
#version 3.7;
#include "peel.inc"
#include "board.inc"
#ifndef (Board_Mesh) #declare Board_Mesh = 0; #end
#ifndef (Board_Layered) #declare Board_Layered = 0; #end
global_settings { assumed_gamma 1.0 }
camera { location <0.15, 0.1, -0.4> look_at <0.15, 0.1, 0> angle 45 right x * image_width / image_height }
light_source { <-0.3, 0.5, -0.6> color rgb 1.2 }
background { rgb <0, 0, 1> }
#declare T_P = texture { pigment { rgb 1 } finish { ambient 0.2 diffuse 0.8 } }
#declare T_B = texture { pigment { rgb <0.6, 0, 0> } finish { ambient 0.2 diffuse 0.8 } }
#declare T_U = texture { pigment { rgb <0, 0.6, 0> } finish { ambient 0.2 diffuse 0.8 } }
#declare T_L = texture { pigment { rgb <0.9, 0.8, 0> } finish { ambient 0.2 diffuse 0.8 } }
#declare T_S = array[3] { T_P, T_L, T_B }
#if (Board_Layered & Board_Mesh)
  object { board_mesh_Layered(T_S, T_U) }
#elseif (Board_Layered)
  object { board_plane_Layered(T_S, T_U) }
#elseif (Board_Mesh)
  object { board_mesh_Object(T_P, T_B, T_U) }
#else
  object { board_plane_Object(T_P, T_B, T_U) }
#end
