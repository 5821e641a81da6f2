/* For each side of each crack, the stations of the restored path are cut
 * into rows no further apart than curl.max_poly; a run of rows where the
 * detached strip is wide enough becomes one quad strip. A row is the
 * strip's cross-section: from the hinge, where the paint still holds, S
 * straight sections rising towards the crack, section i at angle
 * phi (1 + ... + i). */
#include "peel/curl.h"

#include <stdlib.h>
#include <string.h>
#include "alloc.h"

double peel_curl_section_angle(double theta, int sections, int i)
{
    double tri = sections * (sections + 1) / 2.0;
    return theta / tri * (i * (i + 1) / 2.0);
}

typedef struct {
    PeelVec2 p, n;    /* path point, unit peel direction of this side */
    double wc, wa;    /* opening and adhesion width on this side */
    double theta;     /* radians, faded towards the crack ends */
    double s;
} Row;

static int reserve(PeelMesh *m, int nv, int nf)
{
    if (m->nv + nv > m->capv) {
        int cv = m->capv, cn = m->capv, cu = m->capv, need = m->nv + nv;
        if (peel_array_reserve(&m->v, &cv, need, 3 * sizeof(double)) ||
            peel_array_reserve(&m->n, &cn, need, 3 * sizeof(double)) ||
            peel_array_reserve(&m->uv, &cu, need, 2 * sizeof(double)))
            return -1;
        m->capv = cv;
    }
    return peel_array_reserve(&m->f, &m->capf, m->nf + nf, 3 * sizeof(int));
}

static void sub3(const double *a, const double *b, double *o)
{
    o[0] = a[0] - b[0];
    o[1] = a[1] - b[1];
    o[2] = a[2] - b[2];
}

static void cross3(const double *a, const double *b, double *o)
{
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

/* Emits one quad strip over rows[0..nr). */
static int emit_strip(PeelMesh *m, const Row *rows, int nr, const PeelCurlDef *def)
{
    int S = def->sections;
    double wmax = 0;
    for (int r = 0; r < nr; r++)
        wmax = fmax(wmax, rows[r].wa - rows[r].wc);
    int per = (int)ceil(wmax / S / def->max_poly);
    if (per < 1)
        per = 1;
    int nc = S * per + 1; /* points across */
    if (reserve(m, nr * nc, 2 * (nr - 1) * (nc - 1)))
        return -1;
    int base = m->nv;
    double s0 = rows[0].s, sl = rows[nr - 1].s - s0;
    for (int r = 0; r < nr; r++) {
        const Row *w = &rows[r];
        double strip = fmax(w->wa - w->wc, 0);
        double piece = strip / (S * per);
        double x = w->p.x + w->n.x * w->wa, y = w->p.y + w->n.y * w->wa;
        double z = def->offset; /* height above the surface */
        for (int j = 0; j < nc; j++) {
            double *v = &m->v[3 * (size_t)(base + r * nc + j)];
            v[0] = x;
            v[1] = y;
            v[2] = z;
            double *uv = &m->uv[2 * (size_t)(base + r * nc + j)];
            uv[0] = sl > 0 ? (w->s - s0) / sl : 0;
            uv[1] = (double)j / (nc - 1);
            double *nn = &m->n[3 * (size_t)(base + r * nc + j)];
            nn[0] = nn[1] = nn[2] = 0;
            if (j == nc - 1)
                break;
            int sec = j / per + 1;
            double a = peel_curl_section_angle(w->theta, S, sec);
            /* towards the crack (-n) and up */
            x -= w->n.x * cos(a) * piece;
            y -= w->n.y * cos(a) * piece;
            z += sin(a) * piece;
        }
    }
    m->nv += nr * nc;
    for (int r = 0; r + 1 < nr; r++) {
        const Row *w = &rows[r];
        for (int j = 0; j + 1 < nc; j++) {
            int a = base + r * nc + j, b = a + nc, c = b + 1, d = a + 1;
            int tri[2][3] = {{a, b, c}, {a, c, d}};
            /* the painted side faces up at the hinge and away from the
             * crack as the strip curls: (sin a) n + (cos a) up */
            double ang = peel_curl_section_angle(w->theta, S, j / per + 1);
            double up[3] = {w->n.x * sin(ang), w->n.y * sin(ang), cos(ang)};
            for (int t = 0; t < 2; t++) {
                double e1[3], e2[3], fn[3];
                sub3(&m->v[3 * (size_t)tri[t][1]], &m->v[3 * (size_t)tri[t][0]], e1);
                sub3(&m->v[3 * (size_t)tri[t][2]], &m->v[3 * (size_t)tri[t][0]], e2);
                /* (u, v, height) is a left-handed frame: e2 x e1 is the
                 * normal that the right-handed 3D e1 x e2 maps to */
                cross3(e2, e1, fn);
                double area2 = sqrt(fn[0] * fn[0] + fn[1] * fn[1] + fn[2] * fn[2]);
                if (area2 < 1e-14)
                    continue; /* degenerate where a strip tapers to nothing */
                if (fn[0] * up[0] + fn[1] * up[1] + fn[2] * up[2] < 0) {
                    int tmp = tri[t][1];
                    tri[t][1] = tri[t][2];
                    tri[t][2] = tmp;
                    fn[0] = -fn[0];
                    fn[1] = -fn[1];
                    fn[2] = -fn[2];
                }
                int *f = &m->f[3 * (size_t)m->nf++];
                for (int q = 0; q < 3; q++) {
                    f[q] = tri[t][q];
                    double *nn = &m->n[3 * (size_t)tri[t][q]];
                    nn[0] += fn[0];
                    nn[1] += fn[1];
                    nn[2] += fn[2];
                }
            }
        }
    }
    /* averaged, unit vertex normals; a vertex of no face looks up */
    for (int i = base; i < m->nv; i++) {
        double *nn = &m->n[3 * (size_t)i];
        double l = sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
        if (l > 1e-20) {
            nn[0] /= l;
            nn[1] /= l;
            nn[2] /= l;
        } else {
            nn[0] = nn[1] = 0;
            nn[2] = 1;
        }
    }
    return 0;
}

static int crack_side(PeelMesh *m, const PeelCrack *c, const PeelStation *st, int ns, int side,
                      const PeelCurlDef *def, Row **rows, int *cap)
{
    double total = st[ns - 1].s, sg = side == 0 ? 1 : -1;
    double theta = def->theta * M_PI / 180;
    int nr = 0;
    /* rows: every station, plus cuts keeping rows within max_poly */
    for (int i = 0; i < ns; i++) {
        int pieces = 1;
        if (i + 1 < ns)
            pieces = (int)ceil(peel_v2_len(peel_v2_sub(st[i + 1].p, st[i].p)) / def->max_poly);
        if (pieces < 1)
            pieces = 1;
        for (int q = 0; q < pieces && (q == 0 || i + 1 < ns); q++) {
            if (peel_array_reserve(rows, cap, nr + 1, sizeof **rows))
                return -1;
            const PeelStation *a = &st[i], *b = &st[i + 1 < ns ? i + 1 : i];
            double t = (double)q / pieces;
            Row *w = &(*rows)[nr++];
            w->p = peel_v2_lerp(a->p, b->p, t);
            w->n = peel_v2_scale(peel_v2_norm(peel_v2_lerp(a->n, b->n, t)), sg);
            w->s = a->s + (b->s - a->s) * t;
            double outer_a = a->outer[side], outer_b = b->outer[side];
            w->wc = a->wc[side] + (b->wc[side] - a->wc[side]) * t;
            w->wa = outer_a + (outer_b - outer_a) * t;
            w->theta = theta * peel_end_fade(c, w->s, total, def->taper);
        }
        if (i + 1 >= ns)
            break;
    }
    /* runs of rows with a strip wide enough to curl, each extended by one
     * row so that the strip tapers into the opening */
    int i = 0;
    while (i < nr) {
        while (i < nr && (*rows)[i].wa - (*rows)[i].wc < def->min_width)
            i++;
        if (i >= nr)
            break;
        int j = i;
        while (j < nr && (*rows)[j].wa - (*rows)[j].wc >= def->min_width)
            j++;
        int a = i > 0 ? i - 1 : i, b = j < nr ? j + 1 : j;
        /* theta also fades towards the ends of the run (over a third of
         * it at most), so a peel rises from the surface and sinks back
         * instead of standing up as a fin where the strip begins */
        double sa = (*rows)[a].s, sb = (*rows)[b - 1].s;
        double taper = fmin(def->taper, (sb - sa) / 3);
        for (int r = a; r < b; r++) {
            double d = fmin((*rows)[r].s - sa, sb - (*rows)[r].s);
            (*rows)[r].theta *= d >= taper ? 1 : fmax(0, d / taper);
        }
        if (b - a >= 2 && emit_strip(m, *rows + a, b - a, def))
            return -1;
        i = j;
    }
    return 0;
}

/* Builds into mesh; with a sink, hands mesh over after every crack and
 * empties it. */
static int build(const PeelSnapshot *snap, const PeelCurlDef *def, PeelMesh *mesh, PeelMeshSink sink,
                 void *ctx, long long *faces, PeelError *err)
{
    memset(mesh, 0, sizeof *mesh);
    *faces = 0;
    Row *rows = NULL;
    int cap = 0, rc = 0, sink_failed = 0;
    for (int i = 0; i < snap->net.n && !rc; i++) {
        const PeelCrack *c = &snap->net.cracks[i];
        if (c->n < 2)
            continue;
        const PeelStations *st = &snap->stations[i];
        int nf0 = mesh->nf;
        for (int side = 0; side < 2 && !rc; side++)
            rc = crack_side(mesh, c, st->st, st->n, side, def, &rows, &cap);
        *faces += mesh->nf - nf0;
        if (!rc && sink && mesh->nv > 0) {
            if (sink(ctx, mesh, err))
                rc = sink_failed = -1;
            mesh->nv = mesh->nf = 0;
        }
    }
    free(rows);
    if (rc && !sink_failed)
        peel_error_set(err, NULL, 0, "out of memory building the curls");
    return rc;
}

int peel_curl_build(const PeelSnapshot *snap, const PeelCurlDef *def, PeelMesh *mesh, PeelError *err)
{
    long long faces;
    int rc = build(snap, def, mesh, NULL, NULL, &faces, err);
    if (rc)
        peel_mesh_free(mesh);
    return rc;
}

int peel_curl_stream(const PeelSnapshot *snap, const PeelCurlDef *def, PeelMeshSink sink, void *ctx,
                     long long *faces, PeelError *err)
{
    PeelMesh chunk;
    int rc = build(snap, def, &chunk, sink, ctx, faces, err);
    peel_mesh_free(&chunk);
    return rc;
}

void peel_mesh_free(PeelMesh *m)
{
    free(m->v);
    free(m->n);
    free(m->uv);
    free(m->f);
    memset(m, 0, sizeof *m);
}
