// Base: old lime plaster: off-white to buff, sand grains and small pits in
// it, grey where it was damp, powdery and paler in patches, dirt run down
// it in faint streaks. Declares
// Peel_Limeplaster_Base (and Peel_Base: the last material included of its
// kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
// the plaster itself
#declare Peel_Limeplaster_Clean = pigment { average pigment_map {
    // sand: grains of a millimetre, some dark
    [2 granite scale 0.003 color_map { [0 rgb <0.50, 0.46, 0.39>] [0.6 rgb <0.42, 0.38, 0.31>] [0.8 rgb <0.33, 0.29, 0.23>] [1 rgb <0.12, 0.11, 0.09>] }]
    // damp and dirt, a hand wide
    [2 bozo turbulence 0.8 octaves 4 scale 0.06 color_map { [0 rgb <0.28, 0.26, 0.23>] [0.6 rgb <0.45, 0.42, 0.36>] [1 rgb <0.52, 0.48, 0.40>] }]
    // pits
    [1 crackle form <1, 0, 0> scale 0.0025 color_map { [0 rgb <0.10, 0.09, 0.08>] [0.12 rgb <0.44, 0.41, 0.35>] [1 rgb <0.47, 0.44, 0.38>] }]
} }
#declare Peel_Limeplaster_Base = texture {
  // weathered: powdery and paler in broad patches, dirt run down it from
  // the openings above in faint streaks (one layer of patterns)
  pigment {
    bozo turbulence <0.15, 0, 0.15> scale <0.05, 0.5, 0.05>
    pigment_map {
      [0.25 average pigment_map { [3 Peel_Limeplaster_Clean] [1 rgb <0.58, 0.55, 0.49>] }]
      [0.55 Peel_Limeplaster_Clean]
      [0.93 average pigment_map { [3 Peel_Limeplaster_Clean] [1 rgb <0.12, 0.11, 0.09>] }]
    }
  }
  normal { average normal_map {
    [2 granite 0.35 scale 0.003]
    [1 crackle 0.5 form <1, 0, 0> scale 0.0025]
    [1 bumps 0.3 scale 0.02]
  } }
  finish { ambient 0.04 diffuse 0.85 specular 0 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Base = Peel_Limeplaster_Base;
