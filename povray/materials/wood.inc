// Base: weathered grey-brown wood, grain along y. Declares Peel_Wood_Base
// (and Peel_Base: the last material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
#declare Peel_Wood_Base = texture {
  pigment {
    wood turbulence 0.08 ramp_wave
    color_map {
      [0.0 rgb <0.17, 0.10, 0.05>] [0.5 rgb <0.27, 0.17, 0.09>]
      [0.8 rgb <0.13, 0.08, 0.04>] [1.0 rgb <0.17, 0.10, 0.05>]
    }
    scale 0.012 rotate x * 90 translate <0.3, 0, 0.5>
  }
  normal { wood 0.3 scale 0.012 rotate x * 90 }
  finish { ambient 0.05 diffuse 0.75 specular 0.02 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Base = Peel_Wood_Base;
