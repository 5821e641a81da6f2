// door_setting.inc: where the garage door of door.pov and primer.pov hangs
// (2.4 x 2.1, its face on z = 0, y = 0 its foot): in the opening of an old
// brick wall 10 cm deep, under a concrete lintel, in a painted timber frame,
// on three strap hinges on the left, a handle on the right stile, a
// concrete step at its foot and the ground 12 cm below. The frame's and
// the hinges' shadows fall on the door as the sun stands (a door proud of a
// wall, without them, read as a prop). Needs daylight.inc (the wall's, the
// step's textures) and Peel_Paint (the frame's).
//
// The leaf itself round its six panels (0.7 x 0.9 at Door_Panel_X,
// Door_Panel_Y, their face at Door_Recess): stiles and rails the door's
// whole depth (Door_Depth, default 0.06), painted with the panels' paint,
// sound but crazed with age (crazed.inc): the stiles along y, the rails
// along x (Door_Rails_Along 0; 1: along y too). Door_Frame_Lap (default
// 0) how far the frame's openings lie inside the panels' edges.
#include "hardware.inc"
#include "crazed.inc"
// A union of boxes, not a box with the recesses cut out: POV-Ray bounds
// each box of a union on its own, while a difference is one object over
// the whole door that every ray and shadow ray near it must test (the
// same picture, the trace 20 % faster)
#ifndef (Door_Depth) #declare Door_Depth = 0.06; #end
#ifndef (Door_Frame_Lap) #declare Door_Frame_Lap = 0; #end
#ifndef (Door_Rails_Along) #declare Door_Rails_Along = 0; #end
#local Door_L = Door_Frame_Lap;
union {
  // stiles, between and around the panels
  box { <0.00, 0, 0>, <0.10 + Door_L, 2.1, Door_Depth> }
  box { <0.80 - Door_L, 0.10 - Door_L, 0>, <0.85 + Door_L, 1.0 + Door_L, Door_Depth> }
  box { <0.80 - Door_L, 1.10 - Door_L, 0>, <0.85 + Door_L, 2.0 + Door_L, Door_Depth> }
  box { <1.55 - Door_L, 0.10 - Door_L, 0>, <1.60 + Door_L, 1.0 + Door_L, Door_Depth> }
  box { <1.55 - Door_L, 1.10 - Door_L, 0>, <1.60 + Door_L, 2.0 + Door_L, Door_Depth> }
  box { <2.30 - Door_L, 0, 0>, <2.40, 2.1, Door_Depth> }
  // the recesses' floor behind the panels, a little deeper than the panels'
  // face so that the two never coincide
  box { <0, 0, Door_Recess + 0.002>, <2.4, 2.1, Door_Depth> }
  texture { Peel_Crazed(Peel_Paint, 1) }
}
// the rails' paint brushed along them, as their grain runs (the panels'
// and stiles' brush marks run up; rails that kept them read as a board
// laid across); crazed along y too (Door_Rails_Along 1), brushed up
// (a paint weathered where it stands, weather.inc: its foot and top along
// x before the turn, so that they lie along y after it)
#if (!Door_Rails_Along & defined(Peel_Weather))
  #declare Peel_Weather_Up = x;
  #include Peel_Paint_File
#end
#if (Door_Rails_Along) #local Door_Rail_Paint = texture { Peel_Paint };
#else #local Door_Rail_Paint = texture { Peel_Paint rotate z * 90 }; #end
#if (!Door_Rails_Along & defined(Peel_Weather))
  #declare Peel_Weather_Up = y;
  #include Peel_Paint_File
#end
union {
  // the rails, between the stiles
  box { <0.10, 0.00, 0>, <2.30, 0.10 + Door_L, Door_Depth> }
  box { <0.10, 1.00 - Door_L, 0>, <2.30, 1.10 + Door_L, Door_Depth> }
  box { <0.10, 2.00 - Door_L, 0>, <2.30, 2.10, Door_Depth> }
  texture { Peel_Crazed(Door_Rail_Paint, Door_Rails_Along) }
}
// the wall: four boxes round the opening (each bounded on its own) and the
// lintel over it; the bricks' courses from the ground
union {
  box { <-3, -0.12, -0.1>, <-0.2, 4, 0.3> }
  box { <-0.2, -0.12, -0.1>, <-0.06, 2.16, 0.3> }
  box { <2.46, -0.12, -0.1>, <2.6, 2.16, 0.3> }
  box { <2.6, -0.12, -0.1>, <5.4, 4, 0.3> }
  box { <-0.2, 2.31, -0.1>, <2.6, 4, 0.3> }
  texture { Peel_Brick_Wall translate y * 0.12 }
}
box { <-0.2, 2.16, -0.108>, <2.6, 2.31, 0.3> Peel_Stone(<-0.2, 2.16, -0.108>, <2.6, 2.31, 0.3>, 0.3) }
// the frame in the opening, painted with the door and crazed as its stiles
// are, its face 2 cm proud of it
union {
  box { <-0.06, -0.01, -0.02>, <0, 2.1, 0.08> }
  box { <2.4, -0.01, -0.02>, <2.46, 2.1, 0.08> }
  texture { Peel_Crazed(Peel_Paint, 1) }
}
box { <-0.06, 2.1, -0.02>, <2.46, 2.16, 0.08> texture { Peel_Crazed(Peel_Paint, 0) } }
// the hinges along the rails, hung on the left jamb; the handle
#for (k, 0, 2)
  object { Peel_Strap_Hinge(0.72, 0.05) translate <0.004, 0.05 + k * 1.0, 0> }
  object { Peel_Pintle(0.05) translate <0.004, 0.05 + k * 1.0, 0> }
#end
object { Peel_Handle(0.17) scale <-1, 1, 1> translate <2.35, 1.05, 0> }
// the rust run down from each: on the rail the strap lies on and, below
// it, on the stile (the leaf's face) and the panel (recessed); the bottom
// hinge's over its rail to the foot
#local Door_RL = Peel_Rust_Run_Len;
object { Peel_Hinge_Run(0.72, 0.05, <-0.004, -0.05>, <0.72, -0.02>) translate <0.004, 0.05, 0> }
#for (k, 1, 2)
  union {
    Peel_Hinge_Run(0.72, 0.05, <-0.004, -0.05>, <0.72, -0.02>)
    Peel_Hinge_Run(0.72, 0.05, <-0.004, -0.05 - Door_RL>, <0.096, -0.05>)
    object { Peel_Hinge_Run(0.72, 0.05, <0.096, -0.05 - Door_RL>, <0.72, -0.05>) translate z * Door_Recess }
    translate <0.004, 0.05 + k * 1.0, 0>
  }
#end
object { Peel_Handle_Run(0.17, <-0.05, -0.085 - Door_RL>, <0.05, -0.08>) translate <2.35, 1.05, 0> }
// the step and the ground
box { <-0.15, -0.12, -0.32>, <2.55, -0.005, 0.06> Peel_Stone(<-0.15, -0.12, -0.32>, <2.55, -0.005, 0.06>, -0.1) }
object { Peel_Ground(<-20, -20>, <20, 20>) translate -y * 0.12 }
