// Paint: an old oil paint gone chalky, a shutter blue faded unevenly to
// grey-blue by the sun, brush marks along y (turn it with the grain), a
// pale chalk bloom; matte. Declares Peel_Chalkblue_Paint and
// Peel_Chalkblue_Underside (and Peel_Paint and Peel_Underside: the last
// material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
#include "weather.inc"
#include "paintface.inc"
// the paint's face (paintface.inc): faded, chalked and mottled with grime,
// brushed, speckled with dirt; one pattern through one colour map, from
// the dirt the streaks and specks carry, through the paint, to the
// chalk's pale bloom
#declare Peel_Chalkblue_Pigment = pigment {
  function { Peel_Face_Brushed_F(x, y, z) }
  color_map {
    [0.05 rgb <0.035, 0.035, 0.03>]
    [0.28 rgb <0.075, 0.135, 0.22>]
    [0.47 rgb <0.14, 0.205, 0.29>]
    [0.68 rgb <0.21, 0.26, 0.32>]
    [0.95 rgb <0.31, 0.34, 0.37>]
  }
}
#declare Peel_Chalkblue_Paint = texture {
  // where it stands (Peel_Weather, weather.inc): the part's own tint and
  // chalk, lighter at the top, dirt and mud at the foot
  #ifdef (Peel_Weather)
    pigment { Peel_Weather_Pigment(Peel_Chalkblue_Pigment, Peel_Weather[0], Peel_Weather[1], Peel_Weather_Tint,
                                   Peel_Weather[2], Peel_Weather[3], Peel_Weather[4]) }
  #else
    pigment { Peel_Chalkblue_Pigment }
  #end
  normal { Peel_Face_Brushed_Normal }
  finish { ambient 0.04 diffuse 0.8 brilliance 0.8 specular 0.04 roughness 0.15 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
// the underside: the dry, chalky back of the paint, pale grey-blue, with
// the wood's dust and fibres stuck to it
#declare Peel_Chalkblue_Underside = texture {
  pigment { average pigment_map {
    [3 granite scale 0.002 color_map { [0 rgb <0.31, 0.31, 0.30>] [1 rgb <0.44, 0.44, 0.42>] }]
    [1 bozo scale <0.0004, 0.02, 0.0004> color_map { [0 rgb <0.27, 0.25, 0.22>] [0.5 rgb <0.36, 0.35, 0.31>] [1 rgb <0.40, 0.39, 0.35>] }]
  } }
  normal { granite 0.3 scale 0.0015 }
  finish { ambient 0.04 diffuse 0.8 brilliance 0.7 specular 0 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Paint = Peel_Chalkblue_Paint;
#declare Peel_Underside = Peel_Chalkblue_Underside;
