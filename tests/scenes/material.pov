// One material of povray/materials/ on a board, a strip and a curl's
// underside, in daylight without radiosity: tests/e2e.sh renders each with
// +HI a header declaring Peel_Material_File (a file name) and Peel_Kind
// (0 a paint, 1 a base), and checks the material's own name is declared.
#version 3.7;
#declare Peel_Radiosity = 0;
#include "daylight.inc"
#include Peel_Material_File
global_settings { assumed_gamma 1.0 }
camera { location <0.05, 0.03, -0.12> look_at <0.05, 0.03, 0> angle 40 right x * image_width / image_height }
Peel_Daylight(50, 35)
#if (Peel_Kind = 0)
  #ifndef (Peel_Paint) #error "the paint declares no Peel_Paint" #end
  #ifndef (Peel_Underside) #error "the paint declares no Peel_Underside" #end
  box { <0, 0.02, 0>, <0.1, 0.06, 0.01> texture { Peel_Paint } }
  box { <0, 0, 0>, <0.1, 0.02, 0.01> texture { Peel_Underside } }
#else
  #ifndef (Peel_Base) #error "the base declares no Peel_Base" #end
  box { <0, 0, 0>, <0.1, 0.06, 0.01> texture { Peel_Base } }
#end
