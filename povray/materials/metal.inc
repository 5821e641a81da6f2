// Base: rusting sheet steel. Declares Peel_Metal_Base
// (and Peel_Base: the last material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
#declare Peel_Metal_Base = texture {
  pigment {
    granite turbulence 0.5 scale 0.05
    color_map { [0 rgb <0.35, 0.18, 0.08>] [0.5 rgb <0.55, 0.30, 0.12>] [0.8 rgb <0.45, 0.42, 0.40>] [1 rgb <0.30, 0.15, 0.07>] }
  }
  normal { granite 0.3 scale 0.01 }
  finish { ambient 0.05 diffuse 0.7 specular 0.2 roughness 0.05 metallic }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Base = Peel_Metal_Base;
