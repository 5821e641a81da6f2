// edges.inc: the four edges of a painted board (a slat, a plank) that
// peel's flat surface lies on: Peel_Flat's board is a box Peel_Depth deep
// whose sides take the mask's texture stretched along z, one flat colour
// with a knife-sharp arris. Real edges show the board's thickness in the
// paint, worn through at the arris here and there where hands and weather
// rub it, a little dirtier than the face.
//
//   #include "edges.inc"
//   object { Peel_Board_Edges(Width, Height, Depth, Mask, PaintT, BaseT) }
//
// in the surface's frame (the board from <0, 0, 0> to <Width, Height,
// Depth>, its paint facing -z): four thin plates just outside its sides.
// Where the face's paint is gone at the border (the mask there is the
// base) the edge is bare too. Peel_Edge_Wear (default 0.25) is how far
// into the edge from the arris the wear reaches at most, a fraction of
// the depth; Peel_Edge_Rub (default 0.018 m) how long a worn patch is
// along the arris; Peel_Edge_Blur (default 0.003 m) how far a bare
// stretch's end frays along the edge (its ends slant back from the
// arris, ragged, not square). Peel_Edge_Round (default 0: none) rounds
// the two long arrises (along x, at y = 0 and y = Height) with a bead of
// that radius (metres) in the edge's paint: the light catches it as it
// catches a slat's worn, rounded arris (a knife-sharp one shows no line).
// Needs Peel_Unit (peel.inc).
#ifndef (Peel_Edges_Temp)
#declare Peel_Edges_Temp = version;
#version 3.7;
#include "functions.inc"
#ifndef (Peel_Edge_Wear) #declare Peel_Edge_Wear = 0.25; #end
#ifndef (Peel_Edge_Rub) #declare Peel_Edge_Rub = 0.018; #end
#ifndef (Peel_Edge_Blur) #declare Peel_Edge_Blur = 0.003; #end
#ifndef (Peel_Edge_Round) #declare Peel_Edge_Round = 0; #end
// the edge's paint: worn at the arris (z = 0) in patches along it, the
// wear deepest where the noise is high; dirt darkening the rest
#macro Peel_Edge_Texture(Depth, PaintT, BaseT)
  #local Peel_ER = Peel_Edge_Rub / Peel_Unit;
  #local Peel_EF = function { z / Depth - Peel_Edge_Wear * 2 * (f_noise3d(x / Peel_ER, y / Peel_ER, 0.5) - 0.55) }
  // the edge gathers dirt: darker away from the lit face
  #local Peel_EP = texture { PaintT }
    texture { pigment { gradient z scale Depth color_map { [0 rgbt <0.1, 0.09, 0.07, 0.85>] [1 rgbt <0.1, 0.09, 0.07, 0.6>] } } };
  texture {
    function { min(0.999, max(0, Peel_EF(x, y, z))) }
    texture_map { [0 BaseT] [0.02 BaseT] [0.04 Peel_EP] [1 Peel_EP] }
  }
#end
#macro Peel_Board_Edges(Width, Height, Depth, Mask, PaintT, BaseT)
  #local Peel_EO = 0.0002 / Peel_Unit;
  #local Peel_ET = Peel_Edge_Texture(Depth, PaintT, BaseT)
  // the mask projected along z, as the board's own sides have it: bare
  // edge where the face is bare at its border
  // (a little wider than the board, so that the plates outside it, where
  // `once` reads 0, read its border's pixels)
  #local Peel_MW = Width + 4 * Peel_EO;
  #local Peel_MH = Height + 4 * Peel_EO;
  #local Peel_EI = function { pigment { image_map { png Mask interpolate 2 once }
    scale <Peel_MW, Peel_MH, 1> translate -2 * Peel_EO * <1, 1, 0> } }
  // the bare stretch's ends ragged and slanting back from the arris, not
  // cut square where the mask's border steps: the mask blurred over
  // Peel_Edge_Blur along the edge, the paint holding a little better
  // towards the back, a noise on the line
  #local Peel_EB = Peel_Edge_Blur / Peel_Unit;
  #local Peel_EV = function { (Peel_EI(x - Peel_EB, y, 0).red + Peel_EI(x + Peel_EB, y, 0).red
    + Peel_EI(x, y - Peel_EB, 0).red + Peel_EI(x, y + Peel_EB, 0).red + Peel_EI(x, y, 0).red) / 5
    + 0.3 * z / Depth + 0.2 * (f_noise3d(x / Peel_EB, y / Peel_EB, z / Peel_EB) - 0.5) }
  #local Peel_EM = texture {
    function { min(1, max(0, Peel_EV(x, y, z))) }
    texture_map { [0.5 BaseT] [0.5 Peel_ET] }
  }
  union {
    box { <-Peel_EO, -Peel_EO, 0>, <Width + Peel_EO, 0, Depth> }
    box { <-Peel_EO, Height, 0>, <Width + Peel_EO, Height + Peel_EO, Depth> }
    box { <-Peel_EO, 0, 0>, <0, Height, Depth> }
    box { <Width, 0, 0>, <Width + Peel_EO, Height, Depth> }
    #if (Peel_Edge_Round > 0)
      // (its axis on the arris: half of it stands proud of the face and
      // the edge, the other half inside the board)
      #local Peel_ER = Peel_Edge_Round / Peel_Unit;
      // (the edge's texture moved back by the bead's proud part and a
      // tenth of the depth: worn to the base only here and there, where
      // the edge's wear reaches furthest; more read as a dotted line)
      union {
        cylinder { <0, Peel_ER * 0.4, Peel_ER * 0.4>, <Width, Peel_ER * 0.4, Peel_ER * 0.4>, Peel_ER }
        cylinder { <0, Height - Peel_ER * 0.4, Peel_ER * 0.4>, <Width, Height - Peel_ER * 0.4, Peel_ER * 0.4>, Peel_ER }
        texture { Peel_EM translate z * (Peel_ER * 0.6 + Depth * 0.1) }
      }
    #end
    texture { Peel_EM }
  }
#end
#version Peel_Edges_Temp;
#end
