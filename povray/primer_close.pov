// The door painted twice, up close (make primer_close.png).
#declare Primer_Close = 1;
#include "primer.pov"
