// Large peels over a painted plaster wall (Figure 10).
// `make wall.png` (and wall_close.png); PAINT=, BASE= as usual.
#version 3.7;
// dark, dirty cracks and dirt along their lips (peel.inc, "Crevices")
#ifndef (Peel_Crevice) #declare Peel_Crevice = 0.7; #end
// the lips' dirt light: at 0.45 every lift stood in a grey halo about its
// own width from afar. (The cause, mended in peel.inc's Peel_Curl_Paint: a
// wide loose sheet lifted above a thickness is no longer cover, so the
// rings under its flat-lying paint read base all round, which the lips'
// map took as the dirtiest; what is left at 0.45 is a faint line where
// each sheet rises one thickness, the cover's edge inside it.)
#ifndef (Peel_Lips) #declare Peel_Lips = 0.15; #end
#ifndef (Peel_Crevice_Radius) #declare Peel_Crevice_Radius = 0.006; #end
#ifndef (Wall_Close) #declare Wall_Close = 0; #end
// the thin cracks (the hairlines, the stuck cross-cracks) as even dark
// lines (peel_flat.inc, "Lines"): a hairline's from afar under a pixel
// (2.2 mm; 2.6 mm before the lines' weights), up close two mask pixels (1
// mm each); an open crack's up to twice that (the lines map's weight:
// docs/model.md, "Hairlines inside the cells")
#ifndef (Peel_Line_Width) #declare Peel_Line_Width = (Wall_Close ? 0.002 : 0.0022); #end
#ifndef (Peel_Line) #declare Peel_Line = 0.85; #end
// dirt run down from every crack and opening, darkest on its lower lip
// (peel_flat.inc, "Runs")
#ifndef (Peel_Runs) #declare Peel_Runs = 0.55; #end
#include "peel.inc"
// the sun low and to the side (Peel_Daylight below), grazing the paint
// so its relief shows; brighter than daylight.inc's to keep the lit
// face's exposure (a sun at a lower angle to the face lights it less)
#ifndef (Wall_Close) #declare Wall_Close = 0; #end
#ifndef (Peel_Sun_Colour) #declare Peel_Sun_Colour = rgb <1.45, 1.36, 1.2> * (Wall_Close ? 1.2 : 1.3); #end
#include "daylight.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/rollerpaint.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/limeplaster.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
// from afar the curls are specks that change the bounced light nowhere:
// tools/render.sh's radiosity pass (Peel_Rad_Pass) leaves them out, and
// parses in a fraction of the time; the bands have them
#ifndef (Wall_Close) #declare Wall_Close = 0; #end
#ifdef (Peel_Rad_Pass) #if (!Wall_Close & Peel_Rad_Pass) #declare Peel_No_Curls = 1; #end #end
#include Peel_Inc("wall")

global_settings { assumed_gamma 1.0 max_trace_level 8 }

#ifndef (Wall_Close) #declare Wall_Close = 0; #end
#if (Wall_Close)
  camera { location <1.55, 0.35, -0.65> look_at <1.62, 0.52, 0> angle 45 right x * image_width / image_height }
  Peel_Daylight(68, 24)
#else
  camera { location <1.0, 0.75, -2.45> look_at <1.0, 0.75, 0> angle 46 right x * image_width / image_height }
  // from afar a penumbra is a pixel or two: a 3 x 3 sun is enough
  #ifndef (Peel_Sun_Samples) #declare Peel_Sun_Samples = 3; #end
  Peel_Daylight(64, 28)
#end

object { wall_Object(Peel_Index(wall_Names, "wall"), Peel_Paint, Peel_Base, Peel_Underside) }
// an outside wall: more of the same wall round the simulated panel (the
// same paint over it, sound: the panel is where it failed; a grey border
// of another texture read as a picture's mat), a concrete plinth at its
// foot, proud of it, the ground in front
box { <-3, 0, 0.0005>, <5, 4, 0.3> texture { Peel_Paint } }
box { <-3, -0.12, -0.025>, <5, 0.0, 0.05> Peel_Stone(<-3, -0.12, -0.025>, <5, 0.0, 0.05>, 0.0005) }
object { Peel_Ground(<-20, -20>, <20, 20>) translate -y * 0.12 }
