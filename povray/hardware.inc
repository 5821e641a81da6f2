// hardware.inc: the iron on a door or a shutter (a thing hung without
// hinges or a handle reads as a prop): strap hinges, their pintles, a
// handle with its plate and keyhole. Lengths in metres; each in the x-y
// plane with its back on z = 0 and its face towards -z (the camera's side
// of peel's surfaces), to be translated onto the wood.
//
//   #include "hardware.inc"
//   Peel_Strap_Hinge(Length, Width)  a strap from x = 0 along +x, its knuckle
//                                    round the y axis at x = 0
//   Peel_Handle(Height)              a plate Height tall centred on the
//                                    origin, a lever and a keyhole
//   texture { Peel_Iron }            black paint over iron, rusting at its
//                                    edges and bolt heads
#ifndef (Peel_Hardware_Temp)
#declare Peel_Hardware_Temp = version;
#version 3.7;
#declare Peel_Iron = texture {
  pigment { bozo turbulence 0.6 scale 0.03
    color_map { [0 rgb <0.022, 0.021, 0.020>] [0.7 rgb <0.03, 0.028, 0.026>]
                [0.85 rgb <0.07, 0.038, 0.02>] [1 rgb <0.12, 0.06, 0.03>] } }
  normal { granite 0.1 scale 0.004 }
  finish { ambient 0.03 diffuse 0.7 specular 0.06 roughness 0.06 }
}
// a strap hinge: a flat bar 4 mm thick tapering to a rounded end, bolted
// at three points, its knuckle a round pin
#macro Peel_Strap_Hinge(Length, Width)
  union {
    prism { linear_sweep linear_spline 0, 0.004, 5,
      <0, -Width / 2>, <Length - Width * 0.35, -Width * 0.32>, <Length - Width * 0.35, Width * 0.32>,
      <0, Width / 2>, <0, -Width / 2>
      rotate -x * 90 translate -z * 0.004 }
    cylinder { <Length - Width * 0.35, 0, -0.004>, <Length - Width * 0.35, 0, 0>, Width * 0.32 }
    #for (k, 0, 2)
      sphere { <0.06 + k * (Length - 0.12) / 2, 0, -0.004>, 0.007 scale <1, 1, 0.5> }
    #end
    // the knuckle, on the hanging edge
    cylinder { <-0.006, -Width / 2, -0.01>, <-0.006, Width / 2, -0.01>, 0.011 }
    texture { Peel_Iron }
  }
#end
// a pintle: the hook the knuckle hangs on, driven into the frame or wall
#macro Peel_Pintle(Width)
  union {
    box { <-0.03, -0.014, -0.010>, <-0.006, 0.014, 0.005> }
    cylinder { <-0.006, -Width / 2 - 0.03, -0.01>, <-0.006, -Width / 2, -0.01>, 0.008 }
    texture { Peel_Iron }
  }
#end
// a handle: a plate, a lever, a keyhole under it
#macro Peel_Handle(Height)
  union {
    difference {
      box { <-0.022, -Height / 2, -0.003>, <0.022, Height / 2, 0> }
      // the keyhole
      cylinder { <0, -Height * 0.22, -0.01>, <0, -Height * 0.22, 0.01>, 0.0045 }
      box { <-0.002, -Height * 0.36, -0.01>, <0.002, -Height * 0.22, 0.01> }
    }
    // the lever's boss, and the lever along +x
    cylinder { <0, Height * 0.15, -0.003>, <0, Height * 0.15, -0.04>, 0.011 }
    cylinder { <0, Height * 0.15, -0.04>, <0.11, Height * 0.15, -0.045>, 0.0085 }
    sphere { <0.11, Height * 0.15, -0.045>, 0.0085 }
    texture { Peel_Iron }
  }
#end
#version Peel_Hardware_Temp;
#end
