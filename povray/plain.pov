// scenes/plain.scene: a board with only a name and a size, the defaults'
// look. make plain.png (PAINT=, BASE= as for the figures).
#version 3.7;
// dark, dirty cracks and dirt along their lips (peel.inc, "Crevices")
#ifndef (Peel_Crevice) #declare Peel_Crevice = 0.85; #end
#ifndef (Peel_Lips) #declare Peel_Lips = 0.5; #end
// a crack darkest in its middle, its lips dirty (peel_flat.inc, "Cores"),
// the dirt in the openings warm
#ifndef (Peel_Core) #declare Peel_Core = 0.9; #end
#ifndef (Peel_Crevice_Colour) #declare Peel_Crevice_Colour = rgb <0.07, 0.055, 0.04>; #end
// the thin cracks (the hairlines) as even dark lines (peel_flat.inc,
// "Lines"): about a pixel (1.7 mm) at this distance
#ifndef (Peel_Line_Width) #declare Peel_Line_Width = 0.0018; #end
#ifndef (Peel_Line) #declare Peel_Line = 0.85; #end
// dirt run down from every crack and opening, darkest on its lower lip
// (peel_flat.inc, "Runs")
#ifndef (Peel_Runs) #declare Peel_Runs = 0.7; #end
#include "peel.inc"
#include "daylight.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/chalkgreen.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/oldwood.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("plain")
global_settings { assumed_gamma 1.0 }
camera { location <-0.08, 0.30, -1.45> look_at <0.47, 0.37, 0> angle 50 right x * image_width / image_height }
Peel_Daylight(45, 38)
// the board turned a little away on its right and seen a little from the
// left, so that its left edge, 2 cm of painted wood (edges.inc), shows
// beside its face (square on, a board's edges are out of sight)
#include "edges.inc"
union {
  object { plain_Object(0, Peel_Paint, Peel_Base, Peel_Underside) }
  Peel_Board_Edges(plain_board_Width, plain_board_Height, Peel_Depth, plain_board_Mask, Peel_Paint, Peel_Base)
  rotate -y * 18 translate -z * 0.12
}
object { Peel_Ground(<-20, -20>, <20, 20>) }
// a brick wall behind it (on an open plain the ground's far edge met the
// sky as a flat band behind the board)
box { <-3, 0, 0.25>, <4, 3, 0.5> texture { Peel_Brick_Wall } }
