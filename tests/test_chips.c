/* The chips out of an opening's edges (strip/chips.c; docs/model.md,
 * "Chips"): bites of varied size, most small and a few large, each
 * steeper on one side, spaced irregularly (the old chips, one smooth
 * symmetric bump of much the same size, read as a string of beads along
 * the door's cracks). Measured on the opening's factor along 40 m of arc
 * of three cracks' sides, at the door's keys. */
#include <math.h>

#include "strip/chips.h"
#include "support.h"

#define STEP 0.0001 /* 0.1 mm */
#define NS 400000   /* 40 m */
#define MAXB 20000

typedef struct {
    int n;
    double depth[MAXB], width[MAXB], lean[MAXB], at[MAXB];
} Bites;

/* The bites of side 0 of crack id: every local maximum of the factor that
 * stands 0.1 rough.chips above the lowest point within 3 rough.fine on
 * either side (the wander, +-0.15 over 8 rough.fine, does not); its depth
 * that height over rough.chips, its width where it is half as deep, and
 * how far it leans, |log(rise / fall)| at half its depth (0: symmetric). */
static void bites_of(const PeelSurfaceDef *def, int id, Bites *b)
{
    static double f[NS];
    double A = def->rough.chips;
    int win = (int)(3 * def->rough.fine / STEP);
    for (int i = 0; i < NS; i++)
        f[i] = peel_chips_factor(def, id, 0, i * STEP);
    b->n = 0;
    for (int i = win; i + win < NS && b->n < MAXB; i++) {
        if (!(f[i] > f[i - 1] && f[i] >= f[i + 1]))
            continue;
        double lo = 1e300, ro = 1e300;
        for (int j = i - win; j <= i; j++)
            lo = fmin(lo, f[j]);
        for (int j = i; j <= i + win; j++)
            ro = fmin(ro, f[j]);
        double h = f[i] - fmax(lo, ro);
        if (h < 0.1 * A)
            continue;
        int l = i, r = i;
        while (f[l] > f[i] - 0.5 * h)
            l--;
        while (f[r] > f[i] - 0.5 * h)
            r++;
        b->depth[b->n] = h / A;
        b->width[b->n] = (r - l) * STEP;
        b->lean[b->n] = fabs(log((i - l + 0.5) / (r - i + 0.5)));
        b->at[b->n++] = i * STEP;
    }
}

Test(crack_chips, are_bites_of_varied_size_leaning_and_irregularly_spaced)
{
    PeelSurfaceDef def = peel_surface_def_default();
    def.rough.chips = 1.2; /* the door's */
    def.rough.fine = 0.008;
    def.seed = 11;
    static Bites b;
    static double size[MAXB], gap[MAXB];
    for (int id = 0; id < 3; id++) {
        bites_of(&def, id, &b);
        cr_assert_gt(b.n, 400, "crack %d: %d bites in 40 m", id, b.n);
        for (int i = 0; i < b.n; i++)
            size[i] = b.depth[i] * b.width[i];
        for (int i = 0; i + 1 < b.n; i++)
            gap[i] = b.at[i + 1] - b.at[i];
        /* (old: depth 0.32, size 0.46, lean 0.09, gaps 0.80 ... 0.84;
         * now 0.50, 0.83 ... 0.89, 0.34 ... 0.39, 0.92 ... 0.94) */
        double cd = cv_of(b.depth, b.n), cs = cv_of(size, b.n), ln = mean_of(b.lean, b.n), cg = cv_of(gap, b.n - 1);
        cr_expect_gt(cd, 0.42, "crack %d: the bites' depths spread by %g only", id, cd);
        cr_expect_gt(cs, 0.65, "crack %d: the bites' sizes (depth x width) spread by %g only", id, cs);
        cr_expect_gt(ln, 0.2, "crack %d: the bites lean by %g: symmetric beads", id, ln);
        cr_expect_gt(cg, 0.88, "crack %d: the bites' spacing spreads by %g: too regular", id, cg);
        /* a few large ones among many small */
        int big = 0, small = 0;
        for (int i = 0; i < b.n; i++)
            big += b.depth[i] > 0.6, small += b.depth[i] < 0.3;
        cr_expect(big > b.n / 50 && big < small, "crack %d: %d bites over 0.6 deep, %d under 0.3", id, big, small);
    }
}

Test(crack_chips, are_in_metres_and_seeded)
{
    PeelSurfaceDef def = peel_surface_def_default(), other;
    def.rough.chips = 1.2;
    def.rough.fine = 0.008;
    other = def;
    other.cell_size = def.cell_size / 2;
    int differ = 0;
    for (int i = 0; i < 2000; i++) {
        double s = i * 0.0007;
        cr_assert_eq(peel_chips_factor(&def, 4, 1, s), peel_chips_factor(&other, 4, 1, s), "at %g m", s);
        cr_assert_geq(peel_chips_factor(&def, 4, 1, s), 0.5);
        differ += peel_chips_factor(&def, 4, 1, s) != peel_chips_factor(&def, 5, 1, s);
    }
    cr_expect_gt(differ, 1000, "cracks 4 and 5 chipped alike at %d of 2000 points", 2000 - differ);
}
