// paintface.inc: the face of an old paint, for the paints that include it
// (chalkgreen, chalkblue, redoxide: brushed; rollerpaint: rolled). Each is
// one function, 0 (dirty, dark) to 1 (chalked, pale), that a paint maps
// through its own colour map: one pattern, no pigment_map, so the paint
// is evaluated once a point and every part keeps its own scale (metres,
// before the paint's scale by 1 / Peel_Unit):
//
//   Peel_Face_Brushed_F(x, y, z)   brushed along y (the grain)
//   Peel_Face_Rolled_F(x, y, z)    rolled on (a wall, a plaster)
//
// What makes up both: chalk in patches a forearm wide, dirt run down in
// streaks a few centimetres wide, and a speckle of dirt a fraction of a
// millimetre to a millimetre across (the photographs' cells: fl187). Each
// face weathers its own way (one shared mottle of round blotches read as
// marble on the wood and the wall alike): paint on wood fades and greys
// along the grain, in long patches a hand wide and grime in streaks a few
// millimetres wide and centimetres long, as the rain runs down the boards;
// paint on a wall fades in broad soft patches with the damp, its grime in
// tide marks (the thin irregular rings a drying damp patch leaves) round
// fainter blotches. The brushed face adds brush marks: streaks along y a few millimetres apart,
// wandering, a few centimetres to a decimetre long, strong in some
// strokes and gone in others (no two alike, no regular stripe); the
// rolled face the roller's stipple, a mottle of a millimetre or two, and
// its laps as broad faint patches, not bands.
// (The paints' earlier pigment_maps nested each pattern inside the next
// one's scale: the brush marks came out 24 um across and the fading 0.7
// mm, an even vertical pinstripe from any distance.)
#ifndef (Peel_Paintface_Temp)
#declare Peel_Paintface_Temp = version;
#version 3.7;
// the wood's: fading in long patches, grime in streaks along the grain
#declare Peel_Face_Fade_F = function { pattern { bozo turbulence <0.2, 0, 0.2> octaves 2 scale <0.05, 0.3, 0.05> } }
#declare Peel_Face_Blotch_F = function { pattern { bozo warp { turbulence <0.5, 0, 0.5> octaves 2 } scale <0.006, 0.025, 0.006> } }
// the wall's: broad soft patches, and the damp's tide marks (the edges of
// a slow noise's high patches: a thin band at one level of it)
// (two noises of two octaves, as the wood's: a third, and a third
// octave, cost the close wall a tenth)
#declare Peel_Face_Damp_F = function { pattern { bozo turbulence 0.6 octaves 2 scale 0.16 } }
#declare Peel_Face_Tide_F = function { pattern { bozo turbulence 0.35 octaves 2 scale 0.07 } }
#declare Peel_Face_Chalk_F = function { pattern { bozo turbulence 0.7 octaves 2 scale <0.2, 0.45, 0.2> } }
#declare Peel_Face_Dirt_F = function { pattern { bozo warp { turbulence <0.3, 0, 0.3> octaves 2 } scale <0.04, 0.5, 0.04> } }
// the speckle: the top of a fine noise, a few specks a square centimetre
#declare Peel_Face_Speck_F = function { pattern { bozo scale 0.00045 } }
#declare Peel_Face_Grain_F = function { pattern { bozo scale 0.0012 } }
// the brush marks: a noise drawn out along y whose columns wander
// (turbulence across), and the strokes that hold them (a coarser noise:
// where it is low the brush left none)
#declare Peel_Face_Brush_F = function { pattern { bozo warp { turbulence <0.8, 0, 0> octaves 2 } scale <0.0016, 0.03, 0.0016> } }
#declare Peel_Face_Bristle_F = function { pattern { bozo scale <0.0007, 0.012, 0.0007> } }
#declare Peel_Face_Stroke_F = function { pattern { bozo scale <0.012, 0.05, 0.012> } }
// the roller's stipple
#declare Peel_Face_Stipple_F = function { pattern { bozo scale 0.0011 } }
#declare Peel_Face_Laps_F = function { pattern { bozo turbulence 0.3 octaves 2 scale <0.25, 0.6, 0.25> } }
// what both share: about 0.5 at the mean, 0.1 or so either way (the
// wood's fading and grime, or the wall's, added by each face)
#declare Peel_Face_Common_F = function(x, y, z) {
  0.5 + 0.22 * min(1, max(0, (Peel_Face_Chalk_F(x, y, z) - 0.35) / 0.4))
  - 0.22 * min(1, max(0, (Peel_Face_Dirt_F(x, y, z) - 0.55) / 0.35))
  - 0.35 * min(1, max(0, (Peel_Face_Speck_F(x, y, z) - 0.63) * 6))
  - 0.15 * min(1, max(0, (Peel_Face_Grain_F(x, y, z) - 0.6) * 4))
}
#declare Peel_Face_Brushed_F = function(x, y, z) {
  min(1, max(0, Peel_Face_Common_F(x, y, z)
    + 0.45 * (Peel_Face_Fade_F(x, y, z) - 0.5) + 0.55 * (Peel_Face_Blotch_F(x, y, z) - 0.5)
    + (0.45 * (Peel_Face_Brush_F(x, y, z) - 0.5) + 0.3 * (Peel_Face_Bristle_F(x, y, z) - 0.5))
      * min(1, max(0, (Peel_Face_Stroke_F(x, y, z) - 0.45) * 4))))
}
// the tide noise's blotch and its marks (the noise read once: an argument)
#declare Peel_Face_Tide_Of = function(Peel_FT_V) { 0.25 * (Peel_FT_V - 0.5) - 0.2 * max(0, 1 - abs(Peel_FT_V - 0.62) * 14) }
#declare Peel_Face_Rolled_F = function(x, y, z) {
  min(1, max(0, Peel_Face_Common_F(x, y, z)
    + 0.55 * (Peel_Face_Damp_F(x, y, z) - 0.5) + Peel_Face_Tide_Of(Peel_Face_Tide_F(x, y, z))
    + 0.25 * (Peel_Face_Stipple_F(x, y, z) - 0.5)
    + 0.15 * (Peel_Face_Laps_F(x, y, z) - 0.5)))
}
// the brush marks' ridges, in the strokes only (the same stroke pattern
// as the colour's; elsewhere the paint's fine grain, bumps: a granite normal
// is sampled four times a point, six octaves each), half a millimetre (at
// 1.5 mm a raking sun spotted the door's edges like a leopard's coat): the
// body of a normal
#declare Peel_Face_Brushed_Normal = normal {
  function { Peel_Face_Stroke_F(x, y, z) }
  normal_map {
    [0.4 bumps 0.05 scale 0.0005]
    [0.7 bumps 0.15 warp { turbulence <0.8, 0, 0> octaves 2 } scale <0.0016, 0.03, 0.0016>]
  }
}
#version Peel_Paintface_Temp;
#end
