// The wallpapered wall up close (make wallpaper_close.png).
// the top coat as a layer of its thickness (curl.thickness; peel.inc,
// "Thickness"): up close the step at every opening shows, its shadow and
// its broken edge
#ifndef (Peel_Paint_Layer) #declare Peel_Paint_Layer = 1; #end
#declare Wallpaper_Close = 1;
#include "wallpaper.pov"
