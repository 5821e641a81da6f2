// daylight.inc: outdoor light for peel's figures: a sun, a sky and the
// light they bounce (radiosity), a ground, a rendered wall.
//
//   #include "daylight.inc"
//   Peel_Daylight(Azimuth, Elevation)  the sun, Azimuth degrees to the left
//                                      of the camera's back (-z), Elevation
//                                      above the horizon; and the sky
//   object { Peel_Ground(<X0, Z0>, <X1, Z1>) }   concrete at y = 0
//   texture { Peel_Concrete }           old concrete: sand, stones, stains
//                                       (Peel_Concrete_Pigment its colour)
//   texture { Peel_Render_Wall }        an old rendered (stuccoed) wall
//   texture { Peel_Brick_Wall }         old brickwork with mortar joints
//   texture { Peel_Step }               a stone step or sill
//   Peel_Stone(A, B, Back)             a texture for the box A .. B of old
//                                      concrete: pores, chipped arrises,
//                                      dirt low down and towards z = Back
//
// The sky lights the scene by radiosity (one bounce: recursion_limit 1), so
// crevices, the undersides of curls and the shade under the slats get the
// sky's and the ground's light and the sun's bounced off the wall.
// Radiosity's samples depend on the order in which pixels are rendered:
// tools/render.sh (make NAME.png) renders the samples of the whole picture
// once and every band of rows loads them (Peel_Rad_Pass, Peel_Rad_Load),
// so a picture has no seam between its bands and repeats byte for byte.
//
// Settings (declare before including):
//   Peel_Radiosity        0: no radiosity; the sky is then a shadowless
//                         fill light from the camera's side (default 1)
//   Peel_Sun_Colour       rgb <1.45, 1.36, 1.2>
//   Peel_Sky_Zenith, Peel_Sky_Horizon, Peel_Sky_Ground   the sky's colours
//   Peel_Sun_Size         the sun's apparent width in degrees (default 1.5:
//                         a little softer than the real 0.5, as haze makes it)
//   Peel_Sun_Samples      the sun's area light is N x N lights (default 4;
//                         the far views take 3: their penumbrae are a pixel
//                         or two, and each shadow ray costs); 1: a point
//                         light (a draft's)
#ifndef (Peel_Daylight_Temp)
#declare Peel_Daylight_Temp = version;
#version 3.7;
#include "functions.inc"
#ifndef (Peel_Radiosity) #declare Peel_Radiosity = 1; #end
#ifndef (Peel_Rad_Load) #declare Peel_Rad_Load = 0; #end
#ifndef (Peel_Sun_Colour) #declare Peel_Sun_Colour = rgb <1.45, 1.36, 1.2>; #end
#ifndef (Peel_Sky_Zenith) #declare Peel_Sky_Zenith = rgb <0.16, 0.27, 0.56>; #end
#ifndef (Peel_Sky_Horizon) #declare Peel_Sky_Horizon = rgb <0.48, 0.54, 0.64>; #end
#ifndef (Peel_Sky_Ground) #declare Peel_Sky_Ground = rgb <0.16, 0.15, 0.13>; #end
#ifndef (Peel_Sun_Size) #declare Peel_Sun_Size = 1.5; #end
#ifndef (Peel_Sun_Samples) #declare Peel_Sun_Samples = 4; #end

#if (Peel_Radiosity)
global_settings {
  // the sky and the bounce are radiosity's; no ambient
  ambient_light 0
  radiosity {
    #if (Peel_Rad_Load)
      // the samples come from the file the first pass saved: no pretrace,
      // and new samples only where the anti-aliasing asks for them
      pretrace_start 1 pretrace_end 1 always_sample off
    #else
      pretrace_start 0.08 pretrace_end 0.01
    #end
    count 50 nearest_count 6 error_bound 0.9 recursion_limit 1
    low_error_factor 0.6 gray_threshold 0 minimum_reuse 0.015
    brightness 1 adc_bailout 0.01 maximum_reuse 0.2
  }
}
#end

#macro Peel_Daylight(Azimuth, Elevation)
  #local Peel_Sun_Dir = vrotate(vrotate(-z, x * Elevation), y * Azimuth);
  #local Peel_Sun_W = 1000 * tan(radians(Peel_Sun_Size));
  light_source { Peel_Sun_Dir * 1000 color Peel_Sun_Colour
    // (1: one point, hard shadows: a draft's, tools/render.sh -q draft)
    #if (Peel_Sun_Samples > 1)
      area_light x * Peel_Sun_W, y * Peel_Sun_W, Peel_Sun_Samples, Peel_Sun_Samples adaptive 0 circular orient
    #end }
  #if (Peel_Radiosity)
    sky_sphere { pigment { gradient y
      color_map { [0 Peel_Sky_Ground] [0.5 Peel_Sky_Ground] [0.5 Peel_Sky_Horizon]
                  [0.6 (Peel_Sky_Horizon + Peel_Sky_Zenith) / 2] [1 Peel_Sky_Zenith] }
      translate -y * 0.5 scale 2 } }
  #else
    // no radiosity: the sky as a soft fill from the camera's side
    background { Peel_Sky_Horizon }
    light_source { <0, 1000, -1500> color (Peel_Sky_Horizon + Peel_Sky_Zenith) * 0.35 shadowless }
  #end
#end

// Old concrete, weathered, as a yard or a pavement is: at a chip's scale
// a sand of a millimetre and the aggregate's stones (4 to 12 mm, each its
// own grey or buff, bared where the laitance wore off them); at
// a hand's the cement paste mottled paler and darker; at a stride's
// stains and damp patches, darker where water stands, and dirt specks.
// No scale of it dominates, and nothing repeats (the old concrete's one
// granite ripple, 2 cm across, read as a sheet embossed all over).
#declare Peel_Concrete_Matrix = pigment { average pigment_map {
  [3 granite scale 0.003 color_map { [0 rgb <0.14, 0.136, 0.128>] [1 rgb <0.21, 0.205, 0.193>] }]
  [2 bozo turbulence 0.4 scale 0.035 color_map { [0 rgb <0.11, 0.108, 0.10>] [1 rgb <0.25, 0.245, 0.23>] }]
} }
// the stones: crackle's distance to its points, small in a stone's
// middle; each stone its own colour by a bozo of about its size (a
// second crackle, solid, one colour a stone, cost the close views'
// ground a second search of the cells at every sample)
#declare Peel_Concrete_Stone = pigment { bozo scale 0.006
  color_map { [0 rgb <0.07, 0.07, 0.068>] [0.25 rgb <0.13, 0.128, 0.122>] [0.5 rgb <0.24, 0.23, 0.21>]
    [0.7 rgb <0.2, 0.165, 0.12>] [0.85 rgb <0.34, 0.33, 0.31>] [1 rgb <0.16, 0.17, 0.18>] } }
#declare Peel_Concrete_Stones = pigment {
  crackle form <1, 0, 0> metric 2 turbulence 0.15 scale 0.007
  pigment_map { [0 Peel_Concrete_Stone] [0.4 Peel_Concrete_Stone] [0.46 Peel_Concrete_Matrix] [1 Peel_Concrete_Matrix] }
}
#declare Peel_Concrete_Pigment = pigment {
  // the stains: damp and oil darker in patches a stride wide, ragged;
  // paler where the sun and the feet wore it
  bozo turbulence 0.8 octaves 5 lambda 2.3 scale <0.6, 1, 0.45>
  pigment_map {
    [0.0 average pigment_map { [1 Peel_Concrete_Stones] [1 rgb <0.05, 0.048, 0.04>] }]
    [0.35 average pigment_map { [5 Peel_Concrete_Stones] [1 rgb <0.05, 0.048, 0.04>] }]
    [0.5 Peel_Concrete_Stones]
    [0.75 Peel_Concrete_Stones]
    [1.0 average pigment_map { [2 Peel_Concrete_Stones] [1 rgb <0.32, 0.31, 0.29>] }]
  }
}
#declare Peel_Concrete = texture {
  pigment { Peel_Concrete_Pigment }
  // the sand's grain, a gentle undulation (the stones proud by a crackle
  // normal cost its search of the cells four times a sample, for a
  // relief a pixel wide)
  normal { average normal_map {
    [2 bumps 0.35 scale 0.0012]
    [1 wrinkles 0.1 scale 0.25]
  } }
  finish { ambient 0.04 diffuse 0.8 }
}
#macro Peel_Ground(Corner0, Corner1)
  box { <Corner0.x, -0.1, Corner0.y>, <Corner1.x, 0, Corner1.y> texture { Peel_Concrete } }
#end

// An old rendered (stuccoed) wall, limewashed long ago: at a crack's scale
// a fine sand of a millimetre or two, a trowel's faint swirls a hand wide;
// from afar the wash worn to the render in patches, dirt run down it in
// streaks from above and splashed up from the ground (darker low down:
// translate the texture by the ground's height, y = 0 here). Low contrast
// at a pixel's scale, so anti-aliasing seldom asks for more samples.
#declare Peel_Render_Fine = pigment { average pigment_map {
    [3 granite scale 0.0035 color_map { [0 rgb <0.39, 0.37, 0.33>] [1 rgb <0.44, 0.42, 0.38>] }]
    [1 wrinkles scale 0.06 color_map { [0 rgb <0.39, 0.37, 0.33>] [1 rgb <0.45, 0.43, 0.39>] }]
} }
#declare Peel_Render_Worn = pigment { average pigment_map {
    [3 Peel_Render_Fine]
    [1 granite scale 0.006 color_map { [0 rgb <0.26, 0.24, 0.21>] [1 rgb <0.31, 0.29, 0.25>] }]
} }
#declare Peel_Render_Wall = texture {
  pigment {
    // the splash zone: darker towards the ground, a ragged line 30 cm up
    function { min(1, max(0, y / 0.6 + 0.3 * (f_noise3d(x * 4, y * 4, z * 4) - 0.5))) }
    pigment_map {
      [0 average pigment_map { [2 Peel_Render_Worn] [1 rgb <0.13, 0.12, 0.10>] }]
      [0.55
        // dirt run down in streaks a few centimetres wide, ragged at their ends
        bozo turbulence <0.3, 0.05, 0.3> scale <0.05, 1.2, 0.05>
        pigment_map {
          [0.55
            // the limewash worn through to the render in patches
            bozo turbulence 0.9 octaves 5 lambda 2.5 scale <0.35, 0.25, 0.35>
            pigment_map { [0.62 Peel_Render_Fine] [0.7 Peel_Render_Worn] }
          ]
          [1 average pigment_map { [3 Peel_Render_Worn] [1 rgb <0.10, 0.09, 0.08>] }]
        }
      ]
      [1 Peel_Render_Fine]
    }
  }
  normal { average normal_map {
    [2 granite 0.15 scale 0.004]
    [1 wrinkles 0.35 scale 0.05]
  } }
  finish { ambient 0.04 diffuse 0.85 }
}

// Brickwork of old soft red bricks in stretcher bond: bricks about
// 215 x 65 mm in 9 mm lime mortar joints, laid by hand: the courses wander
// a few millimetres, each head joint sits up to 15 mm off its place, so
// the bricks' lengths differ, and each brick's bed joint is its own
// thickness (its height 60 to 68 mm). Each brick its own shade (fired
// darker or paler, a few spalled, their face flaked to the paler clay),
// its arrises worn and chipped; the mortar recessed and crumbling (a dark
// line of shade along the arrises, holes), salts bloomed white in patches,
// soot and algae low down, dirt run down in streaks.
// The pattern is in x and y (a wall in the x-y plane, its bricks' rows
// along x; translate it to lay a course where it should start). All of it
// is pigment (no normal of the joints: four evaluations of their function
// a sample cost the far door a tenth of its samples for a 2-pixel bevel).
// Peel_Brick_Relief 1 (default): the joints' relief as a normal; 0: none
#ifndef (Peel_Brick_Relief) #declare Peel_Brick_Relief = 1; #end
#declare Peel_Brick_L = 0.225;
#declare Peel_Brick_H = 0.075;
#declare Peel_Brick_Joint_W = 0.009;
#declare Peel_Brick_Cells = function { pattern { cells } }
// The functions pass what they computed on as arguments (a function has
// no local variables, and each call of one evaluates it again: written
// as one expression, the joints cost the far door four times the bricks'
// old pattern).
// the courses' wander: y as the bed joints see it; the course's number
#declare Peel_Brick_Y = function(x, y) { y + 0.005 * (f_noise3d(x * 1.3, y * 0.2, 0.37) - 0.5) }
#declare Peel_Brick_C = function(wy) { floor(wy / Peel_Brick_H) }
// along course c, in bricks: every other course shifted by half a brick,
// and each course drifting from its place by up to half a brick over a
// few metres, its bricks a little longer here, shorter there (a course
// laid by eye from both ends; on a lattice of one period the head joints
// of every other course lined up over the whole wall, and the eye read
// the repeat from across the street)
// (two waves, each course its own phases: a noise here, called by every
// brick function, cost the far door 8 %)
#declare Peel_Brick_Drift = function(x, c) { 0.27 * sin(1.5 * x + 2.39 * c) + 0.1 * sin(3.1 * x + 1.37 * c + 0.7) }
#declare Peel_Brick_U = function(x, c) { x / Peel_Brick_L + 0.5 * (c - 2 * floor(c / 2)) + Peel_Brick_Drift(x, c) }
// head joint k of course c, in bricks: up to 0.07 of a brick off k
#declare Peel_Brick_Head = function(k, c) { k + 0.14 * (Peel_Brick_Cells(k + 0.5, c + 0.5, 7.5) - 0.5) }
// the brick at u of course c, its number along the course (a head joint
// is at most 0.07 off, so the joint before u is floor(u)'s or the one
// before, given as h, floor(u)'s place)
#declare Peel_Brick_Kh = function(u, h) { floor(u) - (u < h) }
// a number 0 .. 1 a brick, the same all over it (Id); a second, its own
// (Id2: its bed joint, its wear, spalled or not)
#declare Peel_Brick_Id_Uc = function(u, c, s) { Peel_Brick_Cells(Peel_Brick_Kh(u, Peel_Brick_Head(floor(u), c)) + 0.5, c + 0.5, s) }
#declare Peel_Brick_Id_C = function(x, c, s) { Peel_Brick_Id_Uc(Peel_Brick_U(x, c), c, s) }
#declare Peel_Brick_Id = function(x, y, z) { Peel_Brick_Id_C(x, Peel_Brick_C(Peel_Brick_Y(x, y)), 0.5) }
#declare Peel_Brick_Id2 = function(x, y, z) { Peel_Brick_Id_C(x, Peel_Brick_C(Peel_Brick_Y(x, y)), 3.5) }
// metres past the nearest joint's edge (below 0: in the joint), from
// wy, its course c, u along it, the head joints' places h0 and h1 either
// side and the brick's id2: the bed joint under each brick its own
// thickness (4 to 12 mm), the head joints 9 mm at their own places
#declare Peel_Brick_Past_Of = function(wy, c, u, h0, h1, id2) {
  min(min(wy - c * Peel_Brick_H - Peel_Brick_Joint_W * (0.45 + 0.9 * id2), (c + 1) * Peel_Brick_H - wy),
      min(abs(u - h0), abs(u - h1)) * Peel_Brick_L - Peel_Brick_Joint_W / 2) }
#declare Peel_Brick_Past_H = function(wy, c, u, h0) {
  Peel_Brick_Past_Of(wy, c, u, h0, Peel_Brick_Head(floor(u) + 1, c),
    Peel_Brick_Cells(Peel_Brick_Kh(u, h0) + 0.5, c + 0.5, 3.5)) }
// (u passed on: the course's drift once a sample)
#declare Peel_Brick_Past_U = function(wy, c, u) { Peel_Brick_Past_H(wy, c, u, Peel_Brick_Head(floor(u), c)) }
#declare Peel_Brick_Past_C = function(x, wy, c) { Peel_Brick_Past_U(wy, c, Peel_Brick_U(x, c)) }
#declare Peel_Brick_Past = function(x, y, z) {
  Peel_Brick_Past_C(x, Peel_Brick_Y(x, y), Peel_Brick_C(Peel_Brick_Y(x, y))) }
// how deep a brick's arris is worn (metres in from the joint's edge): a
// millimetre (more, finer than a far pixel, cost anti-aliasing samples
// along every joint), chipped in bites up to 8 mm here and there (the
// softer bricks more: id2 the brick's)
#declare Peel_Brick_Wear = function(x, y, z, id2) {
  0.0008 + 0.0015 * (f_noise3d(x * 60, y * 60, z * 60) - 0.5)
  + 0.025 * (0.4 + id2) * max(0, f_noise3d(x * 25, y * 25, z * 25 + 3) - 0.62) }
// 0 in the joint, 0.5 on the worn and broken arris, 1 on the brick's face
// (past p, wear w); the bites only near a joint (the noise's two calls
// spared on a brick's face)
#declare Peel_Brick_Face_Of = function(p, w) {
  0.5 * min(1, max(0, p / 0.0008)) + 0.5 * min(1, max(0, (p - w) / 0.0012)) }
#declare Peel_Brick_Face_P = function(x, y, z, p) {
  select(p - 0.018, Peel_Brick_Face_Of(p, Peel_Brick_Wear(x, y, z, Peel_Brick_Id2(x, y, z))), 1) }
#declare Peel_Brick_Face = function(x, y, z) { Peel_Brick_Face_P(x, y, z, Peel_Brick_Past(x, y, z)) }
// each brick its own clay and firing: a deep red, an orange, a pale buff,
// a purple-brown overfired one, a few sooty; and its face its own
// (a mottle whose place and depth are the brick's: Id2 moves the noise)
// (the bricks' mix drifts over the wall: patches a few bricks wide where
// darker or paler ones gather, as a wall built from several loads and
// patched since holds them)
#declare Peel_Brick_Tone = pigment {
  function { min(1, max(0, Peel_Brick_Id(x, y, z) + 0.3 * (f_noise3d(x * 1.4, y * 1.9, 0.3) - 0.5))) }
  color_map {
    [0.00 rgb <0.05, 0.025, 0.028>] [0.10 rgb <0.075, 0.033, 0.03>]
    [0.16 rgb <0.12, 0.042, 0.028>] [0.38 rgb <0.16, 0.058, 0.036>]
    [0.40 rgb <0.19, 0.078, 0.042>] [0.62 rgb <0.22, 0.095, 0.05>]
    [0.64 rgb <0.11, 0.06, 0.045>] [0.74 rgb <0.14, 0.075, 0.052>]
    [0.76 rgb <0.24, 0.14, 0.085>] [0.90 rgb <0.27, 0.16, 0.10>]
    [0.92 rgb <0.06, 0.045, 0.04>] [1.00 rgb <0.09, 0.06, 0.045>]
  }
}
#declare Peel_Brick_Mottle = function(x, y, z, id2) {
  0.5 + (f_noise3d(x * 28 + id2 * 91, y * 40 + id2 * 37, id2 * 53) - 0.5) * (0.3 + 2.5 * id2 * id2) }
#declare Peel_Brick_Face_Colour = pigment { average pigment_map {
  [4 Peel_Brick_Tone]
  [2 function { min(1, max(0, Peel_Brick_Mottle(x, y, z, Peel_Brick_Id2(x, y, z)))) }
     color_map { [0 rgb <0.04, 0.025, 0.02>] [0.5 rgb <0.15, 0.08, 0.055>] [1 rgb <0.28, 0.16, 0.11>] }]
  [1 granite scale 0.004 color_map { [0 rgb <0.07, 0.04, 0.03>] [0.6 rgb <0.16, 0.09, 0.065>] [1 rgb <0.24, 0.14, 0.1>] }]
} }
// one brick in nine spalled: its fired skin flaked off in patches to the
// paler, coarser clay; the others' faces mottled (a fire flash)
#declare Peel_Brick_Face_Pigment = pigment {
  function { (Peel_Brick_Id2(x, y, z) > 0.89) * min(1, max(0, (f_noise3d(x * 14, y * 14, z * 14) - 0.45) * 8)) }
  pigment_map {
    [0 average pigment_map { [4 Peel_Brick_Face_Colour]
      [1 bozo scale 0.03 color_map { [0 rgb <0.07, 0.04, 0.03>] [0.5 rgb <0.14, 0.08, 0.06>] [1 rgb <0.19, 0.11, 0.075>] }] }]
    [1 granite scale 0.002 color_map { [0 rgb <0.19, 0.105, 0.07>] [1 rgb <0.22, 0.125, 0.082>] }]
  }
}
// lime mortar gone grey with dirt, close to the bricks' own lightness
// (a dark line of shade along the arrises, finer than a far pixel, had
// anti-aliasing sample every joint), crumbled out in holes
#declare Peel_Mortar_Sound = pigment { average pigment_map {
  [3 granite scale 0.002 color_map { [0 rgb <0.12, 0.10, 0.085>] [1 rgb <0.14, 0.12, 0.10>] }]
  [1 bozo scale 0.05 color_map { [0 rgb <0.08, 0.07, 0.06>] [1 rgb <0.17, 0.155, 0.135>] }] } }
// where salts bloom, 0 .. 1: patches a few bricks wide, more low down
#declare Peel_Brick_Salt = function(x, y, z) {
  min(1, max(0, (f_noise3d(x * 4, y * 6, z * 4) - 0.66 + 0.1 * max(0, 1 - y / 1.2)) * 6)) }
#declare Peel_Mortar_Salted = pigment {
  function { Peel_Brick_Salt(x, y, z) }
  pigment_map { [0 Peel_Mortar_Sound]
    [1 bozo scale 0.01 color_map { [0 rgb <0.17, 0.16, 0.145>] [1 rgb <0.2, 0.19, 0.17>] }] } }
#declare Peel_Mortar_Pigment = pigment {
  // crumbled out in holes (a shade along the arrises, from the joints'
  // function again, cost the bricks a tenth of their time)
  function { f_noise3d(x * 110, y * 110, z * 110) }
  pigment_map { [0.68 Peel_Mortar_Salted] [0.78 rgb <0.1, 0.085, 0.07>] }
}
// a worn or broken arris: the clay inside, coarser and a shade darker
// (it faces a little away)
#declare Peel_Brick_Broken = pigment { bozo scale 0.01
  color_map { [0 rgb <0.11, 0.063, 0.045>] [1 rgb <0.15, 0.088, 0.062>] } }
#declare Peel_Brickwork = pigment {
  function { Peel_Brick_Face(x, y, z) }
  pigment_map { [0 Peel_Mortar_Pigment] [0.5 Peel_Brick_Broken] [1 Peel_Brick_Face_Pigment] } }
// the wall's dirt: streaks run down it a few centimetres wide (0 .. 1)
#declare Peel_Brick_Streak = function { pattern { bozo turbulence <0.3, 0.05, 0.3> scale <0.06, 1.5, 0.06> } }
// All in one pigment (a layered texture would light the wall once a
// layer: a shadow ray to each of the sun's samples a layer): soot and
// algae low down, salts' haze, the streaks, each a blend with its colour
#declare Peel_Brick_Wall = texture {
  pigment {
    function { 0.4 * max(0, Peel_Brick_Streak(x, y, z) - 0.6) / 0.4 }
    pigment_map {
      [0 function { 0.14 * Peel_Brick_Salt(x, y, z) }
        pigment_map {
          [0
            // soot and algae: darker low down and in patches
            // (no turbulence here: an outer pattern's warp moves the joints too)
            function { min(1, max(0, y / 0.5 + 0.4 * (f_noise3d(x * 3, y * 3, z * 3) - 0.5))) }
            pigment_map {
              [0 average pigment_map { [2 Peel_Brickwork] [1 rgb <0.05, 0.06, 0.04>] }]
              [0.6 Peel_Brickwork]
            }]
          [1 rgb <0.42, 0.41, 0.38>]
        }]
      [1 rgb <0.03, 0.025, 0.02>]
    }
  }
  // the mortar recessed behind the bricks' worn arrises (the joints'
  // own function: a slope into the joint catches the sun on one side,
  // shade on the other), the bricks' face rough
  #if (Peel_Brick_Relief)
  normal { average normal_map {
    [1 function { Peel_Brick_Face(x, y, z) } 0.9 accuracy 0.0015]
    [1 granite 0.3 scale 0.002] } }
  #else
  normal { granite 0.05 scale 0.003 }
  #end
  finish { ambient 0.04 diffuse 0.85 }
}
// a stone or concrete step, a sill: worn smooth on top, fine aggregate
#declare Peel_Step_Pigment = pigment { average pigment_map {
    [3 granite scale 0.004 color_map { [0 rgb <0.21, 0.20, 0.185>] [1 rgb <0.26, 0.25, 0.23>] }]
    [1 bozo turbulence 0.5 scale 0.12 color_map { [0 rgb <0.14, 0.135, 0.12>] [1 rgb <0.27, 0.26, 0.24>] }]
} }
#declare Peel_Step = texture {
  pigment { Peel_Step_Pigment }
  normal { granite 0.08 scale 0.003 }
  finish { ambient 0.04 diffuse 0.8 }
}
// Peel_Stone(A, B, Back): the texture of a box A .. B of old concrete or
// stone (a step, a sill, a lintel) that knows its own edges: weathered
// darker in patches; its arrises (where two of its faces meet) worn and
// chipped in bites up to 2 cm, the broken aggregate paler; dirt low on
// its upright faces (splashed up, run down to their foot) and on its top
// towards z = Back and beyond (the face of the wall or door it stands
// against, where dirt and leaves gather). A pattern, not geometry: no
// cut in the box's outline. Nothing finer than a far view's pixel with
// any contrast (pores of a millimetre, the dirt's grain: anti-aliasing
// sampled every pixel of the door's step four times over).
// weathered: water stains and lichen darker in patches a hand wide
#declare Peel_Stone_Stained = pigment { bozo turbulence 0.7 octaves 4 scale <0.15, 0.08, 0.15>
  pigment_map { [0.45 Peel_Step_Pigment]
    [0.75 average pigment_map { [2 Peel_Step_Pigment] [1 rgb <0.07, 0.075, 0.06>] }] } }
#macro Peel_Stone(A, B, Back)
  // (a function reads no vector's components: scalars)
  #local Peel_SAx = A.x; #local Peel_SAy = A.y; #local Peel_SAz = A.z;
  #local Peel_SBx = B.x; #local Peel_SBy = B.y; #local Peel_SBz = B.z;
  #local Peel_SBack = Back;
  // how far from the nearest arris: the middle of the three distances to
  // the box's faces (on a face the smallest is 0)
  #local Peel_SDx = function(x) { min(x - Peel_SAx, Peel_SBx - x) }
  #local Peel_SDy = function(y) { min(y - Peel_SAy, Peel_SBy - y) }
  #local Peel_SDz = function(z) { min(z - Peel_SAz, Peel_SBz - z) }
  #local Peel_SE = function(x, y, z) {
    Peel_SDx(x) + Peel_SDy(y) + Peel_SDz(z) - min(Peel_SDx(x), min(Peel_SDy(y), Peel_SDz(z)))
    - max(Peel_SDx(x), max(Peel_SDy(y), Peel_SDz(z))) }
  // 0 in a chip's bite, 1 elsewhere: bites up to 2 cm deep where a slow
  // noise is high (d), their edge soft over 4 mm, none where it is low
  // (a worn band all along the arrises, finer than a far pixel, had
  // anti-aliasing sample every pixel of them)
  #local Peel_SBite = function(x, y, z) { 0.05 * max(0, f_noise3d(x * 9, y * 9, z * 9) - 0.58) }
  #local Peel_SChip_D = function(e, d) { min(1, max(0, (e - d) / 0.004 + 1 - min(1, d / 0.002))) }
  #local Peel_SChip = function(x, y, z) { Peel_SChip_D(Peel_SE(x, y, z), Peel_SBite(x, y, z)) }
  // dirt: low on the upright faces, on the top towards Back, in slow
  // patches (a ramp seen end on, the top's, is a few pixels deep: it is
  // gentle, or anti-aliasing samples it all)
  #local Peel_SDirt = function(x, y, z) {
    min(1, max(0, 1 - (y - Peel_SAy) / 0.08) * (Peel_SBy - y > 0.001)
      + max(0, 1 - (Peel_SBack - z) / 0.2) * (Peel_SBy - y <= 0.001))
    * (0.5 + 0.5 * f_noise3d(x * 5, y * 5, z * 5)) }
  texture {
    pigment { function { Peel_SChip(x, y, z) }
      pigment_map {
        // the broken aggregate: paler, coarser, stones in it
        [0 granite scale 0.006 color_map { [0 rgb <0.24, 0.23, 0.21>] [1 rgb <0.29, 0.28, 0.26>] }]
        [1 function { Peel_SDirt(x, y, z) }
          pigment_map {
            [0 Peel_Stone_Stained]
            [1 rgb <0.1, 0.092, 0.075>]
          }]
      } }
    normal { granite 0.08 scale 0.003 }
    finish { ambient 0.04 diffuse 0.8 }
  }
#end
#version Peel_Daylight_Temp;
#end
