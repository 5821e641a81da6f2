// Paint: an old oil paint gone chalky, a shutter blue faded unevenly to
// grey-blue by the sun, brush marks along y (turn it with the grain), a
// pale chalk bloom; matte. Declares Peel_Chalkblue_Paint and
// Peel_Chalkblue_Underside (and Peel_Paint and Peel_Underside: the last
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
// the paint as it was, faded and brushed
#declare Peel_Chalkblue_Fresh = pigment { average pigment_map {
    // fading: patches a hand wide, paler where the sun and rain wore it
    [3 bozo turbulence 0.6 octaves 4 scale <0.09, 0.16, 0.09>
       color_map { [0 rgb <0.07, 0.14, 0.24>] [0.45 rgb <0.11, 0.19, 0.29>] [1 rgb <0.25, 0.30, 0.35>] }]
    // brush marks: streaks along y a millimetre or two apart
    [2 bozo scale <0.003, 0.2, 0.003>
       color_map { [0 rgb <0.08, 0.14, 0.23>] [0.6 rgb <0.12, 0.19, 0.28>] [1 rgb <0.19, 0.25, 0.32>] }]
    // chalk: a fine pale bloom
    [1 granite scale 0.004 color_map { [0 rgb <0.12, 0.18, 0.26>] [1 rgb <0.32, 0.36, 0.40>] }]
} }
// chalked to a pale grey-blue in patches a forearm wide
#declare Peel_Chalkblue_Chalked = pigment {
  function { min(1, max(0, (Peel_Bozo_F(x, y, z) - 0.3) / 0.45)) * 1 / 2 }
  pigment_map { [0 Peel_Chalkblue_Fresh] [1 rgb <0.30, 0.33, 0.36>] }
  turbulence 0.7 octaves 3 scale <0.2, 0.45, 0.2>
}
#declare Peel_Chalkblue_Paint = texture {
  // weathered unevenly: the chalked paint, and dirt run down it in faint
  // streaks a few centimetres wide (one layer of patterns: a layered
  // texture would light the paint once a layer)
  pigment {
    function { min(1, max(0, (Peel_Bozo_F(x, y, z) - 0.62) / 0.33)) * 1 / 4 }
    pigment_map { [0 Peel_Chalkblue_Chalked] [1 rgb <0.035, 0.035, 0.03>] }
    turbulence <0.15, 0, 0.15> scale <0.04, 0.5, 0.04>
  }
  normal { average normal_map {
    [3 bumps 0.12 warp { turbulence <0.2, 0, 0> } scale <0.0025, 0.15, 0.0025>]
    [1 granite 0.04 scale 0.003]
  } }
  finish { ambient 0.04 diffuse 0.8 brilliance 0.8 specular 0.04 roughness 0.15 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
// the underside: the dry, chalky back of the paint, pale grey-blue, with
// the wood's dust and fibres stuck to it
#declare Peel_Chalkblue_Underside = texture {
  pigment { average pigment_map {
    [3 granite scale 0.002 color_map { [0 rgb <0.31, 0.31, 0.30>] [1 rgb <0.44, 0.44, 0.42>] }]
    [1 bozo scale <0.0004, 0.02, 0.0004> color_map { [0 rgb <0.27, 0.25, 0.22>] [0.5 rgb <0.36, 0.35, 0.31>] [1 rgb <0.40, 0.39, 0.35>] }]
  } }
  normal { granite 0.3 scale 0.0015 }
  finish { ambient 0.04 diffuse 0.8 brilliance 0.7 specular 0 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Paint = Peel_Chalkblue_Paint;
#declare Peel_Underside = Peel_Chalkblue_Underside;
