// door_setting.inc: where the garage door of door.pov and primer.pov hangs
// (2.4 x 2.1, its face on z = 0, y = 0 its foot): in the opening of an old
// brick wall 10 cm deep, under a concrete lintel, in a painted timber frame,
// on three strap hinges on the left, a handle on the right stile, a
// concrete step at its foot and the ground 12 cm below. The frame's and
// the hinges' shadows fall on the door as the sun stands (a door proud of a
// wall, without them, read as a prop). Needs daylight.inc (the wall's, the
// step's textures) and Peel_Paint (the frame's).
#include "hardware.inc"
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
box { <-0.2, 2.16, -0.108>, <2.6, 2.31, 0.3> texture { Peel_Step } }
// the frame in the opening, painted with the door and crazed as its stiles
// are, its face 2 cm proud of it
#include "crazed.inc"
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
// the step and the ground
box { <-0.15, -0.12, -0.32>, <2.55, -0.005, 0.06> texture { Peel_Step } }
object { Peel_Ground(<-20, -20>, <20, 20>) translate -y * 0.12 }
