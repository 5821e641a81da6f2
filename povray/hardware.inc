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
//   texture { Peel_Iron }            black paint over iron, most of it gone to
//                                    rust: pitted, flaking, brown to orange
//   Peel_Hinge_Run(Length, Width, A, B)  the rust run down the paint below
//                                    a strap hinge (its frame), over the
//                                    rectangle A .. B (2D) only
//   Peel_Handle_Run(Height, A, B)    the same below a handle's plate
//
// A rust run (Peel_Rust_Run_F): one or two strong runs of stain where the
// water drops off the iron (below a screw, off the strap's end, from the
// keyhole), narrowing and fading as they run down, wandering a little
// from the vertical, over a faint, patchy wash along the whole edge. A
// polygon of stain 1 mm in front of the paint it lies on (a filter: it
// darkens and reddens what is under it), so that a run crosses a rail and
// drops onto a recessed panel as the caller lays its pieces. Lengths:
// Peel_Rust_Run_Len (default 0.35 m) the longest run.
#ifndef (Peel_Hardware_Temp)
#declare Peel_Hardware_Temp = version;
#version 3.7;
#include "functions.inc"
// rust: a crust brown to orange in blotches, darker scale in pits, the
// black paint left in islands; pitted (a rough, matte crust)
#declare Peel_Iron_Rust = pigment { average pigment_map {
  [2 bozo turbulence 0.7 octaves 4 scale 0.012
     color_map { [0 rgb <0.018, 0.01, 0.007>] [0.45 rgb <0.04, 0.018, 0.009>] [0.8 rgb <0.08, 0.03, 0.011>] [1 rgb <0.12, 0.055, 0.018>] }]
  [1 granite scale 0.0025
     color_map { [0 rgb <0.09, 0.04, 0.015>] [0.6 rgb <0.05, 0.024, 0.012>] [1 rgb <0.018, 0.012, 0.009>] }]
} }
#declare Peel_Iron = texture {
  pigment { bozo turbulence 0.9 octaves 5 lambda 2.5 scale 0.025
    pigment_map {
      [0.40 granite scale 0.004 color_map { [0 rgb <0.022, 0.021, 0.020>] [1 rgb <0.035, 0.031, 0.028>] }]
      [0.50 Peel_Iron_Rust] [1 Peel_Iron_Rust] } }
  normal { average normal_map { [2 granite 0.35 scale 0.0015] [1 bumps 0.4 scale 0.005] } }
  finish { ambient 0.03 diffuse 0.75 brilliance 0.8 specular 0.04 roughness 0.1 }
}
#ifndef (Peel_Rust_Run_Len) #declare Peel_Rust_Run_Len = 0.35; #end
// the run's strength 0 .. 1 at x along the source's edge, d metres below
// it, Src 0 .. 1 how much rust the water carries off the edge there (the
// caller's, read at the run's wandering x: Peel_Rust_Run_W). Real iron
// bleeds in one or two strong runs, where the water gathers and drops off
// (a screw, the strap's end), and a faint wash along the rest (an even
// comb of equal thin runs read as a pattern, not as rust): the strong
// runs are the caller's peaks of Src, each as long as it is strong
// (Peel_Rust_Run_Len the longest), narrowing and fading down it, a little
// uneven along its length; the wash a few centimetres long, patchy; and
// a stain along the edge itself, the first few millimetres
#declare Peel_Rust_Run_W = function(x, d) { x + 0.004 * (f_noise3d(x * 8, d * 14, 1.7) - 0.5) }
#declare Peel_Rust_Run_F = function(x, d, Src) {
  select(d, 0, min(1,
    Src * pow(max(0, 1 - d / (Peel_Rust_Run_Len * (0.35 + 0.65 * Src))), 0.7) * (0.8 + 0.5 * (f_noise3d(x * 260, d * 5, 2.1) - 0.5))
    + 0.35 * exp(-d / 0.03) * min(1, max(0, 0.5 + 1.2 * (f_noise3d(x * 45, d * 6, 0.3) - 0.5)))
    + 0.7 * max(0, 1 - d / 0.012))) }
// the stain over the rectangle A .. B (its plane z = -0.001) of a run
// function F(x, y) 0 .. 1: dark brown where strong, a thin orange where
// weak, clear where none
#macro Peel_Rust_Stain(A, B, F)
  polygon { 5, <A.x, A.y>, <B.x, A.y>, <B.x, B.y>, <A.x, B.y>, <A.x, A.y> translate -z * 0.001
    pigment { function { min(0.999, F(x, y, z)) }
      color_map { [0 rgbf <1, 1, 1, 1>] [0.25 rgbf <0.75, 0.5, 0.32, 1>] [0.6 rgbf <0.5, 0.26, 0.12, 0.93>]
                  [1 rgbf <0.28, 0.12, 0.05, 0.9>] } }
    finish { ambient 0 diffuse 0.7 }
    no_shadow }
#end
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
// the run below a strap hinge (in the hinge's frame: its strap along +x
// from the knuckle, its lower edge at y = -Peel_HW(x)), over A .. B: a
// wash below the whole edge, a strong run below the second screw and one
// off the strap's end
#macro Peel_Hinge_Run(Length, Width, A, B)
  #local Peel_HL = Length - Width * 0.35;
  #local Peel_HR = Width * 0.32;
  #local Peel_HW = function(x) { Width / 2 - (Width / 2 - Peel_HR) * min(max(x / Peel_HL, 0), 1) }
  #local Peel_HS = (Peel_HL - 0.045) / 4;
  // the two strong runs: below the second screw, and (weaker) off the
  // strap's rounded end, a few millimetres wide
  #local Peel_HA = 0.03 + Peel_HS;
  #local Peel_HSrc = function(x) { (exp(-(x - Peel_HA) * (x - Peel_HA) / 0.00004) + 0.75 * exp(-(x - Peel_HL) * (x - Peel_HL) / 0.00003)) * (x > -0.01) * (x < Length) }
  #local Peel_HF = function(x, y, z) { Peel_Rust_Run_F(x, -y - Peel_HW(x), Peel_HSrc(Peel_Rust_Run_W(x, -y - Peel_HW(x)))) * (x > -0.01) * (x < Length + 0.01) }
  Peel_Rust_Stain(A, B, Peel_HF)
#end
// the run below a handle's plate (Height tall, 44 mm wide, centred on
// the origin) over A .. B: most from the plate's corners and the keyhole
#macro Peel_Handle_Run(Height, A, B)
  #local Peel_HH = Height / 2;
  // one strong run from the keyhole, a weaker one off a corner
  #local Peel_HSrc = function(x) { exp(-x * x / 0.000015) + 0.5 * exp(-(x - 0.019) * (x - 0.019) / 0.00001) }
  #local Peel_HF = function(x, y, z) { Peel_Rust_Run_F(x, -y - Peel_HH, Peel_HSrc(Peel_Rust_Run_W(x, -y - Peel_HH))) * (abs(x) < 0.026) }
  Peel_Rust_Stain(A, B, Peel_HF)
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
