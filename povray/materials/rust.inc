// Base: steel rusting where its paint let go: a crust of red-brown and
// orange rust, darker pits and scale, a few greyer spots of bare metal
// left; rough and matte. Declares Peel_Rust_Base (and Peel_Base: the last
// material included of its kind).
#ifndef (Peel_Unit) #declare Peel_Unit = 1; #end
#declare Peel_Rust_Base = texture {
  pigment { average pigment_map {
    // the crust: blotches a few centimetres across, orange to brown
    [3 bozo turbulence 0.8 octaves 5 scale 0.018
       color_map { [0 rgb <0.10, 0.035, 0.015>] [0.35 rgb <0.23, 0.075, 0.025>] [0.7 rgb <0.36, 0.13, 0.04>] [1 rgb <0.46, 0.20, 0.07>] }]
    // scale and pits: fine dark flecks
    [2 granite scale 0.0025
       color_map { [0 rgb <0.32, 0.12, 0.04>] [0.55 rgb <0.22, 0.08, 0.03>] [0.8 rgb <0.08, 0.04, 0.025>] [1 rgb <0.05, 0.03, 0.02>] }]
    // metal still grey here and there
    [1 bozo scale 0.03 color_map { [0 rgb <0.30, 0.11, 0.04>] [0.8 rgb <0.30, 0.11, 0.04>] [0.9 rgb <0.20, 0.18, 0.16>] [1 rgb <0.24, 0.22, 0.20>] }]
  } }
  normal { average normal_map {
    [2 granite 0.5 scale 0.002]
    [1 bumps 0.6 scale 0.004]
  } }
  finish { ambient 0.03 diffuse 0.75 brilliance 0.7 specular 0.03 roughness 0.2 }
  // in metres: scaled to a scene in other units (Peel_Unit, peel.inc)
  #if (Peel_Unit != 1) scale 1 / Peel_Unit #end
}
#declare Peel_Base = Peel_Rust_Base;
