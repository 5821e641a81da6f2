/* The POV-Ray side: NAME.inc with every surface's size, mask file and
 * curl mesh2, for povray/peel.inc's Peel_Surface macro. */
#ifndef PEEL_POV_H
#define PEEL_POV_H

#include "peel/curl.h"
#include "peel/scene.h"
#include "peel/writer.h"

/* Opens the file with a header comment. */
void peel_pov_begin(PeelWriter *w, const PeelScene *scene);
/* Declarations of one surface; mask_file is a plain file name. Returns 0,
 * or -1 when a number is not finite (nothing POV-Ray would refuse is
 * written). */
int peel_pov_surface(PeelWriter *w, const PeelScene *scene, const PeelSurfaceDef *def,
                     const char *mask_file, const PeelMesh *mesh, PeelError *err);

#endif
