// Paint: flat grey-white primer. Declares Peel_Primer_Paint and Peel_Primer_Underside
// (and Peel_Paint and Peel_Underside: the last material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
#declare Peel_Primer_Paint = texture {
  pigment { rgb <0.82, 0.81, 0.78> }
  normal { bumps 0.05 scale 0.003 }
  finish { ambient 0.05 diffuse 0.85 specular 0.03 roughness 0.3 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Primer_Underside = texture {
  pigment { rgb <0.62, 0.60, 0.55> }
  finish { ambient 0.05 diffuse 0.8 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Paint = Peel_Primer_Paint;
#declare Peel_Underside = Peel_Primer_Underside;
