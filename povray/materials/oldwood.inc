// Base: old weathered softwood, grey and fibrous, grain along y: fibres
// under a millimetre wide that wander a little, growth rings a few
// millimetres apart (the late wood darker), thin dark splits along the
// grain, grey-brown stains. Declares Peel_Oldwood_Base (and Peel_Base: the
// last material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
#declare Peel_Oldwood_Rings = pigment {
  wood turbulence <0.12, 0, 0.12> octaves 3 ramp_wave
  color_map {
    [0.00 rgb <0.17, 0.155, 0.13>] [0.55 rgb <0.22, 0.20, 0.175>]
    [0.80 rgb <0.10, 0.09, 0.075>] [1.00 rgb <0.15, 0.135, 0.115>]
  }
  scale 0.003 rotate x * 90 translate <0.31, 0, 0.47>
}
#declare Peel_Oldwood_Fibres = pigment {
  bozo
  color_map { [0 rgb <0.06, 0.055, 0.05>] [0.4 rgb <0.15, 0.14, 0.13>] [0.75 rgb <0.22, 0.21, 0.195>] [1 rgb <0.27, 0.26, 0.245>] }
  warp { turbulence <0.6, 0, 0> octaves 3 lambda 2.5 }
  scale <0.0007, 0.05, 0.0007>
}
#declare Peel_Oldwood_Splits = pigment {
  granite
  color_map { [0 rgb <0.19, 0.18, 0.165>] [0.55 rgb <0.17, 0.16, 0.15>] [0.62 rgb <0.02, 0.018, 0.015>] [1 rgb <0.02, 0.018, 0.015>] }
  warp { turbulence <0.3, 0, 0> }
  scale <0.006, 0.25, 0.006>
}
#declare Peel_Oldwood_Stain = pigment {
  bozo turbulence 0.5
  color_map { [0 rgb <0.20, 0.165, 0.12>] [0.5 rgb <0.17, 0.165, 0.155>] [1 rgb <0.12, 0.12, 0.115>] }
  scale <0.03, 0.15, 0.03>
}
#declare Peel_Oldwood_Base = texture {
  pigment { average pigment_map { [4 Peel_Oldwood_Fibres] [2 Peel_Oldwood_Rings] [1 Peel_Oldwood_Splits] [1.5 Peel_Oldwood_Stain] } }
  normal { average normal_map {
    [2 bozo 0.7 warp { turbulence <0.6, 0, 0> octaves 3 lambda 2.5 } scale <0.0007, 0.05, 0.0007>]
    [1 wood 0.5 turbulence <0.12, 0, 0.12> octaves 3 ramp_wave scale 0.003 rotate x * 90 translate <0.31, 0, 0.47>]
  } }
  finish { ambient 0.04 diffuse 0.85 specular 0.01 roughness 0.2 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Base = Peel_Oldwood_Base;
