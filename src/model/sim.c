/* The crack simulation's lifecycle: created on a grid, stepped a crack at
 * a time (the next where the stress-to-break-strength ratio is highest,
 * paper 4.2, Figure 2) up to an age, queried, destroyed. */
#include "model/sim_impl.h"

#include <stdlib.h>

#include "shape/chart.h"

/* The border is a free edge, as a crack is: no crack is born within this
 * share of D_r of it (at least a cell), a little less than beside a crack
 * (intersect.c, BIRTH_HALO), whose two sides both relax (docs/model.md,
 * "New cracks"). */
#define BORDER_HALO 0.2

/* Marks the cells within BORDER_HALO of the border as starting no crack;
 * where the surface goes on round (a wrapped axis, a chart's seam) the
 * paint is no edge, and only the cell beside it is marked. */
static void border_halo(PeelGrid *grid)
{
    for (int ci = 0; ci < grid->nx * grid->ny; ci++) {
        PeelVec2 q = peel_grid_cell_centre(grid, ci);
        double halo = fmax(grid->h, BORDER_HALO * grid->cells[ci].dr);
        for (int axis = 0; axis < 2; axis++)
            for (int hi = 0; hi < 2; hi++) {
                double x = axis ? q.y : q.x, size = axis ? grid->height : grid->width;
                double d = hi ? size - x : x;
                if (d >= halo)
                    continue;
                PeelVec2 e = axis ? peel_v2(q.x, hi ? size : 0) : peel_v2(hi ? size : 0, q.y), qq, qd;
                PeelVec2 out = axis ? peel_v2(0, hi ? 1 : -1) : peel_v2(hi ? 1 : -1, 0);
                int round = grid->wrap[axis] ||
                            (grid->chart && peel_chart_cross_seam(grid->chart, e, out, 1.5 * grid->h, &qq, &qd));
                if (d < (round ? grid->h : halo))
                    grid->cells[ci].no_birth = 1;
            }
    }
}

static void sim_free(Sim *s)
{
    for (int e = 0; e < 2; e++) {
        free(s->cur.pt[e]);
        free(s->cur.seg[e]);
    }
    free(s->pend);
    free(s->fresh);
    free(s->pre);
    free(s->edge);
    free(s->onward);
    free(s->seam_near);
    free(s->fine_inv);
    free(s->fine_best);
    free(s->fine_cell);
    free(s->fine_parent);
    free(s->g->fine_dirty);
    s->g->fine_dirty = NULL;
    peel_network_free(&s->own_net);
}

int peel_sim_create(PeelGrid *grid, const PeelSimDef *def, long long seed, PeelSim **out,
                    PeelError *err)
{
    PeelSim *ps = calloc(1, sizeof *ps);
    *out = NULL;
    if (!ps) {
        peel_error_set(err, NULL, 0, "out of memory for the simulation");
        return -1;
    }
    Sim *s = &ps->s;
    s->g = grid;
    s->def = def;
    s->first_cap = peel_sim_def_first_cracks(def, grid->chart ? grid->chart->area : grid->width * grid->height);
    border_halo(grid);
    s->net = &s->own_net;
    s->st = &s->own_st;
    s->pre = malloc(sizeof *s->pre * PEEL_DIRS * (size_t)grid->nx * (size_t)grid->ny);
    if (grid->chart && grid->chart->n_seams && s->pre &&
        !(s->seam_near = calloc((size_t)grid->nx * (size_t)grid->ny, 1)))
        s->pre = (free(s->pre), NULL);
    if (!s->pre) {
        free(ps);
        peel_error_set(err, NULL, 0, "out of memory for the simulation");
        return -1;
    }
    peel_rng_seed(&s->rng, (uint64_t)seed);
    for (int e = 0; e < 2; e++) {
        s->cur.cap[e] = 64;
        s->cur.pt[e] = malloc(sizeof(PeelVec2) * 64);
        s->cur.seg[e] = malloc(sizeof(GrowSeg) * 64);
        if (!s->cur.pt[e] || !s->cur.seg[e]) {
            sim_free(s);
            free(ps);
            peel_error_set(err, NULL, 0, "out of memory for the simulation");
            return -1;
        }
    }
    *out = ps;
    return 0;
}

/* Time (model.md, "Time"): at age a the stress has risen to L(a) of its
 * final value, L running from L(0), where the first crack appears, to 1;
 * a cell cracks once its ratio at full stress r has r L(a) > 1. The paper's
 * loop makes cracks in falling order of r, so the cracks of age a are a
 * prefix of those of any later age. The crack budget is spread over the
 * age: at most a first_cap cracks by age a (sim.max_cracks, or sim.crack_density
 * times the area), so a capped run grows until
 * its end instead of spending the budget early and standing still. */
static double load(const Sim *s, double age)
{
    return age >= 1 || s->load0 <= 0 ? 1 : s->load0 + fmax(age, 0) * (1 - s->load0);
}

/* Whether a crack of a generation that has made n of its cap, at ratio
 * r, has appeared by age. */
static int may_crack(const Sim *s, int n, int cap, double r, double age)
{
    if (age >= 1)
        return r > 1;
    if (n >= (int)floor(age * cap + 1e-9))
        return 0;
    return r * load(s, age) > 1;
}

double peel_sim_load(const PeelSim *ps, double age) { return load(&ps->s, age); }
double peel_sim_age(const PeelSim *ps) { return ps->s.born; }
double peel_sim_first_ratio(const PeelSim *ps) { return ps->s.ratio0; }

/* The cracks of the first generation so far. */
static int first_made(const Sim *s) { return s->net->n - s->n_cross - s->n_fine; }

/* The next crack (4.2, Figure 2): the first generation's, where sigma /
 * S_b is highest in a cell clear of cracks, until none is above 1 or
 * sim.max_cracks is reached; then the second's (cross.c), where sigma /
 * (cross_strength S_c) is highest beside a crack, up to
 * sim.cross_cracks: a cross-crack needs the first cracks' relaxation to
 * run across to the next one; then the third's, hairlines beside a crack
 * where sigma / (fine_strength S_c) is highest, up to sim.fine_cracks.
 * *cross: 1 for a cross-crack, 2 for a hairline (*parent the crack it
 * starts from). Returns the ratio (<= 1: nothing left). */
static double next_crack(Sim *s, int *cell, int *cross, int *parent)
{
    const PeelSimDef *def = s->def;
    double r = first_made(s) < s->first_cap ? peel_grid_max_ratio(s->g, cell) : -1;
    if (s->net->n == 0 && s->ratio0 == 0)
        s->ratio0 = r;
    *cross = 0;
    if (r > 1 && *cell >= 0)
        return r;
    if (s->n_cross < def->cross_cracks && s->net->n > 0) {
        *cross = 1;
        r = peel_sim_cross_site(s, 0, cell, parent);
        if (r > 1 || def->fine_cracks <= 0)
            return r;
    }
    if (s->n_fine < def->fine_cracks && s->net->n > 0) {
        *cross = 2;
        return peel_sim_cross_site(s, 1, cell, parent);
    }
    return -1;
}

/* With cross-cracks on, the first generation appears over ages 0 to
 * FIRST_AGES and the second over the rest (model.md, "Cross-cracks"):
 * each runs its own clock (age_of), from 0 to 1. */
#define FIRST_AGES 0.75

static double age_of(const Sim *s, int cross, double age)
{
    if (s->def->cross_cracks <= 0 || age >= 1 || cross == 2)
        return age;
    return cross ? (age - FIRST_AGES) / (1 - FIRST_AGES) : fmin(1, age / FIRST_AGES);
}

/* The age of a crack that its generation's clock puts at a. */
static double age_at(const Sim *s, int cross, double a)
{
    if (cross == 2)
        return 1;
    if (s->def->cross_cracks <= 0)
        return a;
    return cross ? FIRST_AGES + (1 - FIRST_AGES) * a : FIRST_AGES * a;
}

int peel_sim_step(PeelSim *ps, int max_new, double age, PeelError *err)
{
    Sim *s = &ps->s;
    const PeelSimDef *def = s->def;
    for (int made = 0; !s->done && !s->oom && (max_new <= 0 || made < max_new); made++) {
        int cell = -1, cross, parent = -1;
        double r = next_crack(s, &cell, &cross, &parent);
        if (r <= 1 || cell < 0) {
            s->done = 1; /* nothing is left to crack (4.2), or the caps are reached */
            break;
        }
        if (s->net->n == 0 && s->load0 == 0)
            s->load0 = 1 / r;
        int n = cross == 2 ? s->n_fine : cross ? s->n_cross : first_made(s);
        int cap = cross == 2 ? def->fine_cracks : cross ? def->cross_cracks : s->first_cap;
        /* the hairlines come last, once the paint has stopped opening: at
         * the end (docs/model.md, "Hairlines inside the cells") */
        if ((cross == 2 && age < 1) || !may_crack(s, n, cap, r, age_of(s, cross, age)))
            return 1; /* this age is reached */
        /* the earliest age this crack may appear at, by both clocks */
        double by_load = s->load0 < 1 ? (1 / r - s->load0) / (1 - s->load0) : 0;
        double by_count = cap > 0 ? (double)(n + 1) / cap : 0;
        s->born = fmin(1, fmax(s->born, age_at(s, cross, fmax(by_load, by_count))));
        int before = s->net->n;
        if (cross == 2)
            peel_sim_fine_crack(s, cell, parent);
        else if (cross)
            peel_sim_cross_crack(s, cell, parent);
        else
            peel_sim_new_crack(s, cell);
        /* and its rest across any seam it met, first in first out (a
         * rest may meet another seam); at most a crack's worth of them, a
         * first crack's rests within sim.max_cracks (they count as first
         * cracks; a later generation's count as its own, after the loop) */
        for (int k = 0; k < s->n_onward && k < 64 && !s->oom && (cross || first_made(s) < s->first_cap); k++)
            peel_sim_onward_crack(s, s->onward[k]);
        s->n_onward = 0;
        if (cross == 2)
            s->n_fine += s->net->n - before;
        else if (cross)
            s->n_cross += s->net->n - before;
    }
    if (s->oom) {
        peel_error_set(err, NULL, 0, "out of memory during the simulation");
        return -1;
    }
    return s->done;
}

const PeelNetwork *peel_sim_network(const PeelSim *ps) { return &ps->s.own_net; }
int peel_sim_done(const PeelSim *ps) { return ps->s.done; }

void peel_sim_take_network(PeelSim *ps, PeelNetwork *out)
{
    *out = ps->s.own_net;
    peel_network_init(&ps->s.own_net);
}

PeelSimStats peel_sim_stats(const PeelSim *ps)
{
    PeelSimStats st = ps->s.own_st;
    st.detached_cells = peel_grid_detached_cells(ps->s.g);
    st.segments = peel_network_segments(&ps->s.own_net);
    return st;
}

void peel_sim_destroy(PeelSim *ps)
{
    if (!ps)
        return;
    sim_free(&ps->s);
    free(ps);
}

