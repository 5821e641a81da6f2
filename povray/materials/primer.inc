// Paint: an old white lead primer as it is found under a top coat: a
// chalky, powdery white gone a little grey and yellow with the oil of
// the coat over it, its grain fine, dust in its pores, the top coat's
// stain in faint patches; dead matte (a flat grey-white read as plastic).
// Declares Peel_Primer_Paint and Peel_Primer_Underside
// (and Peel_Paint and Peel_Underside: the last material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
#declare Peel_Primer_Paint = texture {
  pigment { average pigment_map {
    // the chalk's grain: powdery, paler flecks where it rubs off
    [3 granite scale 0.0018 color_map { [0 rgb <0.70, 0.69, 0.65>] [0.55 rgb <0.79, 0.78, 0.74>] [0.85 rgb <0.84, 0.83, 0.80>] [1 rgb <0.88, 0.87, 0.84>] }]
    // yellowed by the top coat's oil, in patches a few centimetres wide
    [1 bozo turbulence 0.5 scale 0.03 color_map { [0 rgb <0.62, 0.58, 0.48>] [0.6 rgb <0.78, 0.76, 0.70>] [1 rgb <0.84, 0.83, 0.80>] }]
    // dust in its pores
    [1 granite scale 0.0007 color_map { [0 rgb 0.8] [0.7 rgb <0.78, 0.77, 0.73>] [0.88 rgb <0.45, 0.42, 0.36>] [1 rgb <0.25, 0.23, 0.2>] }]
  } }
  normal { average normal_map { [2 granite 0.2 scale 0.0015] [1 bumps 0.05 scale 0.003] } }
  finish { ambient 0.04 diffuse 0.85 brilliance 0.7 specular 0 }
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
