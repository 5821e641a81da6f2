// Paint: an old striped wallpaper, faded cream and dusty rose, a small
// green leaf in the cream (a paint layer: under paint, over plaster; docs/reference.md,
// "Layers"). Declares Peel_Wallpaper_Paint and Peel_Wallpaper_Underside (and
// Peel_Paint and Peel_Underside: the last material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
#declare Peel_Wallpaper_Cream = pigment {
  spotted scale <0.006, 0.011, 1>
  color_map { [0 rgb <0.90, 0.84, 0.70>] [0.70 rgb <0.88, 0.82, 0.68>] [0.74 rgb <0.56, 0.62, 0.46>] [1 rgb <0.52, 0.58, 0.42>] }
}
// the print, striped: a rose stripe with a thin darker line at each edge,
// the ink laid a little unevenly (the edges wander by a fraction of a
// millimetre, the rose is patchy)
#declare Peel_Wallpaper_Rose = pigment {
  bozo scale 0.004
  color_map { [0 rgb <0.66, 0.47, 0.44>] [1 rgb <0.76, 0.56, 0.52>] }
}
#declare Peel_Wallpaper_Line = rgb <0.55, 0.38, 0.36>;
#declare Peel_Wallpaper_Print = pigment {
  gradient x scale 0.06 warp { turbulence <0.004, 0, 0> octaves 3 }
  pigment_map {
    [0.00 Peel_Wallpaper_Rose]
    [0.165 Peel_Wallpaper_Rose]
    [0.165 Peel_Wallpaper_Line]
    [0.18 Peel_Wallpaper_Line]
    [0.18 Peel_Wallpaper_Cream]
    [0.82 Peel_Wallpaper_Cream]
    [0.82 Peel_Wallpaper_Line]
    [0.835 Peel_Wallpaper_Line]
    [0.835 Peel_Wallpaper_Rose]
    [1.00 Peel_Wallpaper_Rose]
  }
}
// The paper as it is found under old paint: the print faded and yellowed
// by the paint's oil, stained in broad tide marks and foxed in specks (a
// flat print in two crisp colours read as bands of plastic in the curls'
// shade).
#declare Peel_Wallpaper_Paint = texture {
  pigment { average pigment_map {
    [5 Peel_Wallpaper_Print]
    // yellowed and stained, the damp's tide marks brown rings round the
    // stains (the thin band where a wet patch dried)
    [2 bozo turbulence 0.6 octaves 4 scale <0.05, 0.09, 0.05>
       color_map { [0 rgb <0.60, 0.49, 0.31>] [0.3 rgb <0.70, 0.60, 0.42>] [0.34 rgb <0.42, 0.30, 0.16>] [0.38 rgb <0.76, 0.68, 0.52>]
                   [0.6 rgb <0.80, 0.73, 0.58>] [1 rgb <0.84, 0.78, 0.64>] }]
    // the paper's fibres and foxing
    [1 granite scale 0.003 color_map { [0 rgb <0.80, 0.74, 0.62>] [0.85 rgb <0.72, 0.64, 0.50>] [1 rgb <0.48, 0.38, 0.26>] }]
  } }
  normal { average normal_map { [2 bumps 0.03 scale 0.002] [1 granite 0.05 scale 0.0015] } }
  finish { ambient 0.05 diffuse 0.8 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
// the paper's torn edge (an edge between coats: peel_layered.inc,
// Peel_Layer_Edges): its body under the print, paler, in fibres
#declare Peel_Wallpaper_Edge = texture {
  pigment { granite scale <0.0006, 0.0015, 0.0006> color_map { [0 rgb <0.70, 0.66, 0.56>] [0.6 rgb <0.86, 0.83, 0.75>] [1 rgb <0.92, 0.90, 0.84>] } }
  finish { ambient 0.05 diffuse 0.8 }
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Wallpaper_Underside = texture {
  pigment { rgb <0.80, 0.76, 0.66> }
  finish { ambient 0.05 diffuse 0.8 }
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Paint = Peel_Wallpaper_Paint;
#declare Peel_Underside = Peel_Wallpaper_Underside;
