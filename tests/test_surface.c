/* The steppable surface: stepped in pieces it ends exactly where one
 * uninterrupted run ends, every snapshot on the way is a complete result
 * the writers accept, and cracks only ever grow; stepped through ages
 * (model.md, "Time") the paint ages monotonically and its last frame is
 * the full run. */
#include <math.h>

#include "out/curl.h"
#include "strip/surface.h"
#include "out/pov.h"
#include "out/pov_frames.h"
#include "out/report.h"
#include "support.h"

/* A small peeling surface from the defaults: 0.5 x 0.4, h = 1 cm, noisy
 * break strength, adhesion low enough that strips curl. */
static PeelSurfaceDef step_def(void)
{
    PeelSurfaceDef d = peel_surface_def_default();
    snprintf(d.name, sizeof d.name, "st");
    d.width = 0.5;
    d.height = 0.4;
    d.cell_size = 0.01;
    d.seed = 7;
    d.paint.adhesion.value = 0.6;
    d.paint.strength_break.noise = (PeelNoiseDef){1, 0.1, 3, 0.2, 0};
    d.mask.width = 160;
    /* the network these frames were made on: the defaults before they
     * turned to old paint (a relaxation of 5 cm, smooth paths, no chips) */
    d.paint.relax_dist.value = 0.05;
    d.rough.amplitude = 0;
    d.rough.chips = 0;
    d.sim.max_cracks = 60; /* a network to step through, not crack_density's 8 */
    cr_assert_eq(peel_surface_def_resolve(&d), 0);
    return d;
}

/* The outputs of a snapshot as the program writes them: NAME.inc text,
 * cracks.json text and the mask pixels, in files under tmp_dir(). */
typedef struct {
    char inc[512], json[512];
    uint16_t *mask;
} Outputs;

static void write_outputs(const PeelSurfaceDef *def, const PeelSnapshot *snap, const char *tag, Outputs *o)
{
    PeelError err = {{0}};
    PeelScene scene;
    memset(&scene, 0, sizeof scene);
    snprintf(scene.name, sizeof scene.name, "step");
    scene.n_surfaces = 1;
    scene.surfaces = (PeelSurfaceDef *)def;
    PeelPovCurls curls;
    PeelMap map = peel_map_plane();
    PeelScratch *store = peel_scratch_create(tmp_dir());
    long long faces;
    cr_assert_eq(peel_pov_curls_open(&curls, &map, store, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_curl_stream(snap, &def->curl, peel_pov_curls_add, &curls, &faces, &err), 0, "%s", err.msg);
    PeelPovScene pov = {&scene, &curls, NULL};
    PeelSurfaceResult res = {def, *snap, faces, 0, {NULL, NULL}, 0, 0, peel_network_loose_area(&snap->net), 0, 0};
    peel_report_count(snap, &res);
    PeelReport rep = {&scene, &res};
    snprintf(o->inc, sizeof o->inc, "%s/%s.inc", tmp_dir(), tag);
    snprintf(o->json, sizeof o->json, "%s/%s.json", tmp_dir(), tag);
    const char *paths[2] = {o->inc, o->json};
    PeelWriteFn fns[2] = {peel_pov_write, peel_report_cracks};
    const void *ctx[2] = {&pov, &rep};
    for (int k = 0; k < 2; k++) {
        PeelWriter *w = malloc(sizeof *w);
        cr_assert_eq(peel_writer_open(w, paths[k], &err), 0, "%s", err.msg);
        cr_assert_eq(fns[k](w, ctx[k], &err), 0, "%s", err.msg);
        /* the .inc and its curls, one after the other */
        if (k == 0)
            cr_assert_eq(peel_pov_write_curls(w, ctx[k], &err), 0, "%s", err.msg);
        cr_assert_eq(peel_writer_close(w, paths[k], &err), 0, "%s", err.msg);
        free(w);
    }
    peel_pov_curls_close(&curls);
    peel_scratch_destroy(store);
    o->mask = malloc(sizeof *o->mask * (size_t)def->mask.width * def->mask.height);
    /* in three bands, as the program may cut it */
    int h = def->mask.height;
    for (int b = 0; b < 3; b++)
        peel_mask_render_rows(snap, &def->mask, o->mask, h * b / 3, h * (b + 1) / 3);
}

static int same_file(const char *a, const char *b)
{
    char cmd[1100];
    snprintf(cmd, sizeof cmd, "cmp -s '%s' '%s'", a, b);
    return system(cmd) == 0;
}

/* Distance from p to the path of crack c. */
static double dist_to(const PeelCrack *c, PeelVec2 p)
{
    double d = 1e300;
    for (int i = 0; i + 1 < c->n; i++)
        d = fmin(d, peel_seg_dist(p, c->pts[i], c->pts[i + 1], NULL));
    return c->n == 1 ? peel_v2_len(peel_v2_sub(p, c->pts[0])) : d;
}

/* (b) a snapshot is a complete, valid result. */
static void expect_valid(const PeelSurfaceDef *def, const PeelSnapshot *s)
{
    for (int i = 0; i < s->net.n; i++) {
        const PeelCrack *c = &s->net.cracks[i];
        cr_assert_eq(c->id, i);
        for (int k = 0; k + 1 < c->n; k++)
            for (int side = 0; side < 2; side++) {
                double wc = c->segs[k].wc[side], wa = c->segs[k].wa[side];
                cr_assert(isfinite(wc) && wc >= 0 && isfinite(wa) && wa >= 0, "crack %d seg %d: %g %g", i, k, wc, wa);
            }
        for (int e = 0; e < 2; e++) {
            const PeelEnd *en = &c->ends[e];
            if (en->kind != PEEL_END_JUNCTION)
                continue;
            cr_assert(en->joins >= 0 && en->joins < s->net.n, "crack %d joins %d", i, en->joins);
            cr_expect_lt(dist_to(&s->net.cracks[en->joins], en->at), 1e-9, "crack %d's junction off crack %d", i,
                         en->joins);
        }
        for (int k = 0; k < s->stations[i].n; k++) {
            const PeelStation *st = &s->stations[i].st[k];
            cr_assert(isfinite(st->p.x) && isfinite(st->p.y) && isfinite(st->outer[0]) && isfinite(st->outer[1]));
        }
    }
    cr_expect_eq(s->merged.n, s->net.n);
    Outputs o;
    write_outputs(def, s, "mid", &o); /* asserts that the writers accept it */
    free(o.mask);
}

/* (c) from one snapshot to the next, cracks only grow: every crack is
 * still there, its points still on its path in order (a junction may split
 * a segment), its length and ends unchanged. */
static void expect_grown(const PeelSnapshot *a, const PeelSnapshot *b)
{
    cr_assert_geq(b->net.n, a->net.n);
    for (int i = 0; i < a->net.n; i++) {
        const PeelCrack *x = &a->net.cracks[i], *y = &b->net.cracks[i];
        int *at = malloc(sizeof *at * (size_t)x->n), k = 0;
        for (int p = 0; p < x->n; p++, k++) {
            while (k < y->n && (y->pts[k].x != x->pts[p].x || y->pts[k].y != x->pts[p].y))
                k++;
            cr_assert_lt(k, y->n, "crack %d lost point %d", i, p);
            at[p] = k;
        }
        cr_expect_float_eq(peel_crack_length(y), peel_crack_length(x), 1e-12);
        for (int e = 0; e < 2; e++)
            cr_expect_eq(y->ends[e].kind, x->ends[e].kind);
        /* the opening never narrows: the pieces of a split segment keep its
         * width, and a crack met by another only widens; nor does a peel:
         * no later crack takes paint that came loose before it */
        for (int sg = 0; sg + 1 < x->n; sg++)
            for (int t = at[sg]; t < at[sg + 1]; t++)
                for (int side = 0; side < 2; side++) {
                    cr_expect_geq(y->segs[t].wc[side], x->segs[sg].wc[side] - 1e-12,
                                  "crack %d segment %d narrowed", i, sg);
                    cr_expect_geq(y->segs[t].wa[side], x->segs[sg].wa[side] - 1e-12,
                                  "crack %d segment %d side %d: peel %g -> %g", i, sg, side, x->segs[sg].wa[side],
                                  y->segs[t].wa[side]);
                }
        free(at);
    }
}

/* One run of def at an age. */
static void run_at(PeelSurfaceDef def, double age, PeelSnapshot *out)
{
    PeelError err = {{0}};
    PeelSurface *s;
    def.age = age;
    cr_assert_eq(peel_surface_create(&def, &s, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_surface_step(s, (PeelBudget){0}, &err), 1, "%s", err.msg);
    cr_assert_eq(peel_surface_snapshot(s, out, &err), 0, "%s", err.msg);
    peel_surface_destroy(s);
}

Test(surface, stepped_in_pieces_it_ends_as_one_run_and_every_snapshot_is_valid)
{
    PeelSurfaceDef def = step_def();
    PeelError err = {{0}};

    PeelSnapshot whole;
    run_at(def, def.age, &whole);
    cr_assert(whole.done);
    cr_assert_gt(whole.net.n, 8, "a surface with something to step through: %d cracks", whole.net.n);
    Outputs ow;
    write_outputs(&def, &whole, "whole", &ow);

    PeelSurface *s;
    cr_assert_eq(peel_surface_create(&def, &s, &err), 0, "%s", err.msg);
    PeelSnapshot prev;
    cr_assert_eq(peel_surface_snapshot(s, &prev, &err), 0, "%s", err.msg);
    cr_expect_eq(prev.net.n, 0, "nothing before the first step");
    cr_expect(!prev.done);
    int budgets[] = {1, 2, 3, 5}, steps = 0, rc = 0;
    while (rc == 0) {
        int budget = budgets[steps++ % 4];
        int before = peel_surface_cracks(s);
        rc = peel_surface_step(s, (PeelBudget){.cracks = budget}, &err);
        cr_assert_geq(rc, 0, "%s", err.msg);
        cr_assert_leq(peel_surface_cracks(s) - before, budget, "a step keeps to its budget");
        PeelSnapshot cur;
        cr_assert_eq(peel_surface_snapshot(s, &cur, &err), 0, "%s", err.msg);
        expect_valid(&def, &cur);
        expect_grown(&prev, &cur);
        peel_snapshot_free(&prev);
        prev = cur;
    }
    cr_expect_gt(steps, 4, "stepped in pieces: %d steps", steps);
    cr_assert_eq(peel_surface_step(s, (PeelBudget){.cracks = 3}, &err), 1, "done stays done");

    Outputs op;
    write_outputs(&def, &prev, "pieces", &op);
    cr_expect(same_file(ow.inc, op.inc), "NAME.inc differs between one run and steps");
    cr_expect(same_file(ow.json, op.json), "cracks.json differs between one run and steps");
    cr_expect(!memcmp(ow.mask, op.mask, sizeof *ow.mask * (size_t)def.mask.width * def.mask.height),
              "the mask differs between one run and steps");
    cr_expect_eq(prev.sim.cracks, whole.sim.cracks);
    cr_expect_eq(prev.sim.relax_updates, whole.sim.relax_updates);
    free(ow.mask);
    free(op.mask);
    peel_snapshot_free(&prev);
    peel_snapshot_free(&whole);
    peel_surface_destroy(s);
}

Test(surface, a_snapshot_stands_alone_after_the_surface_is_gone)
{
    PeelSurfaceDef def = step_def();
    PeelError err = {{0}};
    PeelSurface *s;
    PeelSnapshot snap;
    cr_assert_eq(peel_surface_create(&def, &s, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_surface_step(s, (PeelBudget){.cracks = 4}, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_surface_snapshot(s, &snap, &err), 0, "%s", err.msg);
    peel_surface_destroy(s);
    cr_expect_eq(snap.net.n, 4);
    expect_valid(&def, &snap);
    peel_snapshot_free(&snap);
}

/* Says stop once it has been asked `after` times. */
static int stop_after(void *user)
{
    int *left = user;
    return (*left)-- <= 0;
}

Test(surface, a_snapshot_asked_to_stop_while_it_cuts_the_strips_fails_and_leaves_nothing)
{
    /* Ctrl-C is heard while a heavy surface's strips are cut (a second or
     * more of a big scene's snapshot): the snapshot asks before every
     * crack, fails with "interrupted" and leaves nothing; asked never, or
     * with a stop that says go on, it is whole */
    PeelSurfaceDef def = step_def();
    PeelError err = {{0}};
    PeelSurface *s;
    PeelSnapshot snap;
    cr_assert_eq(peel_surface_create(&def, &s, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_surface_step(s, (PeelBudget){0}, &err), 1, "%s", err.msg);
    cr_assert_eq(peel_surface_snapshot(s, &snap, &err), 0, "%s", err.msg);
    int n = snap.net.n;
    cr_assert_gt(n, 5);
    peel_snapshot_free(&snap);
    int left = 3;
    peel_surface_set_stop(s, (PeelStop){stop_after, &left});
    cr_expect_eq(peel_surface_snapshot(s, &snap, &err), -1);
    cr_expect_str_eq(err.msg, "interrupted");
    cr_expect_eq(snap.net.n, 0, "an interrupted snapshot leaves nothing");
    cr_expect_null(snap.stations);
    cr_expect_lt(left, 0, "asked more than the three times it said go on");
    left = 1 << 30;
    cr_expect_eq(peel_surface_snapshot(s, &snap, &err), 0, "%s", err.msg);
    cr_expect_eq(snap.net.n, n);
    expect_valid(&def, &snap);
    peel_snapshot_free(&snap);
    /* and the last snapshot, which frees the grid, alike */
    left = 0;
    cr_expect_eq(peel_surface_finish(s, &snap, &err), -1);
    cr_expect_str_eq(err.msg, "interrupted");
    cr_expect_null(snap.stations);
    peel_surface_destroy(s);
}

Test(surface, defaults_come_from_the_schema_and_resolve_like_a_scene)
{
    PeelSurfaceDef d = peel_surface_def_default();
    PeelScene s;
    PeelError err = {{0}};
    cr_assert_eq(load_text("surfaces = ({ });", &s, &err, NULL, 0), 0, "%s", err.msg);
    const PeelSurfaceDef *r = &s.surfaces[0];
    cr_expect_str_eq(d.name, r->name);
    cr_expect_float_eq(d.cell_size, r->cell_size, 1e-15);
    cr_expect_float_eq(d.paint.adhesion.value, r->paint.adhesion.value, 1e-15);
    cr_expect_float_eq(d.paint.strength_crack_factor, r->paint.strength_crack_factor, 1e-15);
    cr_expect_eq(d.sim.max_cracks, r->sim.max_cracks);
    cr_expect_float_eq(d.merge.max_turn, r->merge.max_turn, 1e-15);
    cr_expect_float_eq(d.curl.taper, r->curl.taper, 1e-15);
    cr_expect_float_eq(d.curl.min_width, r->curl.min_width, 1e-15);
    cr_expect_eq(d.mask.width, r->mask.width);
    cr_expect_eq(d.mask.height, r->mask.height);
    cr_expect_eq(d.seed, r->seed);
    peel_scene_clear(&s);
}

/* ---- aging (model.md, "Time") ---- */

/* The tallest point of crack i's curls in a snapshot. */
static double curl_height(const PeelSurfaceDef *def, const PeelSnapshot *s, int i)
{
    PeelSnapshot one = *s; /* a view of crack i alone */
    one.net.n = 1;
    one.net.cracks = &s->net.cracks[i];
    one.stations = &s->stations[i];
    PeelMesh m;
    PeelError err = {{0}};
    cr_assert_eq(peel_curl_build(&one, &def->curl, &m, &err), 0, "%s", err.msg);
    double top = 0;
    for (int k = 0; k < m.nv; k++)
        top = fmax(top, m.v[3 * k + 2]);
    peel_mesh_free(&m);
    return top;
}

/* Total length, and the opening summed over it (the area of the cracks). */
static void opening(const PeelSnapshot *s, double *length, double *area)
{
    *length = *area = 0;
    for (int i = 0; i < s->net.n; i++) {
        const PeelCrack *c = &s->net.cracks[i];
        for (int k = 0; k + 1 < c->n; k++) {
            double l = peel_v2_len(peel_v2_sub(c->pts[k + 1], c->pts[k]));
            *length += l;
            *area += l * (c->segs[k].wc[0] + c->segs[k].wc[1]);
        }
    }
}

/* Steps def through N frames of its age, checking each against the one
 * before, and the last against the full run. */
static void expect_aging(PeelSurfaceDef def, int N)
{
    PeelError err = {{0}};
    PeelSnapshot whole;
    run_at(def, def.age, &whole);
    Outputs ow;
    write_outputs(&def, &whole, "age_whole", &ow);

    PeelSurface *s;
    cr_assert_eq(peel_surface_create(&def, &s, &err), 0, "%s", err.msg);
    const PeelGrid *g = peel_surface_grid(s);
    size_t cells = (size_t)g->nx * g->ny;
    uint8_t *was = calloc(cells, 1);
    PeelSnapshot prev = {0};
    double *height = NULL;
    int *counts = calloc((size_t)N, sizeof *counts);
    for (int f = 0; f < N; f++) {
        double until = (double)(f + 1) / N;
        cr_assert_eq(peel_surface_step(s, (PeelBudget){.until = until}, &err), 1, "%s", err.msg);
        PeelSnapshot cur;
        cr_assert_eq(peel_surface_snapshot(s, &cur, &err), 0, "%s", err.msg);
        cr_expect_float_eq(cur.age, until * def.age, 1e-12, "frame %d at age %g", f + 1, cur.age);
        counts[f] = cur.net.n;
        expect_valid(&def, &cur);
        expect_grown(&prev, &cur);
        /* every detached cell stays detached */
        size_t lost = 0;
        for (size_t c = 0; c < cells; c++) {
            lost += was[c] && g->cells[c].detached == PEEL_CELL_ATTACHED;
            was[c] |= g->cells[c].detached != PEEL_CELL_ATTACHED;
        }
        cr_expect_eq(lost, 0, "frame %d: %zu cells attached again", f + 1, lost);
        /* and no curl sinks back */
        height = realloc(height, sizeof *height * (size_t)(cur.net.n + 1));
        for (int i = 0; i < cur.net.n; i++) {
            double hgt = curl_height(&def, &cur, i);
            if (i < prev.net.n)
                /* (to a part in ten thousand: the rows where a strip
                 * narrows to its point move as the strips beside it grow,
                 * and the top is taken at the rows; a strip narrower than
                 * its roll rises with its width, at the paint's radius,
                 * and those rows sample it anew: 4e-5 of a 5 mm curl on
                 * the flat panel) */
                cr_expect_geq(hgt, height[i] * (1 - 1e-4) - 1e-12, "frame %d: crack %d's curl sank from %.9g to %.9g",
                              f + 1, i, height[i], hgt);
            height[i] = hgt;
        }
        peel_snapshot_free(&prev);
        prev = cur;
    }
    cr_expect_eq(counts[0] < counts[N / 2] && counts[N / 2] < counts[N - 1], 1,
                 "the paint ages over the frames: %d, %d, %d cracks", counts[0], counts[N / 2], counts[N - 1]);
    cr_expect_gt(counts[0], 0, "the first frame already shows a crack");
    Outputs of;
    write_outputs(&def, &prev, "age_last", &of);
    cr_expect(same_file(ow.inc, of.inc), "the last frame's NAME.inc differs from the full run's");
    cr_expect(same_file(ow.json, of.json), "the last frame's cracks.json differs from the full run's");
    cr_expect(!memcmp(ow.mask, of.mask, sizeof *ow.mask * (size_t)def.mask.width * def.mask.height),
              "the last frame's mask differs from the full run's");
    free(ow.mask);
    free(of.mask);
    free(was);
    free(height);
    free(counts);
    peel_snapshot_free(&prev);
    peel_snapshot_free(&whole);
    peel_surface_destroy(s);
}

Test(age, frames_grow_monotonically_and_the_last_is_the_full_run)
{
    expect_aging(step_def(), 6);
}

Test(age, the_flat_panel_ages_monotonically_over_eight_frames)
{
    PeelSceneOptions o = peel_scene_options_default();
    PeelScene sc;
    PeelError err = {{0}};
    cr_assert_eq(peel_scene_read("tests/scenes/flat.scene", &o, &sc, &err), 0, "%s", err.msg);
    expect_aging(sc.surfaces[0], 8);
    peel_scene_clear(&sc);
}

Test(age, a_younger_paint_has_fewer_narrower_cracks_and_less_peeling)
{
    PeelSurfaceDef def = step_def();
    static const double ages[] = {0, 0.3, 0.6, 1};
    PeelSnapshot s[4];
    for (int k = 0; k < 4; k++)
        run_at(def, ages[k], &s[k]);
    cr_expect_eq(s[0].net.n, 0, "fresh paint has no crack");
    cr_expect_eq(s[0].sim.detached_cells, 0, "fresh paint holds everywhere");
    double len[4], area[4];
    for (int k = 0; k < 4; k++)
        opening(&s[k], &len[k], &area[k]);
    for (int k = 1; k < 4; k++) {
        cr_expect_geq(s[k].net.n, s[k - 1].net.n, "cracks at age %g", ages[k]);
        cr_expect_geq(len[k], len[k - 1], "length at age %g", ages[k]);
        cr_expect_geq(area[k], area[k - 1], "opening at age %g", ages[k]);
        cr_expect_geq(s[k].sim.detached_cells, s[k - 1].sim.detached_cells, "peeling at age %g", ages[k]);
    }
    /* and strictly so from 0.3 to 1: age does something */
    cr_expect_lt(s[1].net.n, s[3].net.n, "%d cracks at 0.3, %d at 1", s[1].net.n, s[3].net.n);
    cr_expect_lt(len[1], len[3]);
    cr_expect_lt(s[1].sim.detached_cells, s[3].sim.detached_cells);
    /* narrower: the first crack, there at every age (a junction may split
     * its segments later), opens as the stress rises */
    cr_assert_gt(s[1].net.n, 0);
    double wl[2] = {0, 0};
    for (int a = 0; a < 2; a++) {
        const PeelCrack *c = &s[a ? 3 : 1].net.cracks[0];
        for (int k = 0; k + 1 < c->n; k++)
            wl[a] += peel_v2_len(peel_v2_sub(c->pts[k + 1], c->pts[k])) * (c->segs[k].wc[0] + c->segs[k].wc[1]);
    }
    cr_expect_lt(wl[0], 0.95 * wl[1], "the first crack opens %g m2 at age 0.3, %g at 1", wl[0], wl[1]);
    for (int k = 0; k < 4; k++)
        peel_snapshot_free(&s[k]);
}

/* The length of each crack's stations (the path the mask, the curls and
 * cracks.json show) in frames 1 ... N of def, into len[f * cap + i]; the
 * cracks' count at the end. */
static int shown_lengths(PeelSurfaceDef def, int N, double *len, int cap)
{
    PeelError err = {{0}};
    PeelSurface *s;
    cr_assert_eq(peel_surface_create(&def, &s, &err), 0, "%s", err.msg);
    int n = 0;
    for (int f = 0; f < N; f++) {
        PeelSnapshot cur;
        cr_assert_eq(peel_surface_step(s, (PeelBudget){.until = (double)(f + 1) / N}, &err), 1, "%s", err.msg);
        cr_assert_eq(peel_surface_snapshot(s, &cur, &err), 0, "%s", err.msg);
        cr_assert_leq(cur.net.n, cap);
        for (int i = 0; i < cap; i++) {
            const PeelStations *st = i < cur.net.n ? &cur.stations[i] : NULL;
            len[f * cap + i] = st && st->n >= 2 ? st->st[st->n - 1].s : (i < cur.net.n ? 0 : -1);
        }
        n = cur.net.n;
        peel_snapshot_free(&cur);
    }
    peel_surface_destroy(s);
    return n;
}

/* Aging grows cracks (docs/model.md, "Time"): a crack shows first as a
 * short piece round where it began, and its tips advance over the later
 * frames until it has its whole length; with sim.grow = 0 it appears
 * whole. */
Test(age, a_crack_appears_short_and_its_tips_advance_over_the_frames)
{
    enum { N = 8, CAP = 4096 };
    PeelSurfaceDef def = step_def();
    double *len = malloc(sizeof *len * N * CAP);
    cr_assert(len);
    int n = shown_lengths(def, N, len, CAP);
    cr_assert_gt(n, 10);
    int young = 0, short_first = 0, advancing = 0;
    for (int i = 0; i < n; i++) {
        int f0 = 0;
        while (f0 < N && len[f0 * CAP + i] < 0)
            f0++;
        double final = len[(N - 1) * CAP + i];
        for (int f = f0 + 1; f < N; f++)
            cr_expect_geq(len[f * CAP + i], len[(f - 1) * CAP + i] - 1e-9, "crack %d shrank in frame %d", i, f + 1);
        if (f0 >= N - 1 || final < 8 * def.cell_size)
            continue;
        young++;
        short_first += len[f0 * CAP + i] < 0.75 * final;
        int steps = 0;
        for (int f = f0 + 1; f < N; f++)
            steps += len[f * CAP + i] > len[(f - 1) * CAP + i] + 1e-9;
        advancing += steps >= 2;
    }
    cr_assert_gt(young, 5, "cracks born before the last frame, 8 cells or longer: %d", young);
    cr_expect_geq(short_first, 0.8 * young, "%d of %d cracks appear at under 3/4 of their length", short_first, young);
    cr_expect_geq(advancing, 0.5 * young, "%d of %d cracks lengthen over two frames or more", advancing, young);

    /* grow 0: every crack appears whole */
    def.sim.grow = 0;
    n = shown_lengths(def, N, len, CAP);
    for (int i = 0; i < n; i++)
        for (int f = 0; f < N; f++)
            if (len[f * CAP + i] >= 0)
                cr_expect_float_eq(len[f * CAP + i], len[(N - 1) * CAP + i], 1e-12, "grow 0: crack %d in frame %d", i, f + 1);
    free(len);
}

Test(age, a_capped_run_spreads_its_cracks_over_the_age)
{
    PeelSurfaceDef def = step_def();
    def.sim.max_cracks = 10;
    PeelSnapshot half, all;
    run_at(def, 0.5, &half);
    run_at(def, 1, &all);
    cr_expect_eq(all.net.n, 10, "the cap holds at the end");
    cr_expect_leq(half.net.n, 5, "at most half the cap by age 0.5: %d", half.net.n);
    cr_expect_gt(half.net.n, 0);
    peel_snapshot_free(&half);
    peel_snapshot_free(&all);
}

Test(surface, frames_are_named_by_their_number_and_the_last_by_the_scene)
{
    char buf[64];
    peel_pov_frame_prefix("door", 0, 3, buf, sizeof buf);
    cr_expect_str_eq(buf, "door_f0001");
    peel_pov_frame_prefix("door", 1, 3, buf, sizeof buf);
    cr_expect_str_eq(buf, "door_f0002");
    /* the last frame's outputs are the normal ones, names and all */
    peel_pov_frame_prefix("door", 2, 3, buf, sizeof buf);
    cr_expect_str_eq(buf, "door");
    peel_pov_frame_prefix("door", 0, 1, buf, sizeof buf);
    cr_expect_str_eq(buf, "door");
}
