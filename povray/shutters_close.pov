// The shutters up close (make shutters_close.png).
// the paint as a layer of its thickness (curl.thickness; peel.inc,
// "Thickness"): up close the step at every opening shows, its shadow and
// its broken edge
#ifndef (Peel_Paint_Layer) #declare Peel_Paint_Layer = 1; #end
#declare Shutters_Close = 1;
#include "shutters.pov"
