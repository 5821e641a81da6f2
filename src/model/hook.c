/* Tips that turn into a nearby crack (added; docs/model.md, "Hooks").
 * Beside an older crack's free face the stress across the face is
 * released, so what drives a tip there is the stress along the face: a
 * tip that runs out of drive near an older crack turns towards it and
 * meets it at about a right angle, a T, instead of stopping short of it
 * (the older crack's relieved band is where the tip lost its drive). */
#include "model/sim_impl.h"

/* Whether q lies within a tenth of a cell of a border (a wrapped axis
 * has none): a tip turned in there would split the crack a hair from the
 * border, where the curls' rows of its last piece would fold (the border
 * ends' BORDER_REACH, propagate.c). */
static int by_border(const PeelGrid *g, PeelVec2 q)
{
    double r = 0.1 * g->h;
    return (!g->wrap[0] && (q.x < r || q.x > g->width - r)) || (!g->wrap[1] && (q.y < r || q.y > g->height - r));
}

/* The closest point to p of crack k's path, and its distance. */
static double closest_on(const PeelCrack *k, PeelVec2 p, PeelVec2 *foot)
{
    double best = 1e300;
    for (int i = 0; i + 1 < k->n; i++) {
        double t, d = peel_seg_dist(p, k->pts[i], k->pts[i + 1], &t);
        if (d < best) {
            best = d;
            *foot = peel_v2_lerp(k->pts[i], k->pts[i + 1], t);
        }
    }
    return best;
}

int peel_sim_hook_target(const Sim *s, PeelVec2 p, PeelVec2 dir, double reach, PeelVec2 *foot)
{
    const PeelGrid *g = s->g;
    int ci = (int)floor(p.x / g->h), cj = (int)floor(p.y / g->h), r = (int)ceil(reach / g->h);
    int best = -1, seen[16], n_seen = 0;
    double best_d = reach;
    for (int j = cj - r; j <= cj + r; j++)
        for (int i = ci - r; i <= ci + r; i++) {
            /* no hook across a wrap: the paths' coordinates do not wrap */
            if (i < 0 || j < 0 || i >= g->nx || j >= g->ny)
                continue;
            int id = g->cells[j * g->nx + i].crack, dup = 0;
            if (id == PEEL_NO_CRACK || id == s->cur.id || id >= s->net->n)
                continue;
            for (int k = 0; k < n_seen; k++)
                dup |= seen[k] == id;
            if (dup || n_seen == 16)
                continue;
            seen[n_seen++] = id;
            PeelVec2 f;
            double d = closest_on(&s->net->cracks[id], p, &f);
            /* ahead of the tip or beside it, never behind: a tip does not
             * turn back */
            if (d < best_d && peel_v2_dot(peel_v2_sub(f, p), dir) > -0.2 * d && !by_border(g, f)) {
                best_d = d;
                best = id;
                *foot = f;
            }
        }
    return best;
}
