/* The crack network's own operations and the random generator. */
#include <math.h>

#include "core/rng.h"
#include "support.h"

static PeelCrack line_crack(int n)
{
    PeelCrack c;
    memset(&c, 0, sizeof c);
    c.n = n;
    c.pts = malloc(sizeof *c.pts * (size_t)n);
    c.segs = calloc((size_t)n, sizeof *c.segs);
    c.split = calloc((size_t)n, 1);
    for (int i = 0; i < n; i++)
        c.pts[i] = peel_v2(i, 0);
    for (int i = 0; i + 1 < n; i++) {
        c.segs[i].wc[0] = i + 1;
        c.segs[i].wc[1] = 10 * (i + 1);
    }
    c.ends[0] = (PeelEnd){PEEL_END_FREE, -1, c.pts[0]};
    c.ends[1] = (PeelEnd){PEEL_END_BOUNDARY, -1, c.pts[n - 1]};
    return c;
}

Test(crack, split_keeps_the_path_and_the_widths)
{
    PeelCrack c = line_crack(3);
    int v = peel_crack_split(&c, 1, 0.25);
    cr_assert_eq(v, 2);
    cr_assert_eq(c.n, 4);
    cr_expect_float_eq(c.pts[2].x, 1.25, 1e-12);
    cr_expect_float_eq(c.pts[3].x, 2.0, 1e-12);
    cr_expect_float_eq(c.segs[1].wc[0], 2, 1e-12);
    cr_expect_float_eq(c.segs[2].wc[0], 2, 1e-12);
    cr_expect_float_eq(peel_crack_length(&c), 2.0, 1e-12);
    free(c.pts);
    free(c.segs);
    free(c.split);
}

Test(crack, bisectors_and_vertex_widths)
{
    PeelCrack c = line_crack(3);
    c.pts[2] = peel_v2(1, 1); /* a right angle at vertex 1 */
    PeelVec2 b = peel_crack_bisector(&c, 1);
    cr_expect_float_eq(peel_v2_len(b), 1.0, 1e-12);
    cr_expect_float_eq(b.x, -sqrt(0.5), 1e-12);
    cr_expect_float_eq(b.y, sqrt(0.5), 1e-12);
    PeelVec2 e = peel_crack_bisector(&c, 0);
    cr_expect_float_eq(e.y, 1.0, 1e-12); /* an end: the segment's normal */
    cr_expect_float_eq(peel_crack_vertex_width(&c, 0, PEEL_WIDTH_CRACK, 0), 0, 1e-12);  /* free end closes */
    cr_expect_float_eq(peel_crack_vertex_width(&c, 1, PEEL_WIDTH_CRACK, 1), 15, 1e-12); /* mean of 10 and 20 */
    cr_expect_float_eq(peel_crack_vertex_width(&c, 2, PEEL_WIDTH_CRACK, 0), 2, 1e-12);  /* border end stays open */
    free(c.pts);
    free(c.segs);
    free(c.split);
}

Test(rng, seeded_uniform_and_spread)
{
    PeelRng a, b;
    peel_rng_seed(&a, 42);
    peel_rng_seed(&b, 42);
    double sum = 0;
    int bins[10] = {0};
    for (int i = 0; i < 100000; i++) {
        double u = peel_rng_unit(&a);
        cr_assert_eq(u, peel_rng_unit(&b));
        cr_assert(u >= 0 && u < 1);
        sum += u;
        bins[(int)(u * 10)]++;
    }
    cr_expect_float_eq(sum / 100000, 0.5, 0.01);
    for (int k = 0; k < 10; k++)
        cr_expect(bins[k] > 9500 && bins[k] < 10500, "bin %d: %d", k, bins[k]);
    PeelRng c;
    peel_rng_seed(&c, 43);
    peel_rng_seed(&a, 42);
    cr_expect_neq(peel_rng_next(&a), peel_rng_next(&c));
}
