// daylight.inc: outdoor light for peel's figures: a sun, a sky and the
// light they bounce (radiosity), a ground, a rendered wall.
//
//   #include "daylight.inc"
//   Peel_Daylight(Azimuth, Elevation)  the sun, Azimuth degrees to the left
//                                      of the camera's back (-z), Elevation
//                                      above the horizon; and the sky
//   object { Peel_Ground(<X0, Z0>, <X1, Z1>) }   concrete at y = 0
//   texture { Peel_Render_Wall }        an old rendered (stuccoed) wall
//   texture { Peel_Brick_Wall }         old brickwork with mortar joints
//   texture { Peel_Step }               a stone step or sill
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

// concrete, weathered: a little aggregate, darker patches
#declare Peel_Concrete = texture {
  pigment { average pigment_map {
    [2 granite scale 0.006 color_map { [0 rgb 0.15] [0.5 rgb 0.17] [1 rgb 0.19] }]
    [1 bozo turbulence 0.6 scale 0.5 color_map { [0 rgb <0.08, 0.08, 0.07>] [1 rgb <0.20, 0.19, 0.17>] }]
  } }
  normal { granite 0.1 scale 0.02 }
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

// Brickwork of old soft red bricks in stretcher bond: bricks 215 x 65 mm,
// 9 mm lime mortar joints, each brick its own shade
// (fired darker or paler, some spalled), soot and green algae low down.
// The joints' pattern is in x and y (a wall in the x-y plane, its bricks'
// rows along x; translate it to lay a course where it should start).
#declare Peel_Brick_L = 0.225;
#declare Peel_Brick_H = 0.075;
#declare Peel_Brick_Joint_W = 0.009;
#declare Peel_Brick_Cells = function { pattern { cells } }
// along a course, in bricks: every other course shifted by half a brick
#declare Peel_Brick_U = function(x, y) {
  x / Peel_Brick_L + 0.5 * (floor(y / Peel_Brick_H) - 2 * floor(y / (2 * Peel_Brick_H))) }
// how far (metres) from the middle of the nearest joint
#declare Peel_Brick_Joint = function(x, y, z) {
  min(abs(y / Peel_Brick_H - floor(y / Peel_Brick_H + 0.5)) * Peel_Brick_H,
      abs(Peel_Brick_U(x, y) - floor(Peel_Brick_U(x, y) + 0.5)) * Peel_Brick_L) }
// 0 in the joint, 1 on a brick's face: the arris a rounded 2 mm
#declare Peel_Brick_Face = function(x, y, z) {
  min(1, max(0, (Peel_Brick_Joint(x, y, z) - Peel_Brick_Joint_W / 2
    - 0.003 * (f_noise3d(x * 60, y * 60, z * 60) - 0.5)) / 0.002)) }
// a number 0 .. 1 a brick, the same all over it
#declare Peel_Brick_Id = function(x, y, z) {
  Peel_Brick_Cells(floor(Peel_Brick_U(x, y)) + 0.5, floor(y / Peel_Brick_H) + 0.5, 0.5) }
#declare Peel_Brick_Face_Pigment = pigment {
  function { Peel_Brick_Id(x, y, z) }
  pigment_map {
    [0.00 granite scale 0.005 color_map { [0 rgb <0.085, 0.045, 0.035>] [1 rgb <0.11, 0.06, 0.045>] }]
    [0.25 granite scale 0.005 color_map { [0 rgb <0.12, 0.062, 0.045>] [1 rgb <0.15, 0.08, 0.058>] }]
    [0.70 granite scale 0.005 color_map { [0 rgb <0.145, 0.078, 0.055>] [1 rgb <0.18, 0.10, 0.07>] }]
    [0.92 granite scale 0.005 color_map { [0 rgb <0.17, 0.105, 0.08>] [1 rgb <0.21, 0.13, 0.10>] }]
    [1.00 granite scale 0.005 color_map { [0 rgb <0.10, 0.065, 0.05>] [1 rgb <0.13, 0.085, 0.065>] }]
  }
}
// lime mortar gone grey with dirt: close to the bricks' own lightness
#declare Peel_Mortar_Pigment = pigment {
  granite scale 0.002 color_map { [0 rgb <0.125, 0.105, 0.09>] [1 rgb <0.14, 0.12, 0.10>] } }
#declare Peel_Brick_Wall = texture {
  pigment {
    // soot and algae: darker low down and in patches
    // (no turbulence here: an outer pattern's warp moves the joints too)
    function { min(1, max(0, y / 0.5 + 0.4 * (f_noise3d(x * 3, y * 3, z * 3) - 0.5))) }
    pigment_map {
      [0 average pigment_map {
        [2 function { Peel_Brick_Face(x, y, z) } pigment_map { [0 Peel_Mortar_Pigment] [1 Peel_Brick_Face_Pigment] }]
        [1 rgb <0.05, 0.06, 0.04>] }]
      [0.6 function { Peel_Brick_Face(x, y, z) } pigment_map { [0 Peel_Mortar_Pigment] [1 Peel_Brick_Face_Pigment] }]
    }
  }
  // the bricks' face rough; the joints only in the pigment (a bump of the
  // joints' function, four evaluations of it a sample, cost the far door
  // a tenth of its samples for a 2-pixel bevel)
  normal { granite 0.05 scale 0.003 }
  finish { ambient 0.04 diffuse 0.85 }
}
// a stone or concrete step, a sill: worn smooth on top, fine aggregate
#declare Peel_Step = texture {
  pigment { average pigment_map {
    [3 granite scale 0.004 color_map { [0 rgb <0.21, 0.20, 0.185>] [1 rgb <0.26, 0.25, 0.23>] }]
    [1 bozo turbulence 0.5 scale 0.12 color_map { [0 rgb <0.14, 0.135, 0.12>] [1 rgb <0.27, 0.26, 0.24>] }]
  } }
  normal { granite 0.08 scale 0.003 }
  finish { ambient 0.04 diffuse 0.8 }
}
#version Peel_Daylight_Temp;
#end
