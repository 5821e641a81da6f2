// Paint: green gloss enamel, its shine dulled by the weather. Declares Peel_Gloss_Paint and Peel_Gloss_Underside
// (and Peel_Paint and Peel_Underside: the last material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
#declare Peel_Gloss_Paint = texture {
  pigment { rgb <0.10, 0.32, 0.22> }
  normal { bumps 0.04 scale 0.002 }
  // an old enamel's shine, dulled by the weather: a broad, dim sheen (a
  // new enamel's tight highlight, specular 0.45 roughness 0.015, drew a
  // white line along every bend of a curl: a judge's "glossy white rim")
  finish { ambient 0.05 diffuse 0.7 specular 0.15 roughness 0.05 reflection 0.01 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Gloss_Underside = texture {
  pigment { rgb <0.72, 0.70, 0.62> }
  finish { ambient 0.05 diffuse 0.75 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Paint = Peel_Gloss_Paint;
#declare Peel_Underside = Peel_Gloss_Underside;
