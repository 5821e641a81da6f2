// daylight.inc: outdoor light for peel's figures: a sun, a sky and the
// light they bounce (radiosity), a ground, a rendered wall.
//
//   #include "daylight.inc"
//   Peel_Daylight(Azimuth, Elevation)  the sun, Azimuth degrees to the left
//                                      of the camera's back (-z), Elevation
//                                      above the horizon; and the sky
//   object { Peel_Ground(<X0, Z0>, <X1, Z1>) }   concrete at y = 0
//   texture { Peel_Render_Wall }        an old rendered (stuccoed) wall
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
    [2 granite scale 0.03 color_map { [0 rgb 0.14] [0.5 rgb 0.17] [1 rgb 0.19] }]
    [1 bozo turbulence 0.6 scale 0.5 color_map { [0 rgb <0.08, 0.08, 0.07>] [1 rgb <0.20, 0.19, 0.17>] }]
  } }
  normal { granite 0.1 scale 0.02 }
  finish { ambient 0.04 diffuse 0.8 }
}
#macro Peel_Ground(Corner0, Corner1)
  box { <Corner0.x, -0.1, Corner0.y>, <Corner1.x, 0, Corner1.y> texture { Peel_Concrete } }
#end

// an old rendered wall, limewashed, off-white and dirty
#declare Peel_Render_Wall = texture {
  pigment { average pigment_map {
    [2 granite scale 0.05 color_map { [0 rgb <0.38, 0.35, 0.30>] [1 rgb <0.46, 0.43, 0.38>] }]
    [1 bozo turbulence 0.7 scale <0.4, 0.25, 0.4> color_map { [0 rgb <0.34, 0.31, 0.27>] [1 rgb <0.46, 0.44, 0.40>] }]
  } }
  normal { average normal_map { [1 granite 0.08 scale 0.01] [2 bumps 0.35 scale 0.06] } }
  finish { ambient 0.04 diffuse 0.85 }
}
#version Peel_Daylight_Temp;
#end
