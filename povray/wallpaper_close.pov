// The wallpapered wall up close (make wallpaper_close.png).
#declare Wallpaper_Close = 1;
#include "wallpaper.pov"
