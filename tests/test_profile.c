/* The width along a crack (docs/model.md, "Width along a crack"): on the
 * door an opening varies along its crack and between cracks, widest about
 * where the crack began, and narrows where it runs into an older crack. */
#include <criterion/criterion.h>
#include <math.h>

#include "support.h"

/* What the test reads: per long crack (not a hairline) the coefficient of variation of
 * its opening (both sides) away from its ends, and the opening by a
 * junction end against the crack's mean; and each crack's mean. */
typedef struct {
    double cv[512], junction[512], means[512];
    int n_cv, n_junction, n_means;
} Widths;


/* the coefficient of variation of v[0..n) */
static double spread(const double *v, int n)
{
    double m = 0, q = 0;
    for (int i = 0; i < n; i++)
        m += v[i] / n, q += v[i] * v[i] / n;
    return m > 0 ? sqrt(fmax(q - m * m, 0)) / m : 0;
}

static void read_widths(const PeelSnapshot *snap, const PeelSurfaceDef *def, void *acc)
{
    Widths *w = acc;
    double L = def->rough.scale;
    for (int c = 0; c < snap->net.n; c++) {
        const PeelStations *s = &snap->stations[c];
        if (s->n < 3 || snap->net.cracks[c].fine)
            continue; /* the hairlines inside the cells (test_fine.c) */
        double s0 = s->st[0].s, total = s->st[s->n - 1].s - s0;
        if (total < 8 * L)
            continue;
        double sum = 0, sq = 0, n = 0, all = 0;
        for (int j = 0; j < s->n; j++) {
            double d = fmin(s->st[j].s - s0, total - (s->st[j].s - s0)), v = s->st[j].wc[0] + s->st[j].wc[1];
            all += v / s->n;
            if (d < 2.5 * L)
                continue;
            sum += v, sq += v * v, n++;
        }
        if (n < 10 || sum <= 0)
            continue;
        double m = sum / n;
        if (w->n_cv < 512)
            w->cv[w->n_cv++] = sqrt(fmax(sq / n - m * m, 0)) / m;
        if (w->n_means < 512)
            w->means[w->n_means++] = all;
        for (int e = 0; e < 2; e++) {
            if (snap->net.cracks[c].ends[e].kind != PEEL_END_JUNCTION || w->n_junction >= 512)
                continue;
            double near = 0, k = 0;
            for (int j = 0; j < s->n; j++) {
                double d = e ? total - (s->st[j].s - s0) : s->st[j].s - s0;
                if (d <= 0.5 * L)
                    near += s->st[j].wc[0] + s->st[j].wc[1], k++;
            }
            if (k > 0)
                w->junction[w->n_junction++] = near / k / all;
        }
    }
}

Test(profile, the_doors_openings_vary_along_a_crack_and_narrow_where_they_meet_another)
{
    static Widths on, off;
    door_panels(1, 1, read_widths, &on);
    door_panels(0, 1, read_widths, &off);
    cr_assert_geq(on.n_cv, 20, "only %d long cracks", on.n_cv);
    cr_assert_geq(on.n_junction, 20, "only %d junction ends", on.n_junction);
    double cv = doubles_median(on.cv, on.n_cv), cv0 = doubles_median(off.cv, off.n_cv);
    double jn = doubles_median(on.junction, on.n_junction), jn0 = doubles_median(off.junction, off.n_junction);
    /* between cracks: the spread of the cracks' mean openings */
    double between = spread(on.means, on.n_means), between0 = spread(off.means, off.n_means);
    cr_log_info("cv %.3f (without %.3f), junction %.3f (without %.3f), between %.3f (without %.3f)", cv, cv0, jn,
                jn0, between, between0);
    cr_expect_geq(cv, 0.3, "a crack's opening varies by %.3f of its mean along it (without the profile %.3f)", cv, cv0);
    cr_expect_leq(jn, 0.5, "by a junction end the opening is %.3f of the crack's mean (without %.3f)", jn, jn0);
    cr_expect_geq(between, 1.2 * between0, "the cracks' mean openings spread by %.3f (without %.3f)", between, between0);
}
