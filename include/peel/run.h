/* A whole run of a scene: every surface simulated, its curls and mask
 * made, then every output written and committed at once. The work comes as
 * independent pieces that the program schedules on its own threads (the
 * library starts none), phase after phase: in each round, one phase
 * simulates the surfaces (to the round's age), one renders row bands of
 * their masks, one writes the round's files. A run has one round, or one
 * per frame with --frames (the surfaces go on from round to round). */
#ifndef PEEL_RUN_H
#define PEEL_RUN_H

#include "peel/scene.h"

typedef struct PeelRunDef {
    const PeelScene *scene;
    const char *dir;     /* the output folder (made if missing) */
    int debug;           /* also the field pictures */
    int bands;           /* a large mask is rendered in this many row bands */
    int frames;          /* 0, or N: also DIR/frames/0001 ... N and DIR/frames.inc */
    double max_output_mb; /* curl text, NAME_curls.inc included, at most this (0: the free disk of DIR) */
    int exports;         /* PEEL_EXPORT_* bits (export.h): of the run's final state, into dir */
    /* polled between cracks: nonzero stops the run ("interrupted") */
    int (*stop)(void *user);
    /* after each crack, from the thread that grew it (may be NULL); frame
     * counts from 1 (frames 0 without --frames) */
    void (*progress)(void *user, const char *surface, int cracks, int max_cracks, int done,
                     int surfaces, int frame, int frames);
    void *user;
} PeelRunDef;

typedef struct PeelRun PeelRun;

/* Makes the folder(s) and the run. Returns 0, or -1 with a message. */
int peel_run_create(const PeelRunDef *def, PeelRun **out, PeelError *err);
/* How many phases the run has; each starts when the one before is done. */
int peel_run_phases(const PeelRun *r);
/* How many pieces phase p has. */
int peel_run_pieces(const PeelRun *r, int phase);
/* Does piece k of phase p; any thread, any order within the phase. Returns
 * 0, or -1 when it failed (the run keeps the first failure in scene order:
 * schedule no more pieces). */
int peel_run_piece(PeelRun *r, int phase, int k);
/* Renames every output (NAME.inc, cracks.json, cracks.svg, stats.json, the
 * masks; the frames) into place. Returns 0, or -1 with the run's first
 * failure or this one; nothing is left half-written either way. */
int peel_run_commit(PeelRun *r, PeelError *err);
/* Cracks and curl triangles of the whole run. */
void peel_run_totals(const PeelRun *r, long long *cracks, long long *triangles);
/* 1 when surface i of a run made no crack because its stress never breaks
 * its paint (its age and max_cracks allow some, but its fresh paint's
 * largest stress / break strength ratio, in *ratio, is at most 1). */
int peel_run_uncracked(const PeelRun *r, int i, double *ratio);
/* Frees the run; outputs not committed are removed. */
void peel_run_destroy(PeelRun *r);

#endif
