/* Curl geometry (5): the detached strips beside each crack, curled as a
 * spiral of S sections, as flat arrays shaped like POV-Ray's mesh2, in
 * surface coordinates: the mesh sink maps them to 3D (map.h). */
#ifndef PEEL_CURL_H
#define PEEL_CURL_H

#include "scene/scene.h"
#include "strip/surface.h"

/* peel_curl_stream (peel.h) hands the curls over a crack at a time, so they
 * are never all in memory. */

/* The angle of section i (1-based) of S: phi * (1 + 2 + ... + i) with
 * phi = theta / (1 + 2 + ... + S), so the last section reaches theta. */
double peel_curl_section_angle(double theta, int sections, int i);
/* The same for a roll with curl.shell = shell (0 .. 1): blended from that
 * towards theta smoothstep(i / S), a stiff shell: it bends near its hinge
 * (no faster than the spiral does there, so the sheet leaves the paint's
 * layer as gently) and straightens towards its free edge, which stands as
 * a flat plate's instead of rolled over tightest (the spiral's last
 * section turns 2 S / (S + 1) of the roll's mean turn, a rounded bead).
 * shell 0 is the above. */
double peel_curl_shell_angle(double theta, int sections, int i, double shell);

/* What a sheet's lift is multiplied by (docs/model.md, "Cells let go
 * whole"): the sheet of crack `crack`'s side `side` running from arc
 * length sa to sb; smoothstep((sb - sa) / curl.lift_length) (1 with
 * lift_length 0), times 1 - curl.lift_vary u, u in [0, 1] a slow noise
 * (wavelength curl.vary_scale) of the sheet's middle along the crack. */
double peel_sheet_lift(const PeelCurlDef *def, int crack, int side, double sa, double sb);

/* A draft's curls (tools/render.sh -q draft: NAME_draft.inc): the same
 * strips, their rows this many curl.max_poly apart along the crack, every
 * other column across: the vertices the curls' own (an eighth of their
 * triangles or fewer, parsed as much faster). */
#define PEEL_CURL_DRAFT_ROWS 3

/* peel_curl_stream, and with draft (not NULL) every chunk's draft copy
 * (above) to draft, after the chunk. */
int peel_curl_stream_draft(const PeelSnapshot *snap, const PeelCurlDef *def, PeelMeshSink sink, void *ctx,
                           PeelMeshSink draft, void *draft_ctx, long long *faces, PeelError *err);

/* All of a snapshot's curls in one mesh (for tests and small uses). */
int peel_curl_build(const PeelSnapshot *snap, const PeelCurlDef *def, PeelMesh *mesh, PeelError *err);

#endif
