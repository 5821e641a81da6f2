// The shutters up close (make shutters_close.png).
#declare Shutters_Close = 1;
#include "shutters.pov"
