// Base: old weathered softwood, grey and fibrous, grain along y: fibres
// under a millimetre wide that wander a little, growth rings a few
// millimetres apart (the late wood darker), thin dark splits along the
// grain, grey-brown stains. Declares Peel_Oldwood_Base (and Peel_Base: the
// last material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
// fibres: streaks under a millimetre wide that wander a little, light
// (early wood) and dark (late wood), of low contrast (strong fine streaks
// read as a barcode in the openings and ask the anti-aliasing for more)
#macro Peel_Oldwood_Fibres(C0, C1)
  pigment { bozo color_map { [0 rgb C0 * 0.75] [0.45 rgb C0] [0.8 rgb C1] [1 rgb C1 * 1.05] }
    warp { turbulence <0.6, 0, 0> octaves 3 lambda 2.5 } scale <0.0006, 0.05, 0.0006> }
#end
#declare Peel_Oldwood_Early = Peel_Oldwood_Fibres(<0.19, 0.175, 0.15>, <0.27, 0.255, 0.23>)
#declare Peel_Oldwood_Early2 = Peel_Oldwood_Fibres(<0.21, 0.195, 0.17>, <0.29, 0.275, 0.25>)
#declare Peel_Oldwood_Late = Peel_Oldwood_Fibres(<0.07, 0.062, 0.052>, <0.12, 0.11, 0.095>)
// growth rings seen on a flat-sawn board: bands of early and late wood a
// few millimetres apart, their edges wavy
#declare Peel_Oldwood_Rings = pigment {
  wood turbulence <0.12, 0, 0.12> octaves 3 ramp_wave
  pigment_map {
    [0.00 Peel_Oldwood_Early]
    [0.55 Peel_Oldwood_Early2]
    [0.72 Peel_Oldwood_Late]
    [0.86 Peel_Oldwood_Late]
    [1.00 Peel_Oldwood_Early]
  }
  scale 0.0035 rotate x * 90 translate <0.31, 0, 0.47>
}
// thin dark splits along the grain
#declare Peel_Oldwood_Splits = pigment {
  granite
  color_map { [0 rgbf 1] [0.58 rgbf 1] [0.64 rgbf <0.25, 0.25, 0.25, 1>] [1 rgbf <0.25, 0.25, 0.25, 1>] }
  warp { turbulence <0.3, 0, 0> }
  scale <0.006, 0.25, 0.006>
}
// grey-brown stains a few centimetres wide
#declare Peel_Oldwood_Stain = pigment {
  bozo turbulence 0.5
  color_map { [0 rgbf <1, 0.9, 0.75, 1>] [0.5 rgbf 1] [1 rgbf <0.8, 0.8, 0.8, 1>] }
  scale <0.03, 0.15, 0.03>
}
#declare Peel_Oldwood_Base = texture {
  pigment { Peel_Oldwood_Rings }
  normal { average normal_map {
    [2 bozo 0.7 warp { turbulence <0.6, 0, 0> octaves 3 lambda 2.5 } scale <0.0006, 0.05, 0.0006>]
    [1 wood 0.6 turbulence <0.12, 0, 0.12> octaves 3 ramp_wave scale 0.0035 rotate x * 90 translate <0.31, 0, 0.47>]
  } }
  finish { ambient 0.04 diffuse 0.85 specular 0.01 roughness 0.2 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
texture { pigment { Peel_Oldwood_Splits } scale 1 / Peel_Unit }
texture { pigment { Peel_Oldwood_Stain } scale 1 / Peel_Unit }
#declare Peel_Base = Peel_Oldwood_Base;
