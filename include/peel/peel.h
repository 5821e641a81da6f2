/* peel: paint cracking and peeling, the public API.
 *
 * A program reads a scene, then either runs it whole (the run API: the
 * library hands out pieces of work, the program schedules them on its own
 * threads) or steps surfaces itself:
 *
 *     PeelScene *scene;
 *     PeelSceneOptions opt = peel_scene_options_default();
 *     peel_scene_load("door.scene", &opt, &scene, &err);
 *     PeelSurface *s;
 *     peel_surface_create(peel_scene_surface(scene, 0), &s, &err);
 *     while (peel_surface_step(s, (PeelBudget){.cracks = 10}, &err) == 0)
 *         ...look, report progress, stop...
 *     PeelSnapshot *snap = peel_snapshot_create();
 *     peel_surface_finish(s, snap, &err);     // or peel_surface_snapshot mid-way
 *     peel_surface_destroy(s);                // a snapshot stands alone
 *     peel_curl_stream(snap, peel_surface_def_curl(def), sink, ctx, &faces, &err);
 *     peel_snapshot_destroy(snap);
 *
 * Functions that can fail return 0, or -1 with a message in *err. */
#ifndef PEEL_PEEL_H
#define PEEL_PEEL_H

#include <stdio.h>

#include "peel/types.h"

const char *peel_version(void);
/* s with every control character written as \n, \t or \xNN, so that a
 * message stays one line whatever names it echoes; cut to fit n. */
void peel_printable(const char *s, char *out, size_t n);
/* 1 when s is a name peel takes for a scene, a surface or --prefix: a
 * letter, then letters, digits or _, at most 40. */
int peel_name_is_valid(const char *s);

/* ---- scenes ---- */
PeelSceneOptions peel_scene_options_default(void);
/* Reads, validates and (opt->load_textures) loads a scene file. */
int peel_scene_load(const char *path, const PeelSceneOptions *opt, PeelScene **out, PeelError *err);
void peel_scene_destroy(PeelScene *scene);
/* The scene as read, every default filled in, in the scene file's syntax. */
void peel_scene_print(const PeelScene *scene, FILE *out);
const char *peel_scene_name(const PeelScene *scene);
int peel_scene_surfaces(const PeelScene *scene);
const PeelSurfaceDef *peel_scene_surface(const PeelScene *scene, int i);
/* Things that work but are likely mistakes: n of them, message i. */
int peel_scene_warnings(const PeelScene *scene);
const char *peel_scene_warning(const PeelScene *scene, int i);

const char *peel_surface_def_name(const PeelSurfaceDef *def);
const PeelCurlDef *peel_surface_def_curl(const PeelSurfaceDef *def);
const PeelMaskDef *peel_surface_def_mask(const PeelSurfaceDef *def);
/* The mask's size in pixels. */
void peel_surface_def_mask_size(const PeelSurfaceDef *def, int *w, int *h);

/* ---- a surface, stepped ---- */
/* Builds the grid from def (which must outlive the surface). */
int peel_surface_create(const PeelSurfaceDef *def, PeelSurface **out, PeelError *err);
/* A snapshot asks stop between the cracks whose strips it cuts, and fails
 * with "interrupted" when it says so. */
void peel_surface_set_stop(PeelSurface *s, PeelStop stop);
/* Advances by budget. Returns 1 when nothing more appears by the budget's
 * age (the simulation is over), 0 when the crack budget ran out first, -1
 * with a message (out of memory). */
int peel_surface_step(PeelSurface *s, PeelBudget budget, PeelError *err);
int peel_surface_cracks(const PeelSurface *s);
/* The fresh paint's largest stress / break strength ratio. */
double peel_surface_first_ratio(const PeelSurface *s);
/* The result at this moment: valid mid-way as at the end. out is then
 * filled (or empty on failure); free it with peel_snapshot_free. */
int peel_surface_snapshot(PeelSurface *s, PeelSnapshot *out, PeelError *err);
/* The last snapshot: the same result, cheaper; afterwards the surface can
 * only be destroyed. */
int peel_surface_finish(PeelSurface *s, PeelSnapshot *out, PeelError *err);
void peel_surface_destroy(PeelSurface *s);

/* ---- snapshots ---- */
/* An empty snapshot on the heap, for peel_surface_snapshot/finish; NULL
 * when out of memory. peel_snapshot_destroy frees it and what it holds. */
PeelSnapshot *peel_snapshot_create(void);
void peel_snapshot_destroy(PeelSnapshot *snap);
/* Frees what a snapshot holds (it is empty afterwards). */
void peel_snapshot_free(PeelSnapshot *snap);
int peel_snapshot_cracks(const PeelSnapshot *snap);
int peel_snapshot_segments(const PeelSnapshot *snap);
double peel_snapshot_age(const PeelSnapshot *snap);
/* 1 when the simulation had nothing left to crack. */
int peel_snapshot_done(const PeelSnapshot *snap);
/* Crack i's fine path: its points (n of them), in scene units. */
const PeelVec2 *peel_snapshot_crack_points(const PeelSnapshot *snap, int i, int *n);
/* A hash of the crack network (paths, widths, ends): the same scene and
 * seed give the same hash on every machine that rounds as IEEE doubles. */
uint64_t peel_snapshot_hash(const PeelSnapshot *snap);

/* ---- outputs of a snapshot ---- */
/* The curls (section 5), handed to sink a crack at a time; *faces gets
 * the number of triangles. */
int peel_curl_stream(const PeelSnapshot *snap, const PeelCurlDef *def, PeelMeshSink sink, void *ctx,
                     long long *faces, PeelError *err);
void peel_mesh_free(PeelMesh *mesh);
/* Rows [j0, j1) of the mask: 65535 paint, 0 base, row 0 at the top; disjoint
 * rows may be filled from several threads at once. */
void peel_mask_render_rows(const PeelSnapshot *snap, const PeelMaskDef *def, uint16_t *pixels,
                           int j0, int j1);
/* A 16-bit grey PNG (a mask); 0, or -1 with a message. */
int peel_image_write_gray16(const char *path, int width, int height, const uint16_t *pixels, char *msg,
                            int msg_size);

/* ---- a whole run ---- */
/* "obj,height,normal" (any of obj, height, normal, distance, state, cover,
 * crevice, or all) to a set of PEEL_EXPORT_* bits; 0 and a message when a name is
 * none of them. */
int peel_export_parse(const char *list, int *out, char *msg, size_t n);
/* Makes the folder(s) and the run. */
int peel_run_create(const PeelRunDef *def, PeelRun **out, PeelError *err);
/* How many phases the run has; each starts when the one before is done. */
int peel_run_phases(const PeelRun *r);
/* How many pieces phase p has. */
int peel_run_pieces(const PeelRun *r, int phase);
/* Does piece k of phase p; any thread, any order within the phase. Returns
 * 0, or -1 when it failed (the run keeps the first failure in scene order:
 * schedule no more pieces). */
int peel_run_piece(PeelRun *r, int phase, int k);
/* Renames every output into place; nothing is left half-written either way. */
int peel_run_commit(PeelRun *r, PeelError *err);
/* Cracks and curl triangles of the whole run. */
void peel_run_totals(const PeelRun *r, long long *cracks, long long *triangles);
/* 1 when surface i made no crack because its stress never breaks its paint
 * (its fresh paint's largest stress / break strength ratio, in *ratio, is
 * at most 1). */
int peel_run_uncracked(const PeelRun *r, int i, double *ratio);
/* Frees the run; outputs not committed are removed. */
void peel_run_destroy(PeelRun *r);

#endif
