/* The POV-Ray side: NAME.inc with every surface's size and mask file, and
 * NAME_curls.inc with their curl mesh2, for povray/peel.inc's Peel_Surface
 * macro. */
#ifndef PEEL_POV_H
#define PEEL_POV_H

#include "out/curl.h"
#include "model/flake.h"
#include "shape/map.h"
#include "scene/scene.h"
#include "io/writer.h"

/* The mesh2 blocks' precision, in decimals (metres for lengths): the
 * curls' vertices 0.01 um (docs/model.md: coarser steps fold the rows
 * towards a point), unit normals 1e-4. Numbers are written short
 * (writer.h, peel_writer_short): tests/test_pov.c reads them back. */
#define PEEL_POV_CURL_DECIMALS 8
#define PEEL_POV_NORMAL_DECIMALS 4

/* A surface's curls as the four blocks of a mesh2 (vertex_vectors,
 * normal_vectors, uv_vectors, face_indices), formatted as the curls are
 * built into four scratch writers (writer.h: memory up to 1 MB a writer
 * and 64 MB a run, then the run's one unlinked scratch file) and copied
 * into NAME_curls.inc at the end: a large peeled surface, or a scene of many,
 * never holds its curls in memory. */
typedef struct PeelPovCurls {
    PeelWriter *part[4];
    long long nv, nf;
    PeelMap map;  /* surface coordinates to 3D */
    PeelUnit unit; /* of the lengths written (metres unless set after open) */
    PeelWriter *flakes; /* the pieces' mesh2 body, when paint broke off */
    long long flake_n, flake_crumbs, flake_nf;
    double *flake_rest; /* each chip's middle on the ground (x, its lowest
                         * y, z) and its radius: its contact shadow's */
    struct PeelPovCurls *draft; /* the draft's curls (curl.h), or NULL */
} PeelPovCurls;

/* The text goes to scratch writers of store (writer.h: in memory within
 * its budget, then in its one file in the output folder). */
int peel_pov_curls_open(PeelPovCurls *c, const PeelMap *map, PeelScratch *store, PeelError *err);
/* c's draft curls (c->draft: the same map and unit), a sink of their own
 * (peel_pov_curls_add of c->draft) for peel_curl_stream_draft; settled
 * and closed with c. */
int peel_pov_curls_open_draft(PeelPovCurls *c, PeelScratch *store, PeelError *err);
/* The surface's curls are complete: their writers hold only their text. */
void peel_pov_curls_settle(PeelPovCurls *c);
/* A PeelMeshSink (curl.h): maps one chunk to 3D with the map and appends
 * it. -1 when a number is not finite (nothing POV-Ray would refuse is
 * written); a failure to store the text is reported by peel_pov_write. */
int peel_pov_curls_add(void *curls, const PeelMesh *chunk, PeelError *err);
void peel_pov_curls_close(PeelPovCurls *c);
/* The chips of paint that broke off (flake.h's peel_flakes_pieces), on the
 * ground in the 3D frame of a plane surface: NAME.inc gets
 * NAME_SURFACE_Flakes_Chips (how many), NAME_SURFACE_Flakes(PaintT,
 * UnderT, EdgeT) and NAME_SURFACE_Flakes_Rests (where each chip rests:
 * <x, y, z, r>). Call once, before settling. */
int peel_pov_flakes_add(PeelPovCurls *c, const PeelPieces *pieces, PeelScratch *store, PeelError *err);

/* A scene's POV-Ray side: its surfaces and their curls (n_surfaces). The
 * identifiers and mask files are named PREFIX_SURFACE_...: the scene's
 * name when prefix is NULL, a frame's name (NAME_fKKKK) for --frames. */
typedef struct PeelPovScene {
    const PeelScene *scene;
    PeelPovCurls *curls;
    const char *prefix;
} PeelPovScene;

/* A PeelWriteFn (writer.h) of a const PeelPovScene *: NAME.inc, every
 * surface's size and mask file name, and the include of PREFIX_curls.inc
 * (unless the .pov declares Peel_No_Curls, so that a render that does not
 * show the curls does not parse them). */
int peel_pov_write(PeelWriter *w, const void *pov, PeelError *err);
/* The same for PREFIX_curls.inc: every surface's curl mesh2. -1 when the
 * curls cannot be stored or copied. */
int peel_pov_write_curls(PeelWriter *w, const void *pov, PeelError *err);
/* NAME_draft.inc: NAME.inc's names, with the draft curls (each surface's
 * curls' draft where it has one with faces, else its curls) in it, for
 * peel.inc's Peel_Inc when Peel_Draft is declared (tools/render.sh -q
 * draft). */
int peel_pov_write_draft(PeelWriter *w, const void *pov, PeelError *err);
/* SN_Object(I, PaintT, BaseT, UnderT), the macro of a scene of planes
 * that makes surface I's object from SN's arrays, each line after indent
 * (frames.inc declares it again for a frame: pov_frames.h). */
void peel_pov_object_macro(PeelWriter *w, const char *sn, const char *indent);

#endif
