// scenes/pipe.scene: a painted pipe standing on a floor (make pipe.png).
#version 3.7;
// dark, dirty cracks and dirt along their lips (peel.inc, "Crevices"),
// rust washed down from the openings ("Streaks")
#ifndef (Peel_Crevice) #declare Peel_Crevice = 0.85; #end
#ifndef (Peel_Lips) #declare Peel_Lips = 0.5; #end
#ifndef (Peel_Streaks) #declare Peel_Streaks = 0.85; #end
#include "peel.inc"
#include "daylight.inc"
#ifndef (Peel_Paint_File) #declare Peel_Paint_File = "materials/redoxide.inc"; #end
#ifndef (Peel_Base_File) #declare Peel_Base_File = "materials/rust.inc"; #end
#include Peel_Paint_File
#include Peel_Base_File
#include Peel_Inc("pipe")
global_settings { assumed_gamma 1.0 }
camera { location <0.12, 0.62, -1.45> look_at <0, 0.4, 0> angle 40 right x * image_width / image_height }
Peel_Daylight(45, 38)
object { Peel_Ground(<-20, -20>, <20, 20>) }
// the rendered wall it stands against, held to it by an iron clip (a pipe
// standing alone on a plain, the ground's far edge met the sky as a flat
// band across the picture)
box { <-3, 0, 0.3>, <3, 4, 0.6> texture { Peel_Render_Wall } }
#include "hardware.inc"
union {
  torus { 0.054, 0.005 scale <1, 1.6, 1> }
  box { <-0.012, -0.008, 0.05>, <0.012, 0.008, 0.3> }
  texture { Peel_Iron }
  translate y * 0.62
}
object { pipe_Object(0, Peel_Paint, Peel_Base, Peel_Underside) }
