// panels.inc: the moulding round a door's sunk panel. A panel of peel's
// (a flat simulated surface) lies Recess behind the face of the stiles
// and rails round it; a plain box's arris there, a sharp step to a flat
// panel, read as a drawing. An ovolo, a quarter round of radius Recess
// in the corner between the frame's edge and the panel, mitred at the
// corners, runs from the frame's face down onto the panel: its curve
// takes the light from bright to shade, as a real door's mouldings do.
//
//   #include "panels.inc"
//   object { Peel_Panel_Moulding(X0, Y0, Width, Height, Recess, T) }
//
// The panel's opening from <X0, Y0> to <X0 + Width, Y0 + Height> in the
// door's face (z = 0, the panel's face at z = Recess); T the frame's
// paint, along the moulding's length (x: a texture that runs along x
// turns with the uprights). The moulding covers the panel's outer Recess
// all round; the panel keeps its place.
#ifndef (Peel_Panels_Temp)
#declare Peel_Panels_Temp = version;
#version 3.7;
// one run of the moulding along +x from 0 to Length, the panel on +y,
// its ends mitred at 45 degrees
#macro Peel_Moulding_Run(Length, Recess, T)
  intersection {
    cylinder { <-0.001, 0, Recess>, <Length + 0.001, 0, Recess>, Recess }
    box { <0, 0, 0>, <Length, Recess, Recess> }
    plane { <-1, 1, 0>, 0 }
    plane { <1, 1, 0>, 0 translate x * Length }
    // the paint's patterns stretched along z: the moulding's curve crosses
    // 12 mm of depth, where a solid pattern's cells (the crazing's) cut
    // it in lines a pixel apart, a dotted seam from afar
    texture { T scale <1, 1, 50> }
  }
#end
#macro Peel_Panel_Moulding(X0, Y0, Width, Height, Recess, T)
  union {
    object { Peel_Moulding_Run(Width, Recess, T) }
    object { Peel_Moulding_Run(Height, Recess, T) rotate z * 90 translate x * Width }
    object { Peel_Moulding_Run(Width, Recess, T) rotate z * 180 translate <Width, Height, 0> }
    object { Peel_Moulding_Run(Height, Recess, T) rotate z * 270 translate y * Height }
    translate <X0, Y0, 0>
  }
#end
#version Peel_Panels_Temp;
#end
