// The wall up close (make wall_close.png).
// the paint as a layer of its thickness (curl.thickness; peel.inc,
// "Thickness"): up close the step at every opening shows, its shadow and
// its broken edge
#ifndef (Peel_Paint_Layer) #declare Peel_Paint_Layer = 1; #end
#declare Wall_Close = 1;
#include "wall.pov"
