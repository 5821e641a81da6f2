// Paint: chalky, sun-faded blue with dirt. Declares Peel_Weathered_Paint and Peel_Weathered_Underside
// (and Peel_Paint and Peel_Underside: the last material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
#declare Peel_Weathered_Paint = texture {
  pigment {
    granite turbulence 0.4 scale 0.25
    color_map { [0 rgb <0.30, 0.42, 0.52>] [0.6 rgb <0.40, 0.52, 0.60>] [1 rgb <0.52, 0.60, 0.64>] }
  }
  normal { granite 0.08 scale 0.01 }
  finish { ambient 0.05 diffuse 0.8 specular 0.05 roughness 0.2 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Weathered_Underside = texture {
  pigment { rgb <0.78, 0.76, 0.70> }
  finish { ambient 0.05 diffuse 0.8 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Paint = Peel_Weathered_Paint;
#declare Peel_Underside = Peel_Weathered_Underside;
