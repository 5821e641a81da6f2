// Paint: red-oxide primer-topcoat as pipes and railings wear it, years
// old: a brick red gone chalky and pink-brown in patches, brush marks
// along y, grime settled in them; matte. Declares Peel_Redoxide_Paint and
// Peel_Redoxide_Underside (and Peel_Paint and Peel_Underside: the last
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
#declare Peel_Redoxide_Fresh = pigment { average pigment_map {
    // fading: patches a hand wide, paler and pinker where the sun wore it
    [3 bozo turbulence 0.6 octaves 4 scale <0.08, 0.14, 0.08>
       color_map { [0 rgb <0.075, 0.018, 0.012>] [0.45 rgb <0.11, 0.028, 0.018>] [0.8 rgb <0.15, 0.05, 0.035>] [1 rgb <0.22, 0.10, 0.08>] }]
    // brush marks along y
    [2 bozo scale <0.0025, 0.18, 0.0025>
       color_map { [0 rgb <0.085, 0.022, 0.014>] [0.6 rgb <0.105, 0.03, 0.02>] [1 rgb <0.13, 0.045, 0.032>] }]
    // chalk bloom and dust
    [1 granite scale 0.004 color_map { [0 rgb <0.08, 0.03, 0.02>] [1 rgb <0.20, 0.12, 0.10>] }]
} }
// chalked paler in patches a forearm wide
#declare Peel_Redoxide_Chalked = pigment {
  function { min(1, max(0, (Peel_Bozo_F(x, y, z) - 0.3) / 0.45)) * 1 / 2 }
  pigment_map { [0 Peel_Redoxide_Fresh] [1 rgb <0.24, 0.14, 0.12>] }
  turbulence 0.7 octaves 3 scale <0.2, 0.45, 0.2>
}
#declare Peel_Redoxide_Paint = texture {
  // weathered unevenly: the chalked paint, and dirt run down it in faint
  // streaks a few centimetres wide (one layer of patterns: a layered
  // texture would light the paint once a layer)
  pigment {
    function { min(1, max(0, (Peel_Bozo_F(x, y, z) - 0.62) / 0.33)) * 1 / 4 }
    pigment_map { [0 Peel_Redoxide_Chalked] [1 rgb <0.03, 0.02, 0.015>] }
    turbulence <0.15, 0, 0.15> scale <0.035, 0.45, 0.035>
  }
  normal { average normal_map {
    [3 bumps 0.1 warp { turbulence <0.2, 0, 0> } scale <0.002, 0.12, 0.002>]
    [1 granite 0.04 scale 0.003]
  } }
  finish { ambient 0.04 diffuse 0.8 brilliance 0.8 specular 0.04 roughness 0.15 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
// the underside: the dry back of the paint, a dull orange-pink primer
// with rust dust on it
#declare Peel_Redoxide_Underside = texture {
  pigment { average pigment_map {
    [3 granite scale 0.002 color_map { [0 rgb <0.30, 0.14, 0.08>] [1 rgb <0.42, 0.22, 0.14>] }]
    [1 bozo scale 0.003 color_map { [0 rgb <0.18, 0.07, 0.03>] [0.6 rgb <0.34, 0.16, 0.09>] [1 rgb <0.38, 0.19, 0.11>] }]
  } }
  normal { granite 0.3 scale 0.0015 }
  finish { ambient 0.04 diffuse 0.8 brilliance 0.7 specular 0 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Paint = Peel_Redoxide_Paint;
#declare Peel_Underside = Peel_Redoxide_Underside;
