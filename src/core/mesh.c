/* Geometry as flat arrays shaped like mesh2 (PeelMesh, peel/types.h): what
 * the curls and the flakes' pieces are made into and the sinks take. */
#include <stdlib.h>
#include <string.h>

#include "core/base.h"

void peel_mesh_free(PeelMesh *m)
{
    free(m->v);
    free(m->n);
    free(m->uv);
    free(m->f);
    memset(m, 0, sizeof *m);
}
