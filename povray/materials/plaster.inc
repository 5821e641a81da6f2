// Base: old lime plaster. Declares Peel_Plaster_Base
// (and Peel_Base: the last material included of its kind).
#declare Peel_Plaster_Base = texture {
  pigment {
    granite scale 0.3
    color_map { [0 rgb <0.78, 0.72, 0.62>] [0.7 rgb <0.84, 0.79, 0.70>] [1 rgb <0.70, 0.63, 0.52>] }
  }
  normal { granite 0.25 scale 0.02 }
  finish { ambient 0.05 diffuse 0.8 }
}
#declare Peel_Base = Peel_Plaster_Base;
