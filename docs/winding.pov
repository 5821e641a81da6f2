// The side of a mesh that peel paints (docs/reference.md, "Mesh"): a face
// seen from its painted side runs 1, 2, 3 counter-clockwise, its normal
// (vn, or the winding's) towards the viewer. Rendered into docs/winding.png:
//   povray docs/winding.pov +Odocs/winding.png +W360 +H240 +A0.1 -D
#version 3.7;
global_settings { assumed_gamma 1.0 }
background { rgb <1, 1, 1> }
camera { location <1.5, 1.1, -4.6> look_at <0.05, 0.08, -0.35> angle 42 }
light_source { <-3, 6, -8> rgb 1 }
light_source { <4, 2, -3> rgb 0.5 shadowless }

#declare P1 = <-1.2, -0.9, 0>;
#declare P2 = <1.2, -0.9, 0>;
#declare P3 = <0, 1.0, 0>;
// the paint on the viewer's side (-z), the board behind it
prism { linear_sweep linear_spline 0, 0.03, 4, <P1.x, P1.y>, <P2.x, P2.y>, <P3.x, P3.y>, <P1.x, P1.y>
  rotate -90 * x pigment { rgb <0.18, 0.45, 0.25> } finish { specular 0.3 } }
prism { linear_sweep linear_spline -0.12, 0, 4, <P1.x, P1.y>, <P2.x, P2.y>, <P3.x, P3.y>, <P1.x, P1.y>
  rotate -90 * x pigment { rgb <0.62, 0.5, 0.36> } }

#macro Label(S, At)
  text { ttf "timrom.ttf" S 0.02, 0 scale 0.34 translate At pigment { rgb 0.05 } no_shadow }
#end
Label("1", P1 + <-0.28, -0.22, -0.04>)
Label("2", P2 + <0.08, -0.22, -0.04>)
Label("3", P3 + <-0.08, 0.1, -0.04>)

// counter-clockwise, seen from here: an arc round the face's middle from
// its right up to its top, the head there pointing left
#declare Mid = (P1 + P2 + P3) / 3 + <0, 0, -0.05>;
#declare Ink = texture { pigment { rgb <0.75, 0.12, 0.1> } finish { ambient 0.3 } }
intersection {
  torus { 0.42, 0.025 rotate 90 * x }
  plane { -y, 0 rotate -20 * z }
  plane { -x, 0 }
  translate Mid texture { Ink } no_shadow
}
cone { <0, 0, 0>, 0.07, <-0.2, 0, 0>, 0 translate Mid + <0, 0.42, 0> texture { Ink } no_shadow }
// the normal: out of the painted side, towards the viewer
#declare Nrm = texture { pigment { rgb <0.1, 0.2, 0.7> } finish { ambient 0.3 } }
cylinder { Mid, Mid + <0, 0, -1.1>, 0.025 texture { Nrm } no_shadow }
cone { Mid + <0, 0, -1.1>, 0.07, Mid + <0, 0, -1.35>, 0 texture { Nrm } no_shadow }
text { ttf "timrom.ttf" "vn" 0.02, 0 scale 0.3 translate Mid + <-0.05, -0.45, -1.3> pigment { rgb <0.1, 0.2, 0.7> } no_shadow }
