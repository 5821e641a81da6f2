// scenes/flakes.scene: a board of brittle paint, standing on the ground,
// the chips that broke off lying in front of it (docs/reference.md, "Flakes").
// make flakes.png (PAINT=, BASE= as for the figures); with Flakes_Close
// declared (povray/flakes_close.pov), a close view of the chips.
#version 3.7;
// dark, dirty cracks and dirt along their lips (peel.inc, "Crevices")
#ifndef (Peel_Crevice) #declare Peel_Crevice = 0.85; #end
#ifndef (Peel_Lips) #declare Peel_Lips = 0.5; #end
#include "peel.inc"
#include "daylight.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/chalkgreen.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/oldwood.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("flakes")
#include "edges.inc"
global_settings { assumed_gamma 1.0 }
#ifdef (Flakes_Close)
camera { location <0.42, 0.16, -0.42> look_at <0.42, 0, -0.12> angle 40 right x * image_width / image_height }
#else
camera { location <0.6, 0.95, -1.75> look_at <0.6, 0.36, 0> angle 52 right x * image_width / image_height }
#end
Peel_Daylight(45, 38)
// a chip's underside: the paint's chalky back with the base's dust on it
// (brown-grey flecks, a film of it in patches); its broken edge: the
// paint's own colour through its thickness, in the chip's shade (the
// underside's pale cream there drew a white rim round every chip)
#declare Flakes_Under = texture { Peel_Underside }
  texture { pigment { granite scale 0.0015 / Peel_Unit
    color_map { [0 rgbt <0.16, 0.12, 0.09, 0.35>] [0.5 rgbt <0.22, 0.18, 0.14, 0.7>] [1 rgbt <0.3, 0.27, 0.22, 1>] } } }
  texture { pigment { bozo scale 0.006 / Peel_Unit
    color_map { [0 rgbt <0.2, 0.17, 0.13, 0.5>] [0.6 rgbt <0.2, 0.17, 0.13, 1>] [1 rgbt <0.2, 0.17, 0.13, 1>] } } }
// Each chip its own look (the photographs' heaps: some faded chalky
// pale, some dirty, some fresh from under a lip; the backs cream, grey
// or brown with the base's dust): a tint by a crackle's cells (solid:
// one value a cell), wavy, in the board's frame, where the chip lay (its
// textures are in that frame), a cell about a chip across, so a chip is
// mostly one tint, a large one two or three (the cells pattern's cubes
// cut a chip into straight-edged patches, a pale rectangle on a green
// chip)
#declare Flakes_Cell = 0.011 / Peel_Unit;
#declare Flakes_Paint = texture { Peel_Paint }
  texture { pigment { crackle solid turbulence 0.35 scale Flakes_Cell
    color_map { [0 rgbt <0.86, 0.86, 0.8, 0.5>] [0.22 rgbt <0.86, 0.86, 0.8, 0.8>] [0.3 rgbt <0.5, 0.5, 0.5, 1>]
      [0.62 rgbt <0.5, 0.5, 0.5, 1>] [0.7 rgbt <0.18, 0.14, 0.09, 0.75>] [1 rgbt <0.14, 0.11, 0.07, 0.45>] } } }
#declare Flakes_Under = texture { Flakes_Under }
  texture { pigment { crackle solid turbulence 0.35 scale Flakes_Cell translate 7.3
    color_map { [0 rgbt <0.62, 0.6, 0.55, 0.55>] [0.35 rgbt <0.5, 0.5, 0.5, 1>] [0.6 rgbt <0.5, 0.5, 0.5, 1>]
      [1 rgbt <0.2, 0.15, 0.1, 0.45>] } } }
#declare Flakes_Edge = Peel_Chip_Edge(Peel_Paint)
// The board leans back against the wall behind it, its top edge on the
// wall (it stood upright with nothing to hold it): 18.2 degrees about its
// foot puts its back's top corner at the wall's face, z = 0.3. Its top
// edge, 2 cm of painted wood, then faces the camera.
#declare Flakes_Lean = degrees(asin((0.3 - Peel_Depth * cos(radians(18.2))) / flakes_board_Height));
union {
  object { flakes_Object(0, Peel_Paint, Peel_Base, Peel_Underside) }
  // its edges painted, worn at the arris (edges.inc)
  Peel_Board_Edges(flakes_board_Width, flakes_board_Height, Peel_Depth, flakes_board_Mask, Peel_Paint, Peel_Base)
  // the board stands 2 cm above the ground (the scene's flake.ground): on
  // a bottom rail of bare, weathered timber a little proud of its face, so
  // that it stands on something (a dark gap of the board's shade under a
  // floating board ran along its foot)
  box { <-0.004, -0.02, -0.004>, <flakes_board_Width + 0.004, 0, Peel_Depth>
    texture { Peel_Base rotate z * 90 }
    texture { pigment { bozo scale 0.01 / Peel_Unit color_map { [0 rgbf <0.55, 0.5, 0.42, 1>] [1 rgbf <0.8, 0.75, 0.66, 1>] } } } }
  translate y * 0.02
  rotate x * Flakes_Lean
}
// the chips where they fell, on the ground (the scene's y = -0.02).
// (tools/render.sh's radiosity pass needs them: without them there, the
// bands' own samples on the chips, taken where the pass had none, left
// black blotches across the ground)
#ifdef (flakes_board_Flakes_Chips)
object { flakes_board_Flakes(Flakes_Paint, Flakes_Under, Flakes_Edge) translate y * 0.02 }
// Each chip's contact shadow: the sky shut out under and just round it,
// a soft dark disc on what it rests on (radiosity's samples, a hand
// apart, miss a shade a millimetre wide; the chips floated over the
// floor as cut-outs laid on a photograph). Its radius 1.1 of the
// chip's mean radius (r, round its outline's centroid): the chip covers
// its dark middle, and where the chip is narrower the shade shows,
// fading out within a few millimetres (1.25 of its farthest point,
// darker, laid a grey halo round every chip and a dark carpet under the
// heap). 0.2 mm up: a ray through a disc 40 microns over the ground
// missed the ground (POV-Ray's least depth) and drew it black.
#ifdef (flakes_board_Flakes_Rests)
union {
  #for (k, 0, dimension_size(flakes_board_Flakes_Rests, 1) - 1)
    #local Flakes_R = flakes_board_Flakes_Rests[k];
    // (a 4-vector's .t read after scale scaled by the vector itself)
    #local Flakes_Rr = Flakes_R.t;
    disc { 0, y, 1.1
      pigment { spherical color_map { [0 rgbt <0.03, 0.03, 0.025, 1>] [0.25 rgbt <0.03, 0.03, 0.025, 0.8>]
        [0.5 rgbt <0.03, 0.03, 0.025, 0.62>] [1 rgbt <0.03, 0.03, 0.025, 0.55>] } scale 1.1 }
      scale Flakes_Rr translate <Flakes_R.x, Flakes_R.y + 0.0002, Flakes_R.z> }
  #end
  // (no light of its own: it only darkens the ground seen through it,
  // and a lit disc cost every ray through it the sun's shadow rays and
  // a radiosity look-up)
  finish { ambient 0 diffuse 0 emission 0 }
  translate y * 0.02
  no_shadow no_radiosity
}
#end
#end
// Dust where the chips lie: the paint's powder and the dirt shaken off
// with them, in ragged patches along the foot, thinning out over some
// 7 cm in front (a noise moves the edge in and out), with specks of the
// paint's green among it (the crumbs too small for a mesh)
#declare Flakes_Dust = pigment { bozo turbulence 0.7 scale <0.06, 1, 0.025>
  color_map { [0.35 rgbt <0.42, 0.41, 0.36, 1>] [0.6 rgbt <0.44, 0.43, 0.38, 0.7>] [1 rgbt <0.48, 0.47, 0.42, 0.45>] } }
#declare Flakes_Specks = pigment { granite scale 0.006
  pigment_map { [0.62 Flakes_Dust] [0.63 rgbt <0.2, 0.32, 0.27, 0.2>] [0.68 rgbt <0.46, 0.5, 0.44, 0.4>] [0.69 Flakes_Dust] } }
box { <-0.05, 0.00005, -0.2>, <flakes_board_Width + 0.05, 0.0001, -0.0005>
  texture { pigment {
    // thickest at the foot, gone some 7 cm out, in ragged patches
    function { max(0, min(1, 1 + z / 0.07 + 1.2 * (f_noise3d(x * 14, 0, z * 25) - 0.5))) }
    pigment_map { [0 rgbt 1] [0.3 rgbt 1] [0.8 Flakes_Specks] [1 Flakes_Specks] } }
    finish { ambient 0 diffuse 0.8 } }
  no_shadow }
// the rail's foot on the ground: the sky's light shut out in a thin dark
// band along it (radiosity's few samples a point miss so thin a gap)
box { <-0.03, 0.0002, -0.05>, <flakes_board_Width + 0.03, 0.0003, 0>
  pigment { gradient z scale 0.05 translate -z * 0.05
    color_map { [0 rgbt <0.02, 0.02, 0.02, 1>] [0.6 rgbt <0.02, 0.02, 0.02, 0.8>] [1 rgbt <0.02, 0.02, 0.02, 0.25>] } }
  finish { ambient 0 diffuse 0.8 }
  no_shadow no_radiosity }
object { Peel_Ground(<-20, -20>, <20, 20>) }
// the rendered wall it stands against (on an open plain the ground's far
// edge met the sky as a flat band behind the board)
box { <-3, 0, 0.3>, <4, 3, 0.6> texture { Peel_Render_Wall } }
