// Paint: an old oil paint gone chalky, a bottle green faded unevenly to
// grey-green by the sun, brush marks along y (the grain), dust in the
// brush furrows; matte. Declares Peel_Chalkgreen_Paint and
// Peel_Chalkgreen_Underside (and Peel_Paint and Peel_Underside: the last
// material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
// (a pigment_map blending two entries evaluates both, and here both held
// the same paint: [k0 P] [k1 average { [a P] [b C] }] evaluated P twice,
// and the streaks' map the chalked paint twice again, Fresh up to four
// times a point. The same blend as one entry against the colour: P
// towards C by b / (a + b) of the ramp from k0 to k1, on the pattern as a
// function; the warps and the scale stay the pigment's, so every point is
// the one it was: the same colours, docs/performance.md)
#ifndef (Peel_Bozo_F) #declare Peel_Bozo_F = function { pattern { bozo } } #end
#include "weather.inc"
// the paint as it was, faded and brushed
#declare Peel_Chalkgreen_Fresh = pigment { average pigment_map {
    // fading: patches a hand wide, paler where the sun and rain wore it
    [3 bozo turbulence 0.6 octaves 4 scale <0.09, 0.16, 0.09>
       color_map { [0 rgb <0.030, 0.100, 0.068>] [0.45 rgb <0.045, 0.120, 0.085>] [1 rgb <0.11, 0.165, 0.135>] }]
    // brush marks: streaks along y a millimetre or two apart
    [2 bozo scale <0.003, 0.2, 0.003>
       color_map { [0 rgb <0.035, 0.095, 0.065>] [0.6 rgb <0.055, 0.125, 0.09>] [1 rgb <0.09, 0.16, 0.125>] }]
    // chalk: a fine pale bloom
    [1 granite scale 0.004 color_map { [0 rgb <0.06, 0.12, 0.09>] [1 rgb <0.16, 0.20, 0.17>] }]
} }
// chalked to a pale grey-green in patches a forearm wide
#declare Peel_Chalkgreen_Chalked = pigment {
  function { min(1, max(0, (Peel_Bozo_F(x, y, z) - 0.3) / 0.45)) * 1 / 2 }
  pigment_map { [0 Peel_Chalkgreen_Fresh] [1 rgb <0.19, 0.23, 0.20>] }
  turbulence 0.7 octaves 3 scale <0.2, 0.45, 0.2>
}
// weathered unevenly: the chalked paint, and dirt run down it in faint
// streaks a few centimetres wide (one layer of patterns: a layered texture would
// light the paint once a layer; the dirt's blend one entry against the
// colour, as the chalk's)
#declare Peel_Chalkgreen_Pigment = pigment {
  function { min(1, max(0, (Peel_Bozo_F(x, y, z) - 0.62) / 0.33)) * 1 / 4 }
  pigment_map { [0 Peel_Chalkgreen_Chalked] [1 rgb <0.03, 0.035, 0.025>] }
  turbulence <0.15, 0, 0.15> scale <0.04, 0.5, 0.04>
}
#declare Peel_Chalkgreen_Paint = texture {
  // where it stands (Peel_Weather, weather.inc): the part's own tint and
  // chalk, lighter at the top, dirt and mud at the foot
  #ifdef (Peel_Weather)
    pigment { Peel_Weather_Pigment(Peel_Chalkgreen_Pigment, Peel_Weather[0], Peel_Weather[1], Peel_Weather_Tint,
                                   Peel_Weather[2], Peel_Weather[3], Peel_Weather[4]) }
  #else
    pigment { Peel_Chalkgreen_Pigment }
  #end
  normal { average normal_map {
    [3 bumps 0.12 warp { turbulence <0.2, 0, 0> } scale <0.0025, 0.15, 0.0025>]
    [1 granite 0.04 scale 0.003]
  } }
  finish { ambient 0.04 diffuse 0.8 brilliance 0.8 specular 0.04 roughness 0.15 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
// the underside: the dry, chalky back of the paint, pale grey-green, with
// the wood's dust and fibres stuck to it
#declare Peel_Chalkgreen_Underside = texture {
  pigment { average pigment_map {
    [3 granite scale 0.002 color_map { [0 rgb <0.30, 0.31, 0.27>] [1 rgb <0.42, 0.42, 0.38>] }]
    [1 bozo scale <0.0004, 0.02, 0.0004> color_map { [0 rgb <0.27, 0.25, 0.22>] [0.5 rgb <0.36, 0.35, 0.31>] [1 rgb <0.40, 0.39, 0.35>] }]
  } }
  normal { granite 0.3 scale 0.0015 }
  finish { ambient 0.04 diffuse 0.8 brilliance 0.7 specular 0 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Paint = Peel_Chalkgreen_Paint;
#declare Peel_Underside = Peel_Chalkgreen_Underside;
