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
// The pipe goes on up out of the picture: above the painted length (the
// scene's 0.8 m) a socket joint and more of the same pipe, so its shadow
// runs on up the wall as the pipe does (it ended in a round top a third
// of the way down the wall while the pipe ran out of the frame).
union {
  difference {
    cylinder { y * 0.785, y * 0.835, 0.058 }
    cylinder { y * 0.78, y * 0.84, 0.049 }
  }
  cylinder { y * 0.799, y * 4, 0.0503 }
  texture { Peel_Paint }
}
// A holderbat (a pipe clip on a stand-off) holds it to the wall: a band
// round the pipe with two lugs bolted together, a flat bar back to a plate
// screwed to the wall (a thin rod cast a hairline shadow and seemed to
// hold nothing).
#macro Pipe_Clip(Y)
union {
  difference {
    cylinder { -y * 0.014, y * 0.014, 0.0545 }
    cylinder { -y * 0.015, y * 0.015, 0.0502 }
  }
  // the lugs either side, their bolt
  box { <-0.074, -0.014, -0.003>, <-0.052, 0.014, 0.003> }
  box { <0.052, -0.014, -0.003>, <0.074, 0.014, 0.003> }
  cylinder { <-0.066, 0, -0.008>, <-0.066, 0, 0.008>, 0.0045 }
  cylinder { <0.066, 0, -0.008>, <0.066, 0, 0.008>, 0.0045 }
  // the stand-off, a flat bar on edge, and its plate on the wall
  box { <-0.005, -0.014, 0.053>, <0.005, 0.014, 0.296> }
  // (wider than the pipe: its screws show either side of it)
  box { <-0.085, -0.045, 0.292>, <0.085, 0.045, 0.3> }
  box { <-0.012, -0.022, 0.28>, <0.012, 0.022, 0.3> }
  cylinder { <-0.068, 0.028, 0.287>, <-0.068, 0.028, 0.3>, 0.007 }
  cylinder { <0.068, -0.028, 0.287>, <0.068, -0.028, 0.3>, 0.007 }
  texture { Peel_Iron }
  translate y * Y
}
#end
Pipe_Clip(0.62)
object { pipe_Object(0, Peel_Paint, Peel_Base, Peel_Underside) }
