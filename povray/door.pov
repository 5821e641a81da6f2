// A painted garage door of six panels, cracked and peeling (Figure 8).
// Render with `make door.png` (PAINT=, BASE=, WIDTH=, HEIGHT=, QUALITY=).
#version 3.7;
// dark, dirty cracks and dirt along their lips (peel.inc, "Crevices")
#ifndef (Peel_Crevice) #declare Peel_Crevice = 0.92; #end
// the reach of the crevices' darkening: wider from afar, where a crack is
// a pixel or two and must read as a dark line; up close the wood's grain
// shows in the wider openings
#ifndef (Door_Close) #declare Door_Close = 0; #end
#ifndef (Peel_Crevice_Radius) #declare Peel_Crevice_Radius = (Door_Close ? 0.003 : 0.006); #end
// from afar the lips' dirt darker: it lies only where the base shows (the
// cover map), and the cracks must read against the weathered paint
#ifndef (Peel_Lips) #declare Peel_Lips = (Door_Close ? 0.5 : 0.7); #end
// a crack darkest in its middle, its lips dirty (peel_flat.inc, "Cores"),
// the dirt in the openings warm (neutral, the grey wood read slate blue
// in the sky's light)
#ifndef (Peel_Core) #declare Peel_Core = 0.9; #end
#ifndef (Peel_Crevice_Colour) #declare Peel_Crevice_Colour = rgb <0.07, 0.055, 0.04>; #end
// the thin cracks (the hairlines, the stuck cross-cracks) as even dark
// lines (peel_flat.inc, "Lines"): a hairline's from afar half a pixel
// (4 mm; 2.6 mm before the lines' weights), up close two mask pixels (0.7
// mm each); an open crack's up to twice that (the lines map's weight:
// docs/model.md, "Hairlines inside the cells"), so from afar the old wide
// cracks read darker than the young hairlines, at the old cost
#ifndef (Peel_Line_Width) #declare Peel_Line_Width = (Door_Close ? 0.0014 : 0.0020); #end
#ifndef (Peel_Line) #declare Peel_Line = 0.85; #end
// dirt run down from every crack and opening, darkest on its lower lip
// (peel_flat.inc, "Runs")
#ifndef (Peel_Runs) #declare Peel_Runs = 0.7; #end
#include "peel.inc"
// the sun low and to the side (Peel_Daylight below), grazing the paint
// so its relief shows; brighter than daylight.inc's to keep the lit
// face's exposure (a sun at a lower angle to the face lights it less)
#ifndef (Door_Close) #declare Door_Close = 0; #end
#ifndef (Peel_Sun_Colour) #declare Peel_Sun_Colour = rgb <1.45, 1.36, 1.2> * (Door_Close ? 1.2 : 1.25); #end
// the bricks' joints without their relief (Peel_Brick_Relief): from afar a
// pixel is 6 mm, the worn arris's slope a third of one, and its normal
// (four evaluations of the joints' function a sample) cost the far door
// 9 % of its render; the close view shows no bricks
#ifndef (Peel_Brick_Relief) #declare Peel_Brick_Relief = 0; #end
#include "daylight.inc"
// Peel_Paint_File and Peel_Base_File come from the header that make passes
// with +HI; without it, the defaults below.
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/chalkgreen.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/oldwood.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
// from afar the curls are specks that change the bounced light nowhere:
// tools/render.sh's radiosity pass (Peel_Rad_Pass) leaves them out, and
// parses in a fraction of the time; the bands have them
#ifndef (Door_Close) #declare Door_Close = 0; #end
#ifdef (Peel_Rad_Pass) #if (!Door_Close & Peel_Rad_Pass) #declare Peel_No_Curls = 1; #end #end
// from afar the curls of the simulation's draft file (door_draft.inc:
// rows 6 mm apart along a crack, a pixel and a half at this distance,
// every other column across): each band parses them in a third of the
// time (docs/performance.md); the close view and a film's frames
// (Peel_Animate) keep the full curls
#ifndef (Peel_Animate) #if (!Door_Close & file_exists("door_draft.inc")) #declare Door_Far_Curls = 1; #end #end
#ifdef (Door_Far_Curls) #include "door_draft.inc" #else #include Peel_Inc("door") #end

global_settings { assumed_gamma 1.0 max_trace_level 8 }

#ifndef (Door_Close) #declare Door_Close = 0; #end
#if (Door_Close)
  // a close view of the upper middle panel's bottom, where the rain stands
  // on the rail (scenes/door.scene, exposure), light grazing from the left
  // so the curls cast shadows and the wood shows in the cracks
  camera { location <0.99, 1.08, -0.42> look_at <0.96, 1.22, 0> angle 40 right x * image_width / image_height }
  Peel_Daylight(66, 24)
#else
  camera { location <1.2, 1.1, -4.3> look_at <1.2, 1.05, 0> angle 40 right x * image_width / image_height }
  // from afar a penumbra is a pixel or two: a 3 x 3 sun is enough
  #ifndef (Peel_Sun_Samples) #declare Peel_Sun_Samples = 3; #end
  Peel_Daylight(60, 30)
#end

// panel positions: three columns, two rows, in a 2.4 x 2.1 door
#declare Door_Panel_X = array[6] {0.10, 0.85, 1.60, 0.10, 0.85, 1.60}
#declare Door_Panel_Y = array[6] {0.10, 0.10, 0.10, 1.10, 1.10, 1.10}
#declare Door_Recess = 0.012;

// the leaf's frame of stiles and rails is door_setting.inc's (below): the
// same paint as the panels, crazed with age (crazed.inc: hairlines along
// the stiles' grain and the rails')
#ifndef (Door_Close) #declare Door_Close = 0; #end
// up close the frame's hairlines fine (from afar a line a pixel wide)
#ifndef (Peel_Crazed_Width) #declare Peel_Crazed_Width = (Door_Close ? 0.015 : 0.045); #end
// from afar straighter and lighter: the wander and the contrast cost
// anti-aliasing samples the far view's budget has not got
#ifndef (Peel_Crazed_Wander) #declare Peel_Crazed_Wander = (Door_Close ? 0.3 : 0.1); #end
#ifndef (Peel_Crazed_Dark) #declare Peel_Crazed_Dark = (Door_Close ? 0.75 : 0.55); #end
// Each panel weathered its own way (weather.inc; a paint that reads it,
// chalkgreen.inc, is included again for each): the top row faded and
// chalked more (the sun), the bottom row dirtier, mud splashed up on its
// foot; two panels repainted at another time (p2 a bluer green, p6 a
// yellower one), each panel its own stretch of the paint's streaks. The
// frame's paint after them: foot to top of the door, the bottom rail
// splashed (door_setting.inc).
#include "weather.inc"
#ifndef (Door_Weather) #declare Door_Weather = 1; #end
//                      fade  tint weight  dirt splash
#declare Door_Fade = array[6] {0.12, 0.05, 0.20, 0.45, 0.25, 0.32}
#declare Door_TintW = array[6] {0.03, 0.22, 0.05, 0.03, 0.06, 0.15}
#declare Door_Dirt = array[6] {0.60, 0.45, 0.80, 0.20, 0.15, 0.25}
#declare Door_Splash = array[6] {0.85, 0.70, 1.00, 0.00, 0.00, 0.00}
#declare Door_Tint = array[6] {rgb <0.10, 0.12, 0.09>, rgb <0.015, 0.085, 0.10>, rgb <0.12, 0.12, 0.09>,
                               rgb <0.14, 0.15, 0.12>, rgb <0.10, 0.12, 0.10>, rgb <0.16, 0.165, 0.10>}
#macro Door_Weather_Paint(Height, Fade, Tint, TintW, Dirt, Splash, Shift, Up)
  #if (Door_Weather)
    Peel_Weather_Set(Height, Fade, Tint, TintW, Dirt, Splash, Shift, Up)
    #include Peel_Paint_File
  #end
#end
// where the paint has gone: the wood with the door's older coats left on
// it in patches (peel_layered.inc, "Older coats"): a cream, and under it
// an earlier green; up close only (Door_Older 0: the bare wood): from
// afar an opening is a pixel or two, the coats only tint its line, and
// their layer is lit once more wherever the wood shows
#ifndef (Door_Older) #declare Door_Older = Door_Close; #end
#if (Door_Older) #declare Door_Base = Peel_Older_Coats(Peel_Base, Peel_Old_Cream, Peel_Old_Green, 0.45, 0.02)
#else #declare Door_Base = texture { Peel_Base } #end
// the panels are the surfaces p1 ... p6 of door.inc
#for (i, 0, 5)
  #local Door_I = Peel_Index(door_Names, concat("p", str(i + 1, 0, 0)));
  Door_Weather_Paint(door_Heights[Door_I], Door_Fade[i], Door_Tint[i], Door_TintW[i], Door_Dirt[i], Door_Splash[i],
                     <0.37 * i, 0.61 * i, 0>, y)
  object {
    door_Object(Door_I, Peel_Paint, Door_Base, Peel_Underside)
    translate <Door_Panel_X[i], Door_Panel_Y[i], Door_Recess>
  }
#end
// the frame, foot to top of the door (world space)
Door_Weather_Paint(2.1, 0.25, rgb <0.10, 0.12, 0.09>, 0.03, 0.5, 1.0, <0, 0, 0>, y)
// an ovolo round each panel, from the frame's face down onto it, in the
// frame's crazed paint (panels.inc), its brush marks along the moulding
#include "panels.inc"
#include "crazed.inc"
// (the frame's weather along x before the quarter turn, then back)
#if (Door_Weather) #declare Peel_Weather_Up = x; #include Peel_Paint_File #end
#declare Door_Moulding_Paint = texture { Peel_Paint rotate z * 90 }
#if (Door_Weather) #declare Peel_Weather_Up = y; #include Peel_Paint_File #end
// (from afar the moulding is three pixels wide: its crazing, a pixel's
// contrast the anti-aliasing samples, only up close)
#declare Door_Moulding_T = texture { #if (Door_Close) Peel_Crazed(Door_Moulding_Paint, 0) #else Door_Moulding_Paint #end }
#for (i, 0, 5)
  #local Door_I = Peel_Index(door_Names, concat("p", str(i + 1, 0, 0)));
  Peel_Panel_Moulding(Door_Panel_X[i], Door_Panel_Y[i], door_Widths[Door_I], door_Heights[Door_I], Door_Recess, Door_Moulding_T)
#end

#include "door_setting.inc"
