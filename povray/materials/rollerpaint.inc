// Paint: an old emulsion rolled on a wall, a pale grey-blue gone chalky and
// faded in broad patches, the roller's stipple (an orange-peel texture of
// a millimetre or two) and its faint laps; matte. Declares
// Peel_Rollerpaint_Paint and Peel_Rollerpaint_Underside (and Peel_Paint and
// Peel_Underside: the last material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
#include "paintface.inc"
// the paint's face (paintface.inc): faded, chalked and mottled with grime,
// rolled (the stipple, the laps), speckled with dirt; one pattern through one colour map, from
// the dirt the streaks and specks carry, through the paint, to the
// chalk's pale bloom
#declare Peel_Rollerpaint_Pigment = pigment {
  function { Peel_Face_Rolled_F(x, y, z) }
  color_map {
    [0.05 rgb <0.08, 0.075, 0.065>]
    [0.28 rgb <0.18, 0.24, 0.30>]
    [0.47 rgb <0.25, 0.31, 0.36>]
    [0.68 rgb <0.33, 0.37, 0.40>]
    [0.95 rgb <0.42, 0.45, 0.48>]
  }
}
#declare Peel_Rollerpaint_Paint = texture {
  pigment { Peel_Rollerpaint_Pigment }
  // the stipple's slopes are a few degrees: stronger bumps (0.25) turned
  // every grain a sun lower than the surface's own light could reach,
  // white specks over the shade by a curved body's terminator (the ball,
  // the vase)
  normal { average normal_map {
    [3 bumps 0.08 scale 0.0012]
    [1 bumps 0.06 scale 0.006]
  } }
  finish { ambient 0.04 diffuse 0.82 brilliance 0.8 specular 0.02 roughness 0.2 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
// the underside: dry and chalky, the plaster's dust on it
#declare Peel_Rollerpaint_Underside = texture {
  pigment { average pigment_map {
    [3 granite scale 0.002 color_map { [0 rgb <0.36, 0.35, 0.32>] [1 rgb <0.48, 0.46, 0.42>] }]
    [1 bozo scale 0.004 color_map { [0 rgb <0.30, 0.27, 0.22>] [1 rgb <0.46, 0.44, 0.40>] }]
  } }
  normal { granite 0.3 scale 0.0015 }
  finish { ambient 0.04 diffuse 0.8 brilliance 0.7 specular 0 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Paint = Peel_Rollerpaint_Paint;
#declare Peel_Underside = Peel_Rollerpaint_Underside;
