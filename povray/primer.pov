// The garage door painted twice (scenes/primer.scene, docs/reference.md, "Layers"): a
// top coat over a primer over the wood. `make primer.png` (and
// primer_close.png); PAINT=, BASE= choose the top coat and the base.
#version 3.7;
// the lips' dirt on the curls where they turn up (peel.inc, "The curls"):
// a layered surface's flat top coat has none, but clean, the lifted paint
// tilted to the sun read as a pale rim round every lift; at 0.4 a sheet
// turned to the low sun still read as a pale ghost band beside its
// opening, 1.37 times as bright as the paint round it (e2e look
// primer_ghost_band)
#ifndef (Peel_Lips) #declare Peel_Lips = 0.7; #end
// a crack darkest in its middle, its lips dirty (peel_flat.inc, "Cores"),
// the dirt in the openings warm
#ifndef (Peel_Core) #declare Peel_Core = 0.9; #end
#ifndef (Peel_Crevice_Colour) #declare Peel_Crevice_Colour = rgb <0.07, 0.055, 0.04>; #end
#ifndef (Primer_Close) #declare Primer_Close = 0; #end
// the thin cracks (the hairlines, the stuck cross-cracks) as even dark
// lines (peel_flat.inc, "Lines"): from afar about two thirds of a pixel (4 mm), up close two mask pixels (0.7 mm each)
#ifndef (Peel_Line_Width) #declare Peel_Line_Width = (Primer_Close ? 0.0014 : 0.0026); #end
// nearly opaque: the gloss's highlight under a line (specular 0.45 at a
// grazing sun, several times the paint's own light) showed through 0.85's
// 0.15 and read as a grey line
#ifndef (Peel_Line) #declare Peel_Line = 0.97; #end
#include "peel.inc"
// the bricks' joints without their relief, as door.pov's far view (a
// third of a pixel here, 9 % of the render)
#ifndef (Peel_Brick_Relief) #declare Peel_Brick_Relief = 0; #end
#include "daylight.inc"
// the frame crazed as the panels crack: long thin cells along y, the
// primer's white in their lines
#declare Peel_Crazed_Colour = rgb <0.62, 0.62, 0.58>;
#declare Peel_Crazed_Cell = 0.02;
#declare Peel_Crazed_Long = 10;
#declare Peel_Crazed_Dark = 0.6;
#ifndef (Primer_Close) #declare Primer_Close = 0; #end
// up close the frame's hairlines fine (from afar a line a pixel wide)
#ifndef (Peel_Crazed_Width) #declare Peel_Crazed_Width = (Primer_Close ? 0.015 : 0.045); #end
// from afar straighter (and lighter: the door, the shutters): the wander and the contrast cost
// anti-aliasing samples the far view's budget has not got
#ifndef (Peel_Crazed_Wander) #declare Peel_Crazed_Wander = (Primer_Close ? 0.3 : 0.1); #end
#include "crazed.inc"
// Peel_Paint_File and Peel_Base_File come from the header that make passes
// with +HI; without it, the defaults below.
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/gloss.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/wood.inc"; #end
#include "materials/primer.inc"
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("primer")

global_settings { assumed_gamma 1.0 max_trace_level 8 }

#ifndef (Primer_Close) #declare Primer_Close = 0; #end
#if (Primer_Close)
  // a close view of the upper middle panel, light grazing from the left so
  // the curls cast shadows and the wood shows in the cracks
  camera { location <0.99, 1.66, -0.42> look_at <0.96, 1.80, 0> angle 40 right x * image_width / image_height }
  Peel_Daylight(58, 30)
#else
  camera { location <1.2, 1.1, -4.3> look_at <1.2, 1.05, 0> angle 40 right x * image_width / image_height }
  Peel_Daylight(45, 38)
#end

// panel positions: three columns, two rows, in a 2.4 x 2.1 door
#declare Door_Panel_X = array[6] {0.10, 0.85, 1.60, 0.10, 0.85, 1.60}
#declare Door_Panel_Y = array[6] {0.10, 0.10, 0.10, 1.10, 1.10, 1.10}
#declare Door_Recess = 0.012;

// the leaf's frame of stiles and rails is door_setting.inc's (below), as
// door.pov's: its openings 2 mm inside the panels' edges, so that it
// hides the boards' sides, which would show their masks' edge column end
// on; the primer's long thin cells along the grain: up the stiles, along
// the rails
#declare Door_Frame_Lap = 0.002;
#declare Door_Rails_Along = 0;
// the panels are the surfaces p1 ... p6 of primer.inc: top coat, primer, wood
#declare Primer_T = array[3]
#declare Primer_T[0] = Peel_Paint;
// the primer with an older cream coat left on it in patches, and the
// red oxide before that (peel_layered.inc, "Older coats"; Primer_Older 0: the
// primer alone)
#ifndef (Primer_Older) #declare Primer_Older = 1; #end
#if (Primer_Older) #declare Primer_T[1] = Peel_Older_Coats(Peel_Primer_Paint, Peel_Old_Cream, Peel_Old_Red, 0.5, 0.02)
#else #declare Primer_T[1] = Peel_Primer_Paint; #end
#declare Primer_T[2] = Peel_Base;
// the primer's broken edge where it has gone to the wood, a step in its
// own shade (peel_layered.inc, "Edges between coats"; Primer_Edges 0: none)
#ifndef (Primer_Edges) #declare Primer_Edges = 1; #end
#if (Primer_Edges)
  #declare Peel_Layer_Edges = array[3];
  #declare Peel_Layer_Edges[1] = Peel_Step_Edge;
#end
#for (i, 0, 5)
  object {
    primer_Layered(Peel_Index(primer_Names, concat("p", str(i + 1, 0, 0))), Primer_T, Peel_Underside)
    translate <Door_Panel_X[i], Door_Panel_Y[i], Door_Recess>
  }
#end
// an ovolo round each panel, as door.pov's (panels.inc), in the frame's
// top coat; its orange peel gentler (the gloss's bumps broke the sun's
// highlight along the curve into glitter)
#include "panels.inc"
#declare Primer_Moulding_T = texture { Peel_Paint normal { bumps 0.008 scale 0.004 } rotate z * 90 }
#for (i, 0, 5)
  #local Primer_I = Peel_Index(primer_Names, concat("p", str(i + 1, 0, 0)));
  Peel_Panel_Moulding(Door_Panel_X[i], Door_Panel_Y[i], primer_Widths[Primer_I], primer_Heights[Primer_I], Door_Recess, Primer_Moulding_T)
#end

// the leaf's frame, the wall, the door frame, the hinges and the step
// round it (as door.pov's)
#include "door_setting.inc"
