/* Crack openings on the shipped scenes (issue 29): where the paint stays
 * on, a crack opens by what the film's shrinkage releases, a hairline of a
 * fraction of a millimetre to about a millimetre; the wide bare areas come
 * from paint that came loose. The damage itself stays: the door still
 * peels as much as the paper's. */
#include "support.h"

typedef struct {
    double *open, *len; /* per segment: opening (metres) and length */
    int n, cap;
    double loose, area;
} Openings;

static void gather_scene(const char *path, Openings *o)
{
    Run r;
    load_seeded(path, 0, &r);
    PeelScene scene = r.scene;
    for (int k = 0; k < scene.n_surfaces; k++) {
        r.scene = scene;
        run_def(&scene.surfaces[k], &r);
        const PeelNetwork *net = &r.snap.net;
        for (int c = 0; c < net->n; c++) {
            const PeelCrack *cr = &net->cracks[c];
            /* the paper's cracks: the hairlines inside the cells (the third
             * generation, docs/model.md) open a tenth of a millimetre by
             * design, and the door's 1500 and the wall's 400 are most of
             * their crack length (tests/test_fine.c holds them) */
            if (cr->fine)
                continue;
            for (int i = 0; i + 1 < cr->n; i++) {
                if (o->n == o->cap) {
                    o->cap = o->cap ? 2 * o->cap : 1024;
                    o->open = realloc(o->open, sizeof *o->open * (size_t)o->cap);
                    o->len = realloc(o->len, sizeof *o->len * (size_t)o->cap);
                    cr_assert(o->open && o->len);
                }
                o->open[o->n] = cr->segs[i].wc[0] + cr->segs[i].wc[1];
                o->len[o->n++] = peel_v2_len(peel_v2_sub(cr->pts[i + 1], cr->pts[i]));
            }
        }
        o->loose += peel_network_loose_area(net);
        o->area += r.snap.width * r.snap.height;
        peel_snapshot_free(&r.snap);
        peel_surface_destroy(r.surf);
        r.surf = NULL;
    }
    peel_scene_clear(&scene);
}

/* The opening below which half the crack length lies. */
static double weighted_median(const Openings *o)
{
    double total = 0;
    for (int i = 0; i < o->n; i++)
        total += o->len[i];
    /* selection by repeated minimum is quadratic; a sort of indices is enough */
    int *ix = malloc(sizeof *ix * (size_t)o->n);
    cr_assert(ix);
    for (int i = 0; i < o->n; i++)
        ix[i] = i;
    for (int i = 1; i < o->n; i++) {
        int v = ix[i], j = i;
        while (j > 0 && o->open[ix[j - 1]] > o->open[v]) {
            ix[j] = ix[j - 1];
            j--;
        }
        ix[j] = v;
    }
    double acc = 0, m = 0;
    for (int i = 0; i < o->n; i++) {
        acc += o->len[ix[i]];
        if (acc >= total / 2) {
            m = o->open[ix[i]];
            break;
        }
    }
    free(ix);
    return m;
}

static void check_scene(const char *path, double *share)
{
    Openings o = {0};
    gather_scene(path, &o);
    cr_assert_gt(o.n, 100, "%s: %d segments", path, o.n);
    double mm = weighted_median(&o) * 1000;
    cr_expect(mm >= 0.2 && mm <= 1.5, "%s: the length-weighted median opening is %.2f mm, not a hairline of 0.2 to 1.5 mm",
              path, mm);
    if (share)
        *share = o.loose / o.area;
    free(o.open);
    free(o.len);
}

Test(opening, the_door_opens_hairlines_and_still_peels_as_the_papers_does)
{
    double share;
    check_scene("scenes/door.scene", &share);
    /* the door's loose share before the openings were narrowed: 0.124 */
    cr_expect(share > 0.124 / 2 && share < 0.124 * 2, "detached share %.3f", share);
}

Test(opening, the_wall_and_the_shutters_open_hairlines)
{
    check_scene("scenes/wall.scene", NULL);
    check_scene("scenes/shutters.scene", NULL);
}
