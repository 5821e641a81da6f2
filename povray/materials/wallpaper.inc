// Paint: an old striped wallpaper, faded cream and dusty rose, a small
// green leaf in the cream (a paint layer: under paint, over plaster; docs/reference.md,
// "Layers"). Declares Peel_Wallpaper_Paint and Peel_Wallpaper_Underside (and
// Peel_Paint and Peel_Underside: the last material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
#declare Peel_Wallpaper_Cream = pigment {
  spotted scale <0.006, 0.011, 1>
  color_map { [0 rgb <0.90, 0.84, 0.70>] [0.70 rgb <0.88, 0.82, 0.68>] [0.74 rgb <0.56, 0.62, 0.46>] [1 rgb <0.52, 0.58, 0.42>] }
}
#declare Peel_Wallpaper_Paint = texture {
  pigment {
    gradient x scale 0.06
    pigment_map {
      [0.00 rgb <0.74, 0.54, 0.50>]
      [0.18 rgb <0.74, 0.54, 0.50>]
      [0.18 Peel_Wallpaper_Cream]
      [0.82 Peel_Wallpaper_Cream]
      [0.82 rgb <0.74, 0.54, 0.50>]
      [1.00 rgb <0.74, 0.54, 0.50>]
    }
  }
  normal { bumps 0.03 scale 0.002 }
  finish { ambient 0.05 diffuse 0.8 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Wallpaper_Underside = texture {
  pigment { rgb <0.80, 0.76, 0.66> }
  finish { ambient 0.05 diffuse 0.8 }
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Paint = Peel_Wallpaper_Paint;
#declare Peel_Underside = Peel_Wallpaper_Underside;
