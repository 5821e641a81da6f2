/* The pieces of mesh the curl strips are made of (curl.c): room for
 * them, a face, a strip's rim, and the draft's copy of a strip
 * (NAME_draft.inc, curl.h). Private to the curls. */
#ifndef PEEL_CURL_MESH_H
#define PEEL_CURL_MESH_H

#include "peel/types.h"

/* Room for nv more vertices and nf more faces; -1: no memory. */
int peel_curl_reserve(PeelMesh *m, int nv, int nf);
/* Triangle tri, its painted side towards up: a face, its normal added to
 * its vertices' when add_normals (none where a strip tapers to nothing). */
void peel_curl_face(PeelMesh *m, int tri[3], const double up[3], int add_normals);
/* The free edge's rim of the strip of nr rows of nc vertices from base
 * on: the paint's thickness, a band from the strip's last column down
 * (against its normal) by thickness, facing away from the hinge, so a
 * curl reads as a sheet of paint, not foil. */
int peel_curl_rim(PeelMesh *m, int base, int nr, int nc, double thickness);
/* The draft's copy of that strip (its rows kr[0..dr), dr >= 2, every
 * other column, the last kept) into d: the strip's own vertices, unit
 * normals and uvs, each face's painted side the one its vertices'
 * normals take; and its rim (thickness > 0). -1: no memory. */
int peel_curl_draft(PeelMesh *d, const PeelMesh *m, int base, const int *kr, int dr, int nc, double thickness);

#endif
