/* The junctions along each side of each crack, and the square ends (cells.h). */
#include "strip/cells.h"

#include <stdlib.h>

/* The station of crack J's stations nearest p. */
static int nearest_station(const PeelStations *s, PeelVec2 p)
{
    int k = 0;
    double best = 1e300;
    for (int j = 0; j < s->n; j++) {
        double d = peel_v2_len(peel_v2_sub(s->st[j].p, p));
        if (d < best)
            best = d, k = j;
    }
    return k;
}

int peel_cells_cuts(const PeelNetwork *net, const PeelStations *all, int n, PeelCellCuts *out)
{
    out->off = malloc((size_t)(n + 1) * sizeof *out->off);
    out->cut = NULL;
    if (!out->off)
        return -1;
    out->off[0] = 0;
    for (int i = 0; i < n; i++)
        out->off[i + 1] = out->off[i] + all[i].n;
    out->cut = calloc((size_t)out->off[n] * 2 + 1, 1);
    if (!out->cut)
        return -1;
    for (int c = 0; c < n && c < net->n; c++) {
        const PeelCrack *f = &net->cracks[c];
        for (int e = 0; e < 2 && f->n >= 2; e++) {
            int J = f->ends[e].joins;
            /* (a crack still growing towards its junction meets nothing yet) */
            if (f->ends[e].kind != PEEL_END_JUNCTION || J < 0 || J >= n || J == c || all[J].n < 2 || all[c].n < 2 ||
                all[c].cut[e])
                continue;
            PeelVec2 at = f->ends[e].at, in = peel_v2_sub(f->pts[e ? f->n - 2 : 1], f->pts[e ? f->n - 1 : 0]);
            const PeelStation *st = all[J].st;
            int k = nearest_station(&all[J], at);
            /* the side the joining crack comes from */
            out->cut[2 * (out->off[J] + k) + (peel_v2_dot(in, st[k].n) > 0 ? 0 : 1)] = 1;
        }
    }
    return 0;
}

void peel_cells_cuts_free(PeelCellCuts *c)
{
    free(c->off);
    free(c->cut);
    c->off = NULL;
    c->cut = NULL;
}

int peel_square_end(const PeelStation *a, const PeelStation *b, int side, const PeelCurlDef *def)
{
    double wmin = 0.05 * def->min_width, ea = peel_station_strip(a, side), eb = peel_station_strip(b, side);
    if (def->square <= 0 || a->gone[side] || b->gone[side])
        return 0;
    return eb < 0.5 * wmin && ea >= wmin ? 1 : (ea < 0.5 * wmin && eb >= wmin ? -1 : 0);
}

double peel_run_lift(double d, double taper, double square)
{
    double fade = d >= taper ? 1 : fmax(0, d / taper);
    if (square <= 0)
        return fade;
    double corner = 1 + PEEL_CORNER_LIFT * (1 - peel_smoothstep(taper > 0 ? d / taper : 1));
    return fade + square * (corner - fade);
}
