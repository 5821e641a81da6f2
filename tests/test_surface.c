/* The steppable surface: stepped in pieces it ends exactly where one
 * uninterrupted run ends, every snapshot on the way is a complete result
 * the writers accept, and cracks only ever grow. */
#include <math.h>

#include "peel/curl.h"
#include "peel/mask.h"
#include "peel/pov.h"
#include "peel/report.h"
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
    long long faces;
    cr_assert_eq(peel_pov_curls_open(&curls, &map, tmp_dir(), &err), 0, "%s", err.msg);
    cr_assert_eq(peel_curl_stream(snap, &def->curl, peel_pov_curls_add, &curls, &faces, &err), 0, "%s", err.msg);
    PeelPovScene pov = {&scene, &curls};
    PeelSurfaceResult res = {def, *snap, faces, 0};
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
        cr_assert_eq(peel_writer_close(w, paths[k], &err), 0, "%s", err.msg);
        free(w);
    }
    peel_pov_curls_close(&curls);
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
         * width, and a crack met by another only widens */
        for (int sg = 0; sg + 1 < x->n; sg++)
            for (int t = at[sg]; t < at[sg + 1]; t++)
                for (int side = 0; side < 2; side++)
                    cr_expect_geq(y->segs[t].wc[side], x->segs[sg].wc[side], "crack %d segment %d narrowed", i, sg);
        free(at);
    }
}

Test(surface, stepped_in_pieces_it_ends_as_one_run_and_every_snapshot_is_valid)
{
    PeelSurfaceDef def = step_def();
    PeelError err = {{0}};

    PeelSurface *one;
    PeelSnapshot whole;
    cr_assert_eq(peel_surface_create(&def, &one, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_surface_step(one, (PeelBudget){0}, &err), 1, "%s", err.msg);
    cr_assert_eq(peel_surface_snapshot(one, &whole, &err), 0, "%s", err.msg);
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
        rc = peel_surface_step(s, (PeelBudget){budget}, &err);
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
    cr_assert_eq(peel_surface_step(s, (PeelBudget){3}, &err), 1, "done stays done");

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
    peel_surface_destroy(one);
}

Test(surface, a_snapshot_stands_alone_after_the_surface_is_gone)
{
    PeelSurfaceDef def = step_def();
    PeelError err = {{0}};
    PeelSurface *s;
    PeelSnapshot snap;
    cr_assert_eq(peel_surface_create(&def, &s, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_surface_step(s, (PeelBudget){4}, &err), 0, "%s", err.msg);
    cr_assert_eq(peel_surface_snapshot(s, &snap, &err), 0, "%s", err.msg);
    peel_surface_destroy(s);
    cr_expect_eq(snap.net.n, 4);
    expect_valid(&def, &snap);
    peel_snapshot_free(&snap);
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
    peel_scene_free(&s);
}
