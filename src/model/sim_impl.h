/* Private to the simulation's files (sim.c, propagate.c, relax.c,
 * intersect.c): the state of one surface's simulation and of the crack it
 * is growing.
 *
 * While it grows, a crack's points are P(i), i in [-F, B], kept in two
 * arrays that grow away from P(0): back[i] = P(i), front[i] = P(-i). The
 * segment k joins P(k) to P(k + 1), so left and right mean the same thing
 * along the whole crack and segment indices never move. */
#ifndef PEEL_SIM_IMPL_H
#define PEEL_SIM_IMPL_H

#include "model/sim.h"

#include "model/grid_impl.h"

#include "core/rng.h"

/* A segment of the growing crack: what its marches released, for its
 * opening (side_opening). */
typedef struct {
    double wsum[2];  /* summed deformation over the marches, per side */
    int nmarch[2];
} GrowSeg;

/* A release postponed while its cell lies near an active end (relax.c). */
typedef struct {
    int cell;
    double falloff;  /* 1 - d / D_r at the middle of the cell's part on the march's side */
    double shear;    /* 1 - d / D_r where the march met the cell (the adhesion test) */
    double angle;    /* relaxation direction */
} Pending;

/* An end of the growing crack: stepping while active, then how it ended. */
typedef struct {
    int active;
    int steps;
    int connectors;  /* segments added to join another crack (4.5) */
    PeelVec2 dir;    /* unit, pointing away from the crack */
    PeelEnd end;
    int hook;        /* turning into a nearby crack (hook.c) */
    double hooked;   /* the path made since it began to turn */
} GrowEnd;

/* The crack being grown (the points P(i) above). */
typedef struct {
    int id;
    PeelVec2 *pt[2];   /* [0] front, [1] back; pt[x][0] = P(0) */
    GrowSeg *seg[2];
    int np[2];         /* points in each array, P(0) counted in both */
    int cap[2];
    GrowEnd ends[2];   /* [0] front end P(-F), [1] back end P(B) */
    double length;     /* of the path so far */
    double dr;         /* D_r where it was born: its lengths' unit */
    double sc_scale;   /* S_c's factor in its stop test: 1, or
                        * sim.cross_strength for a cross-crack */
    int cross;         /* a cross-crack: steered by the stress along its
                        * parent only (propagate.c, draw_step) */
    double drive;      /* that stress's direction (radians; the parent's
                        * tangent where the cross-crack began) */
    int fine;          /* a hairline of the third generation: it detaches
                        * no paint and opens sim.fine_width of its release */
} Grow;

/* A crack that met a seam of a chart (chart.h) goes on across it: the
 * rest is a crack of its own, grown from the other side as soon as this
 * one is done (docs/model.md, "Seams"). */
typedef struct {
    PeelVec2 p, dir;  /* where it goes on, and which way */
    double length;    /* the path so far: the rest does not start afresh */
    double dr;        /* the crack's D_r, its lengths' unit */
    double sc_scale;  /* its generation's share of S_c, and whether it is a */
    int fine;         /* hairline: the rest is of the same generation */
} Onward;

/* One surface's simulation: its grid and definition, the cracks so far,
 * the one growing, and the working arrays its marches share. */
typedef struct {
    PeelGrid *g;
    const PeelSimDef *def;
    Onward *onward;    /* cracks to go on across seams */
    int n_onward, cap_onward;
    unsigned char *seam_near; /* a chart with seams: per cell, whether a seam may lie
                               * within reach of a march leaving the chart from it
                               * (0 not yet asked, 1 none, 2 maybe; relax.c) */
    PeelNetwork *net;
    PeelRng rng;
    Grow cur;
    Pending *pend;
    int n_pend, cap_pend;
    float *pre;        /* per cell, its stress before the crack side being
                        * relaxed released it (PEEL_DIRS a cell) */
    double *edge;      /* per march of a segment side, where the tentative
                        * pass found the loose strip ends */
    int cap_edge;
    int *fresh;        /* cells PEEL_CELL_DETACHING, by the growing crack */
    int n_fresh, cap_fresh;
    uint32_t stamp;    /* per crack side and its tips: a cell is relaxed
                        * once by each (stamp, stamp + 1, stamp + TIP_SIDE) */
    uint32_t probe;    /* per tentative pass */
    PeelVec2 tip_normal; /* the normal of the tip being relaxed (chart) */
    PeelSimStats *st;
    int oom;
    PeelNetwork own_net; /* the cracks so far */
    PeelSimStats own_st;
    int done;
    double load0;      /* L(0): 1 / the largest ratio on the fresh paint */
    double born;       /* the earliest age that has every crack so far */
    double ratio0;     /* the fresh paint's largest ratio (0: not looked yet) */
    int n_cross;       /* cracks of the second generation so far (cross.c) */
    int n_fine;        /* hairlines of the third so far (cross.c) */
    double *fine_inv;  /* per cell and direction, once the hairlines begin:
                        * 1 / (fine_strength S_c (S_c / mean S_c)^fine_contrast),
                        * the reciprocal of a hairline's start strength (cross.c) */
    double *fine_best; /* per 8x8 block of the grid, its best hairline site's ratio */
    int *fine_cell;    /* ... that site (-1: none) */
    int *fine_parent;  /* ... and the crack beside it */
    int first_cap;     /* the most of the first (sim.max_cracks, or
                        * sim.crack_density times the area) */
} Sim;

struct PeelSim {
    Sim s;
};

/* ---- the growing crack ------------------------------------------------ */

/* A hairline's grain (sim.fine_grain): how much stronger than value v of
 * S_c the paint is for a hairline, (v / sc's mean over the directions)^grain;
 * 1 without a grain. Where a hairline starts (cross.c), steers and stops
 * (propagate.c): docs/model.md, "Hairlines inside the cells". */
static inline double peel_fine_grain(const double sc[PEEL_DIRS], double v, double grain)
{
    if (grain <= 0)
        return 1;
    return pow(v / fmax((sc[0] + sc[1] + sc[2] + sc[3]) / PEEL_DIRS, 1e-12), grain);
}

static inline int n_front(const Grow *c) { return c->np[0] - 1; }
static inline int n_back(const Grow *c) { return c->np[1] - 1; }

static inline PeelVec2 gpt(const Grow *c, int i)
{
    return i >= 0 ? c->pt[1][i] : c->pt[0][-i];
}

static inline GrowSeg *gseg(Grow *c, int k)
{
    return k >= 0 ? &c->seg[1][k] : &c->seg[0][-k - 1];
}

/* The end point of end e and its index. */
static inline int end_index(const Grow *c, int e) { return e == 0 ? -n_front(c) : n_back(c); }

/* The opening of a crack side is width_scale times this share of the
 * mean deformation its marches released, each march's integrated along
 * it; the share keeps width_scale's calibration (docs/model.md,
 * "Relaxation"). */
#define WIDTH_SHARE 0.3

/* The opening of one side of a grown segment. */
static inline double side_opening(const PeelSimDef *def, const GrowSeg *gs, int side)
{
    return gs->nmarch[side] ? def->width_scale * WIDTH_SHARE * gs->wsum[side] / gs->nmarch[side] : 0;
}
/* The same of the growing crack c: a hairline's only sim.fine_width of it. */
static inline double grow_opening(const PeelSimDef *def, const Grow *c, const GrowSeg *gs, int side)
{
    return side_opening(def, gs, side) * (c->fine ? def->fine_width : 1);
}

/* ---- between the simulation's files ------------------------------------ */

/* propagate.c: a new crack from the cell of highest ratio, and the rest of
 * a crack across a seam, each grown until its ends stop and then moved
 * into the network. */
int peel_sim_new_crack(Sim *s, int cell);
int peel_sim_onward_crack(Sim *s, Onward o);
/* A cross-crack (cross.c): begun at a random point of cell, beside crack
 * parent, which its front end joins at once (a T-junction); its back end
 * runs away from parent, its stop test at sim.cross_strength S_c. */
int peel_sim_cross_crack(Sim *s, int cell, int parent);
/* A hairline of the third generation (fine 1): a cross-crack at
 * sim.fine_strength S_c that detaches no paint. */
int peel_sim_fine_crack(Sim *s, int cell, int parent);

/* cross.c: the best cell to start a cross-crack (fine 0) or a hairline
 * (fine 1) in, *cell and the crack it lies beside, *parent, and its ratio
 * sigma / (strength S_c) (-1: none, or no memory: Sim.oom set); strength:
 * sim.cross_strength, or for a hairline sim.fine_strength and the
 * contrast sim.fine_contrast. */
double peel_sim_cross_site(Sim *s, int fine, int *cell, int *parent);
/* The same hairline site by a scan of the whole grid, in cell order: what
 * the block search (cross.c, fine_site) must find, kept for the test
 * (tests/test_fine_site.c). */
double peel_sim_fine_site_scan(Sim *s, int *cell, int *parent);
/* The unit tangent of crack parent where it passes through at. */
PeelVec2 peel_sim_cross_tangent(const Sim *s, int parent, PeelVec2 at);

/* hook.c: the crack within reach of p (not the growing one, nor behind
 * a tip heading along dir) whose path is closest, and its closest point
 * *foot; -1: none. */
int peel_sim_hook_target(const Sim *s, PeelVec2 p, PeelVec2 dir, double reach, PeelVec2 *foot);

/* relax.c: both sides of segment k of the growing crack, relaxed as it is
 * added; the releases postponed near an active end that may be made now
 * (all of them when all = 1); and once the crack has stopped, what is
 * left: every postponed release, the fan beyond each free tip, and the
 * paint it loosened detached for good (its peel this crack's). */
void peel_sim_relax_segment(Sim *s, int k);
void peel_sim_release_pending(Sim *s, int all);
void peel_sim_relax_done(Sim *s);

/* intersect.c: a segment added at end e (its cells marked, both sides
 * relaxed); the first cell of another crack that the step p->q meets (or
 * -1) and where along it; the first crossing of the crack's own path
 * (2: none); the end's junction with crack bid. Each -1 with no memory
 * where it returns an int status. */
int peel_sim_add_segment(Sim *s, int e, PeelVec2 p);
int peel_sim_first_hit(Sim *s, PeelVec2 p, PeelVec2 q, double *t);
double peel_sim_self_hit(const Sim *s, int e, PeelVec2 p, PeelVec2 q, PeelVec2 *at);
int peel_sim_join(Sim *s, int e, int bid, PeelVec2 entry);

#endif
