// Base: old lime plaster. Declares Peel_Plaster_Base
// (and Peel_Base: the last material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
#declare Peel_Plaster_Base = texture {
  pigment {
    granite scale 0.3
    color_map { [0 rgb <0.78, 0.72, 0.62>] [0.7 rgb <0.84, 0.79, 0.70>] [1 rgb <0.70, 0.63, 0.52>] }
  }
  normal { granite 0.25 scale 0.02 }
  finish { ambient 0.05 diffuse 0.8 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Base = Peel_Plaster_Base;
