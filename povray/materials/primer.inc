// Paint: flat grey-white primer. Declares Peel_Primer_Paint and Peel_Primer_Underside
// (and Peel_Paint and Peel_Underside: the last material included of its kind).
#declare Peel_Primer_Paint = texture {
  pigment { rgb <0.82, 0.81, 0.78> }
  normal { bumps 0.05 scale 0.003 }
  finish { ambient 0.05 diffuse 0.85 specular 0.03 roughness 0.3 }
}
#declare Peel_Primer_Underside = texture {
  pigment { rgb <0.62, 0.60, 0.55> }
  finish { ambient 0.05 diffuse 0.8 }
}
#declare Peel_Paint = Peel_Primer_Paint;
#declare Peel_Underside = Peel_Primer_Underside;
