// Paint: an old emulsion rolled on a wall, a pale grey-blue gone chalky and
// faded in broad patches, the roller's stipple (an orange-peel texture of
// a millimetre or two) and its faint laps; matte. Declares
// Peel_Rollerpaint_Paint and Peel_Rollerpaint_Underside (and Peel_Paint and
// Peel_Underside: the last material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
// (a pigment_map blending two entries evaluates both, and here both held
// the same paint: [k0 P] [k1 average { [a P] [b C] }] evaluated P twice,
// and the streaks' map the chalked paint twice again, Fresh up to four
// times a point. The same blend as one entry against the colour: P
// towards C by b / (a + b) of the ramp from k0 to k1, on the pattern as a
// function; the warps and the scale stay the pigment's, so every point is
// the one it was: the same colours, docs/performance.md)
#ifndef (Peel_Bozo_F) #declare Peel_Bozo_F = function { pattern { bozo } } #end
// the paint as it was, faded and rolled
#declare Peel_Rollerpaint_Fresh = pigment { average pigment_map {
    // faded in patches, darker where dirt ran down
    [3 bozo turbulence 0.7 octaves 4 scale <0.12, 0.2, 0.12>
       color_map { [0 rgb <0.15, 0.21, 0.28>] [0.5 rgb <0.21, 0.27, 0.33>] [1 rgb <0.33, 0.36, 0.38>] }]
    // the roller's laps: wide faint bands along y
    [1 gradient x turbulence 0.3 scale 0.22 color_map { [0 rgb <0.28, 0.34, 0.40>] [0.9 rgb <0.31, 0.37, 0.43>] [1 rgb <0.24, 0.30, 0.36>] }]
    // stipple and chalk
    [1 granite scale 0.004 color_map { [0 rgb <0.22, 0.28, 0.34>] [1 rgb <0.42, 0.46, 0.50>] }]
} }
// chalked paler in patches a forearm wide
#declare Peel_Rollerpaint_Chalked = pigment {
  function { min(1, max(0, (Peel_Bozo_F(x, y, z) - 0.3) / 0.45)) * 1 / 4 }
  pigment_map { [0 Peel_Rollerpaint_Fresh] [1 rgb <0.38, 0.40, 0.42>] }
  turbulence 0.7 octaves 3 scale <0.2, 0.45, 0.2>
}
#declare Peel_Rollerpaint_Paint = texture {
  // weathered unevenly: the chalked paint, and dirt run down it in faint
  // streaks a few centimetres wide (one layer of patterns: a layered
  // texture would light the paint once a layer)
  pigment {
    function { min(1, max(0, (Peel_Bozo_F(x, y, z) - 0.7) / 0.28)) * 1 / 7 }
    pigment_map { [0 Peel_Rollerpaint_Chalked] [1 rgb <0.08, 0.075, 0.065>] }
    turbulence <0.15, 0, 0.15> scale <0.08, 0.6, 0.08>
  }
  // the stipple's slopes are a few degrees: stronger bumps (0.25) turned
  // every grain a sun lower than the surface's own light could reach,
  // white specks over the shade by a curved body's terminator (the ball,
  // the vase)
  normal { average normal_map {
    [3 bumps 0.08 scale 0.0012]
    [1 bumps 0.06 scale 0.006]
  } }
  finish { ambient 0.04 diffuse 0.82 brilliance 0.8 specular 0.02 roughness 0.2 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
// the underside: dry and chalky, the plaster's dust on it
#declare Peel_Rollerpaint_Underside = texture {
  pigment { average pigment_map {
    [3 granite scale 0.002 color_map { [0 rgb <0.36, 0.35, 0.32>] [1 rgb <0.48, 0.46, 0.42>] }]
    [1 bozo scale 0.004 color_map { [0 rgb <0.30, 0.27, 0.22>] [1 rgb <0.46, 0.44, 0.40>] }]
  } }
  normal { granite 0.3 scale 0.0015 }
  finish { ambient 0.04 diffuse 0.8 brilliance 0.7 specular 0 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Paint = Peel_Rollerpaint_Paint;
#declare Peel_Underside = Peel_Rollerpaint_Underside;
