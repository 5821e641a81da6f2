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
#include "functions.inc"
#declare Peel_Iron = texture {
  pigment { bozo turbulence 0.6 scale 0.03
    color_map { [0 rgb <0.022, 0.021, 0.020>] [0.7 rgb <0.03, 0.028, 0.026>]
                [0.85 rgb <0.07, 0.038, 0.02>] [1 rgb <0.12, 0.06, 0.03>] } }
  normal { granite 0.1 scale 0.004 }
  finish { ambient 0.03 diffuse 0.7 specular 0.06 roughness 0.06 }
}
// a strap hinge: a flat bar 4 mm thick tapering to a rounded end, fixed
// by slotted screws along it, its knuckle a round pin. Its edges rust
// through the black, and the rust bleeds onto the paint round it, most
// below it where the rain carries it (a plate on the wood's face, in
// front of whatever it is screwed to: the paint's crazing under the strap
// is hidden by the strap itself)
#macro Peel_Strap_Hinge(Length, Width)
  #local Peel_HL = Length - Width * 0.35;
  #local Peel_HR = Width * 0.32;
  // signed distance to the strap's outline in its plane (< 0 on it)
  #local Peel_HW = function(x) { Width / 2 - (Width / 2 - Peel_HR) * min(max(x / Peel_HL, 0), 1) }
  #local Peel_HD = function(x, y) { select(x - Peel_HL, abs(y) - Peel_HW(x), sqrt((x - Peel_HL) * (x - Peel_HL) + y * y) - Peel_HR) }
  union { union {
    prism { linear_sweep linear_spline 0, 0.004, 5,
      <0, -Width / 2>, <Peel_HL, -Peel_HR>, <Peel_HL, Peel_HR>,
      <0, Width / 2>, <0, -Width / 2>
      rotate -x * 90 translate -z * 0.004 }
    cylinder { <Peel_HL, 0, -0.004>, <Peel_HL, 0, 0>, Peel_HR }
    #for (k, 0, 4)
      // a slotted screw head, its slot turned its own way
      difference {
        sphere { 0, 0.0048 scale <1, 1, 0.45> }
        box { <-0.006, -0.0006, -0.004>, <0.006, 0.0006, -0.0012> rotate z * (37 + 71 * k) }
        translate <0.03 + k * (Peel_HL - 0.045) / 4, 0, -0.004>
      }
    #end
    // the knuckle, on the hanging edge
    cylinder { <-0.006, -Width / 2, -0.01>, <-0.006, Width / 2, -0.01>, 0.011 }
    texture { Peel_Iron }
    // rust along the strap's edges, through the paint
    texture { pigment { function { min(0.999, max(0, -Peel_HD(x, y) / 0.002 + 0.9 * (f_noise3d(x * 150, y * 150, 0) - 0.45))) }
      color_map { [0 rgbt <0.085, 0.04, 0.018, 0.35>] [0.5 rgbt <0.07, 0.035, 0.016, 0.75>] [1 rgbt <0.07, 0.035, 0.016, 1>] } } }
  }
  // the rust's stain on the paint round it, longer below it
  // (one face, not a thin box: POV-Ray misses a box's back face 0.2 mm
  // behind its front and draws it black)
  polygon { 5, <-0.005, -Width / 2 - 0.03>, <Length + 0.012, -Width / 2 - 0.03>, <Length + 0.012, Width / 2 + 0.012>,
    <-0.005, Width / 2 + 0.012>, <-0.005, -Width / 2 - 0.03> translate -z * 0.0002
    pigment { function { min(0.999, max(0, Peel_HD(x, y) / select(y, 0.022, 0.009) + 0.7 * (f_noise3d(x * 90, y * 40, 0) - 0.5))) }
      color_map { [0 rgbt <0.2, 0.09, 0.035, 0.3>] [0.45 rgbt <0.22, 0.11, 0.05, 0.7>] [1 rgbt <0.22, 0.11, 0.05, 1>] } }
    finish { ambient 0 diffuse 0.7 }
    no_shadow }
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
