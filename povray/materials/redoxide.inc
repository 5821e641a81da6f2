// Paint: red-oxide primer-topcoat as pipes and railings wear it, years
// old: a brick red gone chalky and pink-brown in patches, brush marks
// along y, grime settled in them; matte. Declares Peel_Redoxide_Paint and
// Peel_Redoxide_Underside (and Peel_Paint and Peel_Underside: the last
// material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
#include "paintface.inc"
// the paint's face (paintface.inc): faded, chalked and mottled with grime,
// brushed, speckled with dirt; one pattern through one colour map, from
// the dirt the streaks and specks carry, through the paint, to the
// chalk's pale bloom
#declare Peel_Redoxide_Pigment = pigment {
  function { Peel_Face_Brushed_F(x, y, z) }
  color_map {
    [0.05 rgb <0.03, 0.02, 0.015>]
    [0.28 rgb <0.08, 0.02, 0.013>]
    [0.47 rgb <0.115, 0.033, 0.022>]
    [0.68 rgb <0.16, 0.07, 0.05>]
    [0.95 rgb <0.24, 0.14, 0.12>]
  }
}
#declare Peel_Redoxide_Paint = texture {
  pigment { Peel_Redoxide_Pigment }
  normal { Peel_Face_Brushed_Normal }
  finish { ambient 0.04 diffuse 0.8 brilliance 0.8 specular 0.04 roughness 0.15 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
// the underside: the dry back of the paint, a dull orange-pink primer
// with rust dust on it
#declare Peel_Redoxide_Underside = texture {
  pigment { average pigment_map {
    [3 granite scale 0.002 color_map { [0 rgb <0.30, 0.14, 0.08>] [1 rgb <0.42, 0.22, 0.14>] }]
    [1 bozo scale 0.003 color_map { [0 rgb <0.18, 0.07, 0.03>] [0.6 rgb <0.34, 0.16, 0.09>] [1 rgb <0.38, 0.19, 0.11>] }]
  } }
  normal { granite 0.3 scale 0.0015 }
  finish { ambient 0.04 diffuse 0.8 brilliance 0.7 specular 0 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Paint = Peel_Redoxide_Paint;
#declare Peel_Underside = Peel_Redoxide_Underside;
