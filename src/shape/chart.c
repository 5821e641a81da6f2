/* A shape's uv chart: the OBJ reader and the shapes peel makes (the box's
 * and the sphere's cross, an arc of a cylinder), the layout of the uvs as
 * the surface rectangle with each triangle's scale and metric, the seams,
 * point location, and the way back to the object (chart.h). */
#include "shape/chart.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"

/* ---- the OBJ reader ---- */

typedef struct {
    double *d;
    int n, cap, k; /* n items of k doubles */
} Vals;

static int vals_push(Vals *v, const double *x)
{
    if (peel_array_reserve(&v->d, &v->cap, v->n + 1, sizeof *v->d * (size_t)v->k))
        return -1;
    memcpy(&v->d[(size_t)v->n * (size_t)v->k], x, sizeof *x * (size_t)v->k);
    v->n++;
    return 0;
}

typedef struct {
    int v, t, n; /* 0-based; n -1 when the face gives no normal */
} Corner;

typedef struct {
    Corner *c;
    int n, cap;
} Corners;

static int corners_push(Corners *cs, Corner c)
{
    if (peel_array_reserve(&cs->c, &cs->cap, cs->n + 1, sizeof *cs->c))
        return -1;
    cs->c[cs->n++] = c;
    return 0;
}

/* n numbers after the statement; 0, or -1 when they are not there or not
 * finite (a "vt" may have a third, ignored). */
static int read_numbers(const char *s, int n, double *out)
{
    for (int i = 0; i < n; i++) {
        char *end;
        errno = 0;
        out[i] = strtod(s, &end);
        if (end == s || errno == ERANGE || !peel_is_valid(out[i]))
            return -1;
        s = end;
    }
    return 0;
}

/* An index as OBJ writes it (1-based, or negative: from the last one so
 * far) into 0-based; -1 when it is none of those. */
static int obj_index(long i, int count)
{
    if (i > 0 && i <= count)
        return (int)(i - 1);
    if (i < 0 && i >= -(long)count) /* not -i: LONG_MIN has no negative */
        return (int)(count + i);
    return -1;
}

static int corner_cmp(const void *a, const void *b)
{
    const Corner *x = *(const Corner *const *)a, *y = *(const Corner *const *)b;
    if (x->v != y->v)
        return x->v < y->v ? -1 : 1;
    if (x->t != y->t)
        return x->t < y->t ? -1 : 1;
    return (x->n > y->n) - (x->n < y->n);
}

/* The file's corners into one vertex each distinct (v, vt, vn), then the chart. */
static int obj_chart(const char *path, const Vals *vp, const Vals *vt, const Vals *vn, const Corners *cs,
                     PeelChart *out, PeelError *err)
{
    int n = cs->n, rc = -1;
    const Corner **order = malloc(sizeof *order * (size_t)(n ? n : 1));
    int *tri = malloc(sizeof *tri * (size_t)(n ? n : 1));
    double *pos = malloc(sizeof *pos * 3 * (size_t)(n ? n : 1));
    double *uv = malloc(sizeof *uv * 2 * (size_t)(n ? n : 1));
    double *nrm = malloc(sizeof *nrm * 3 * (size_t)(n ? n : 1));
    if (!order || !tri || !pos || !uv || !nrm) {
        peel_error_set(err, path, 0, "out of memory reading the mesh");
        goto done;
    }
    for (int i = 0; i < n; i++)
        order[i] = &cs->c[i];
    qsort(order, (size_t)n, sizeof *order, corner_cmp);
    int nv = 0, all_normals = 1;
    for (int i = 0; i < n; i++) {
        const Corner *c = order[i];
        if (i == 0 || corner_cmp(&order[i - 1], &order[i])) {
            memcpy(&pos[3 * (size_t)nv], &vp->d[3 * (size_t)c->v], sizeof *pos * 3);
            memcpy(&uv[2 * (size_t)nv], &vt->d[2 * (size_t)c->t], sizeof *uv * 2);
            if (c->n >= 0)
                memcpy(&nrm[3 * (size_t)nv], &vn->d[3 * (size_t)c->n], sizeof *nrm * 3);
            else
                all_normals = 0;
            nv++;
        }
        tri[c - cs->c] = nv - 1;
    }
    rc = peel_chart_build(nv, pos, uv, all_normals ? nrm : NULL, n / 3, tri, out, err);
    if (rc) {
        /* the builder's message, on the file */
        PeelError why = *err;
        peel_error_set(err, path, 0, "%s", why.msg);
    }
done:
    free(order);
    free(tri);
    free(pos);
    free(uv);
    free(nrm);
    return rc;
}

int peel_chart_read_obj(const char *path, double metres, PeelChart *out, PeelError *err)
{
    memset(out, 0, sizeof *out);
    FILE *f = fopen(path, "r");
    if (!f) {
        peel_error_set(err, path, 0, "cannot open the mesh: %s", strerror(errno));
        return -1;
    }
    Vals vp = {NULL, 0, 0, 3}, vt = {NULL, 0, 0, 2}, vn = {NULL, 0, 0, 3};
    Corners cs = {NULL, 0, 0};
    char *line = NULL;
    size_t cap = 0;
    int lineno = 0, rc = 0, faces = 0;
    ssize_t len;
    while (!rc && (len = getline(&line, &cap, f)) >= 0) {
        lineno++;
        char *s = line;
        while (*s == ' ' || *s == '\t')
            s++;
        if (!strncmp(s, "v ", 2) || !strncmp(s, "v\t", 2) || !strncmp(s, "vn ", 3) || !strncmp(s, "vt ", 3)) {
            Vals *v = s[1] == 'n' ? &vn : (s[1] == 't' ? &vt : &vp);
            double x[3];
            if (read_numbers(s + (s[1] == ' ' || s[1] == '\t' ? 1 : 2), v->k, x)) {
                peel_error_set(err, path, lineno, "'%.2s' needs %d finite numbers", s, v->k);
                rc = -1;
            } else if (vals_push(v, x)) {
                peel_error_set(err, path, lineno, "out of memory reading the mesh");
                rc = -1;
            }
        } else if (!strncmp(s, "f ", 2) || !strncmp(s, "f\t", 2)) {
            /* a polygon: its corners, fanned from the first */
            Corner poly[3];
            int k = 0;
            char *p = s + 1;
            for (;;) {
                while (*p == ' ' || *p == '\t')
                    p++;
                if (!*p || *p == '\n' || *p == '\r' || *p == '#')
                    break;
                char *end;
                long iv = strtol(p, &end, 10), it = 0, in = 0;
                int has_t = 0, has_n = 0;
                if (end != p && *end == '/') {
                    p = end + 1;
                    if (*p != '/') {
                        it = strtol(p, &end, 10);
                        has_t = end != p;
                    } else
                        end = p;
                    if (*end == '/') {
                        p = end + 1;
                        in = strtol(p, &end, 10);
                        has_n = end != p;
                    }
                }
                if (end == p || (*end && *end != ' ' && *end != '\t' && *end != '\n' && *end != '\r')) {
                    peel_error_set(err, path, lineno, "a face corner must be v/vt or v/vt/vn");
                    rc = -1;
                    break;
                }
                p = end;
                if (!has_t) {
                    peel_error_set(err, path, lineno, "a face without uvs (v/vt): the mesh shape lays its paint out by the uvs");
                    rc = -1;
                    break;
                }
                Corner c = {obj_index(iv, vp.n), obj_index(it, vt.n), has_n ? obj_index(in, vn.n) : -1};
                if (c.v < 0 || c.t < 0 || (has_n && c.n < 0)) {
                    peel_error_set(err, path, lineno, "a face refers to a %s not given before it",
                                   c.v < 0 ? "vertex" : (c.t < 0 ? "uv" : "normal"));
                    rc = -1;
                    break;
                }
                if (k < 3)
                    poly[k] = c;
                else {
                    poly[1] = poly[2];
                    poly[2] = c;
                }
                if (++k >= 3) {
                    for (int q = 0; q < 3 && !rc; q++)
                        if (corners_push(&cs, poly[q])) {
                            peel_error_set(err, path, lineno, "out of memory reading the mesh");
                            rc = -1;
                        }
                    faces++;
                }
            }
            if (!rc && k < 3) {
                peel_error_set(err, path, lineno, "a face needs at least three corners");
                rc = -1;
            }
        }
        /* o, g, s, usemtl, mtllib, comments: nothing to do */
    }
    free(line);
    if (!rc && ferror(f)) {
        peel_error_set(err, path, 0, "cannot read the mesh");
        rc = -1;
    }
    fclose(f);
    if (!rc && faces == 0) {
        peel_error_set(err, path, 0, "the mesh has no faces");
        rc = -1;
    }
    for (int i = 0; !rc && i < 3 * vp.n; i++)
        vp.d[i] *= metres;
    if (!rc)
        rc = obj_chart(path, &vp, &vt, &vn, &cs, out, err);
    free(vp.d);
    free(vt.d);
    free(vn.d);
    free(cs.c);
    return rc;
}

/* ---- the chart ---- */

/* A triangle's derivatives of position along surface u and v. Returns the
 * signed uv area (surface units), 0 for a degenerate one. */
static double tri_jacobian(const PeelChart *c, int t, double du[3], double dv[3])
{
    const int *v = &c->tri[3 * (size_t)t];
    const double *a = &c->uv[2 * (size_t)v[0]], *b = &c->uv[2 * (size_t)v[1]], *d = &c->uv[2 * (size_t)v[2]];
    double u1 = b[0] - a[0], v1 = b[1] - a[1], u2 = d[0] - a[0], v2 = d[1] - a[1];
    double det = u1 * v2 - u2 * v1;
    double e1[3], e2[3];
    peel_v3_sub(&c->pos[3 * (size_t)v[1]], &c->pos[3 * (size_t)v[0]], e1);
    peel_v3_sub(&c->pos[3 * (size_t)v[2]], &c->pos[3 * (size_t)v[0]], e2);
    if (fabs(det) < 1e-300) {
        du[0] = du[1] = du[2] = dv[0] = dv[1] = dv[2] = 0;
        return 0;
    }
    for (int k = 0; k < 3; k++) {
        du[k] = (v2 * e1[k] - v1 * e2[k]) / det;
        dv[k] = (u1 * e2[k] - u2 * e1[k]) / det;
    }
    return 0.5 * det;
}

/* An index sorted by a key: the vertices at an edge of the chart's box by
 * their v, the boundary edges by their middle's x on the object. */
typedef struct {
    double key;
    int i;
} Keyed;

static int by_key(const void *a, const void *b)
{
    double x = ((const Keyed *)a)->key, y = ((const Keyed *)b)->key;
    return (x > y) - (x < y);
}

/* The bucket of x along an axis of n buckets of size b: -1 before it, n
 * past it (compared as doubles: x may be anything finite). */
static int bucket_of(double x, double b, int n)
{
    double i = floor(x / b);
    return !(i >= 0) ? -1 : (i >= n ? n : (int)i);
}

static int chart_oom(PeelChart *c, PeelError *err)
{
    peel_chart_free(c);
    peel_error_set(err, NULL, 0, "out of memory for the mesh");
    return -1;
}

/* A triangle edge, its vertices in order (lo, hi) for sorting. */
typedef struct {
    int lo, hi, t, k;  /* triangle t's edge k: vertices k, k + 1 */
} TriEdge;

static int by_vertices(const void *a, const void *b)
{
    const TriEdge *x = a, *y = b;
    if (x->lo != y->lo)
        return x->lo < y->lo ? -1 : 1;
    return (x->hi > y->hi) - (x->hi < y->hi);
}

static int same_point(const PeelChart *c, int i, int j, double eps)
{
    double d[3];
    peel_v3_sub(&c->pos[3 * (size_t)i], &c->pos[3 * (size_t)j], d);
    return sqrt(peel_v3_dot(d, d)) <= eps;
}

/* Whether the chart itself joins vertices i and j (the same place on it,
 * or across its closing seam). */
static int chart_joins(const PeelChart *c, int i, int j)
{
    double du = c->uv[2 * (size_t)i] - c->uv[2 * (size_t)j], dv = c->uv[2 * (size_t)i + 1] - c->uv[2 * (size_t)j + 1];
    double tiny = 1e-6 * fmax(c->width, c->height);
    return fabs(dv) <= tiny && (fabs(du) <= tiny || (c->wrap && fabs(fabs(du) - c->width) <= tiny));
}

/* The seams: the edges of one triangle only (the chart's boundary) whose
 * two ends are, on the object, the ends of another such edge; but not the
 * twins across a chart's closing seam (u wraps there already). Returns 0,
 * or -1 when out of memory. */
static int find_seams(PeelChart *c, double eps)
{
    int ne = 3 * c->nt, rc = -1;
    TriEdge *e = malloc(sizeof *e * (size_t)ne);
    Keyed *key = NULL;
    int *bound = NULL;
    if (!e)
        return -1;
    for (int t = 0; t < c->nt; t++)
        for (int k = 0; k < 3; k++) {
            int a = c->tri[3 * t + k], b = c->tri[3 * t + (k + 1) % 3];
            e[3 * t + k] = (TriEdge){a < b ? a : b, a < b ? b : a, t, k};
        }
    qsort(e, (size_t)ne, sizeof *e, by_vertices);
    int nb = 0;
    if (!(bound = malloc(sizeof *bound * (size_t)(ne ? ne : 1))))
        goto done;
    for (int i = 0; i < ne; i++) {
        int shared = (i > 0 && !by_vertices(&e[i - 1], &e[i])) || (i + 1 < ne && !by_vertices(&e[i], &e[i + 1]));
        if (!shared)
            bound[nb++] = i;
    }
    if (!(c->seam = malloc(sizeof *c->seam * 3 * (size_t)(nb ? nb : 1))) ||
        !(c->seam_to = malloc(sizeof *c->seam_to * 2 * (size_t)(nb ? nb : 1))) ||
        !(key = malloc(sizeof *key * (size_t)(nb ? nb : 1))))
        goto done;
    for (int i = 0; i < nb; i++) {
        const TriEdge *x = &e[bound[i]];
        const int *v = &c->tri[3 * (size_t)x->t];
        c->seam[3 * i] = v[x->k], c->seam[3 * i + 1] = v[(x->k + 1) % 3], c->seam[3 * i + 2] = v[(x->k + 2) % 3];
        c->seam_to[2 * i] = -1, c->seam_to[2 * i + 1] = 0;
        key[i] = (Keyed){0.5 * (c->pos[3 * (size_t)c->seam[3 * i]] + c->pos[3 * (size_t)c->seam[3 * i + 1]]), i};
    }
    qsort(key, (size_t)nb, sizeof *key, by_key);
    for (int i = 0; i < nb; i++) {
        int s = key[i].i, a = c->seam[3 * s], b = c->seam[3 * s + 1];
        for (int j = i + 1; j < nb && key[j].key - key[i].key <= eps && c->seam_to[2 * s] < 0; j++) {
            int o = key[j].i, p = c->seam[3 * o], q = c->seam[3 * o + 1];
            int back = same_point(c, a, q, eps) && same_point(c, b, p, eps);
            int same = !back && same_point(c, a, p, eps) && same_point(c, b, q, eps);
            if (!back && !same)
                continue;
            /* the same edge again across the closing seam (u wraps there),
             * or at the same place on the chart (two faces' vertices of
             * their own along an edge the chart joins): no seam */
            if (chart_joins(c, a, back ? q : p) && chart_joins(c, b, back ? p : q))
                continue;
            c->seam_to[2 * s] = o, c->seam_to[2 * s + 1] = same;
            c->seam_to[2 * o] = s, c->seam_to[2 * o + 1] = same;
        }
    }
    /* only the edges with a partner are seams */
    int n = 0;
    int *renum = key ? (int *)key : NULL; /* reuse: the old index's new one */
    for (int i = 0; i < nb; i++)
        renum[i] = c->seam_to[2 * i] >= 0 ? n++ : -1;
    for (int i = 0; i < nb; i++) {
        int r = renum[i];
        if (r < 0)
            continue;
        memmove(&c->seam[3 * r], &c->seam[3 * i], sizeof *c->seam * 3);
        c->seam_to[2 * r] = renum[c->seam_to[2 * i]];
        c->seam_to[2 * r + 1] = c->seam_to[2 * i + 1];
    }
    c->n_seams = n;
    rc = 0;
done:
    free(e);
    free(key);
    free(bound);
    return rc;
}

int peel_chart_build(int nv, const double *pos, const double *uv, const double *nrm, int nt, const int *tri,
                     PeelChart *out, PeelError *err)
{
    PeelChart *c = out;
    memset(c, 0, sizeof *c);
    if (nv < 3 || nt < 1) {
        peel_error_set(err, NULL, 0, "the mesh has no triangles");
        return -1;
    }
    c->nv = nv, c->nt = nt;
    c->pos = malloc(sizeof *c->pos * 3 * (size_t)nv);
    c->nrm = calloc((size_t)nv * 3, sizeof *c->nrm);
    c->uv = malloc(sizeof *c->uv * 2 * (size_t)nv);
    c->vscale = calloc((size_t)nv, sizeof *c->vscale);
    c->tri = malloc(sizeof *c->tri * 3 * (size_t)nt);
    c->tscale = malloc(sizeof *c->tscale * (size_t)nt);
    c->tmetric = malloc(sizeof *c->tmetric * 3 * (size_t)nt);
    double *vw = calloc((size_t)nv, sizeof *vw);
    if (!c->pos || !c->nrm || !c->uv || !c->vscale || !c->tri || !c->tscale || !c->tmetric || !vw) {
        free(vw);
        return chart_oom(c, err);
    }
    memcpy(c->pos, pos, sizeof *c->pos * 3 * (size_t)nv);
    memcpy(c->tri, tri, sizeof *c->tri * 3 * (size_t)nt);
    /* the uv box, and the one factor that gives the chart the object's area */
    double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
    for (int i = 0; i < nv; i++) {
        umin = fmin(umin, uv[2 * i]), umax = fmax(umax, uv[2 * i]);
        vmin = fmin(vmin, uv[2 * i + 1]), vmax = fmax(vmax, uv[2 * i + 1]);
    }
    double a3 = 0, auv = 0;
    for (int t = 0; t < nt; t++) {
        const int *v = &tri[3 * t];
        double e1[3], e2[3], fn[3];
        peel_v3_sub(&pos[3 * v[1]], &pos[3 * v[0]], e1);
        peel_v3_sub(&pos[3 * v[2]], &pos[3 * v[0]], e2);
        peel_v3_cross(e1, e2, fn);
        a3 += 0.5 * sqrt(peel_v3_dot(fn, fn));
        auv += 0.5 * fabs((uv[2 * v[1]] - uv[2 * v[0]]) * (uv[2 * v[2] + 1] - uv[2 * v[0] + 1]) -
                          (uv[2 * v[2]] - uv[2 * v[0]]) * (uv[2 * v[1] + 1] - uv[2 * v[0] + 1]));
        if (!nrm) /* face normals, counter-clockwise outwards, area-weighted */
            for (int q = 0; q < 3; q++)
                for (int k = 0; k < 3; k++)
                    c->nrm[3 * (size_t)v[q] + k] += fn[k];
    }
    if (!(a3 > 0) || !(auv > 0) || !(umax > umin) || !(vmax > vmin)) {
        free(vw);
        peel_chart_free(c);
        peel_error_set(err, NULL, 0, "the mesh has no area %s", a3 > 0 ? "in its uvs (every uv the same, or on a line)" : "");
        return -1;
    }
    c->area = a3;
    c->uv_factor = sqrt(a3 / auv);
    c->umin = umin, c->vmin = vmin;
    c->width = c->uv_factor * (umax - umin);
    c->height = c->uv_factor * (vmax - vmin);
    for (int i = 0; i < nv; i++) {
        c->uv[2 * i] = c->uv_factor * (uv[2 * i] - umin);
        c->uv[2 * i + 1] = c->uv_factor * (uv[2 * i + 1] - vmin);
        if (nrm)
            memcpy(&c->nrm[3 * (size_t)i], &nrm[3 * i], sizeof *nrm * 3);
        if (!(peel_v3_norm(&c->nrm[3 * (size_t)i]) > 0))
            c->nrm[3 * (size_t)i + 2] = -1; /* an isolated or degenerate vertex: the plane's */
    }
    /* per triangle: the scale, which way round its uvs run, how far from
     * the same both ways */
    double mirrored = 0, straight = 0, aniso = 0;
    c->stretch_max = 1;
    c->scale_min = 1e300, c->scale_max = 0;
    for (int t = 0; t < nt; t++) {
        double du[3], dv[3];
        double a = tri_jacobian(c, t, du, dv);
        const int *v = &tri[3 * t];
        double e1[3], e2[3], fn[3];
        peel_v3_sub(&pos[3 * v[1]], &pos[3 * v[0]], e1);
        peel_v3_sub(&pos[3 * v[2]], &pos[3 * v[0]], e2);
        peel_v3_cross(e1, e2, fn);
        double area = 0.5 * sqrt(peel_v3_dot(fn, fn));
        c->tscale[t] = fabs(a) > 0 ? sqrt(area / fabs(a)) : 1;
        if (fabs(a) > 0) {
            c->scale_min = fmin(c->scale_min, c->tscale[t]);
            c->scale_max = fmax(c->scale_max, c->tscale[t]);
        }
        for (int q = 0; q < 3; q++) {
            c->vscale[v[q]] += c->tscale[t] * area;
            vw[v[q]] += area;
        }
        /* the plane's frame has e_u x e_v into the paint; the other way
         * round is a mirror image */
        double n[3] = {0, 0, 0}, uxv[3];
        for (int q = 0; q < 3; q++)
            for (int k = 0; k < 3; k++)
                n[k] += c->nrm[3 * (size_t)v[q] + k];
        peel_v3_cross(du, dv, uxv);
        if (peel_v3_dot(uxv, n) > 0)
            mirrored += area;
        else
            straight += area;
        /* the singular values of [du dv]: their ratio */
        double E = peel_v3_dot(du, du), F = peel_v3_dot(du, dv), G = peel_v3_dot(dv, dv);
        double disc = sqrt(fmax(0, (E - G) * (E - G) + 4 * F * F));
        double s1 = 0.5 * (E + G + disc), s2 = 0.5 * (E + G - disc);
        if (s2 <= 0 || s1 > PEEL_STRETCHED * PEEL_STRETCHED * s2)
            aniso += area;
        double det = E * G - F * F, *m = &c->tmetric[3 * (size_t)t];
        if (det > 0 && s2 > 0) {
            double k = 1 / sqrt(det);
            m[0] = E * k, m[1] = F * k, m[2] = G * k;
            c->stretch_max = fmax(c->stretch_max, sqrt(s1 / s2));
        } else
            m[0] = 1, m[1] = 0, m[2] = 1;
    }
    c->mirrored = mirrored > straight;
    c->anisotropic = aniso / a3;
    if (!(c->scale_max > 0))
        c->scale_min = c->scale_max = 1;
    for (int i = 0; i < nv; i++)
        c->vscale[i] = vw[i] > 0 ? c->vscale[i] / vw[i] : 1;
    free(vw);
    /* the buckets: about two triangles each */
    int nb = nt / 2 > 1 ? nt / 2 : 1;
    c->gx = (int)fmin(4096, fmax(1, floor(sqrt(nb * c->width / c->height) + 0.5)));
    c->gy = (int)fmin(4096, fmax(1, floor(nb / (double)c->gx + 0.5)));
    c->gw = c->width / c->gx, c->gh = c->height / c->gy;
    size_t ng = (size_t)c->gx * (size_t)c->gy;
    if (!(c->bucket = calloc(ng + 1, sizeof *c->bucket)))
        return chart_oom(c, err);
    for (int pass = 0; pass < 2; pass++) {
        for (int t = 0; t < nt; t++) {
            const int *v = &c->tri[3 * (size_t)t];
            double du[3], dv[3];
            if (tri_jacobian(c, t, du, dv) == 0)
                continue; /* nothing of the surface is in it */
            double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
            for (int q = 0; q < 3; q++) {
                x0 = fmin(x0, c->uv[2 * (size_t)v[q]]), x1 = fmax(x1, c->uv[2 * (size_t)v[q]]);
                y0 = fmin(y0, c->uv[2 * (size_t)v[q] + 1]), y1 = fmax(y1, c->uv[2 * (size_t)v[q] + 1]);
            }
            int i0 = bucket_of(x0, c->gw, c->gx), i1 = bucket_of(x1, c->gw, c->gx);
            int j0 = bucket_of(y0, c->gh, c->gy), j1 = bucket_of(y1, c->gh, c->gy);
            i0 = i0 < 0 ? 0 : i0, j0 = j0 < 0 ? 0 : j0;
            i1 = i1 >= c->gx ? c->gx - 1 : i1, j1 = j1 >= c->gy ? c->gy - 1 : j1;
            for (int j = j0; j <= j1; j++)
                for (int i = i0; i <= i1; i++) {
                    size_t b = (size_t)j * (size_t)c->gx + (size_t)i;
                    if (pass == 0)
                        c->bucket[b + 1]++;
                    else
                        c->bucket_tri[c->bucket[b]++] = t;
                }
        }
        if (pass == 0) {
            for (size_t b = 0; b < ng; b++)
                c->bucket[b + 1] += c->bucket[b];
            if (!(c->bucket_tri = malloc(sizeof *c->bucket_tri * (size_t)(c->bucket[ng] ? c->bucket[ng] : 1))))
                return chart_oom(c, err);
        } else {
            /* the fill moved each start to the next one's: back by one */
            memmove(c->bucket + 1, c->bucket, sizeof *c->bucket * ng);
            c->bucket[0] = 0;
        }
    }
    /* closing round in u: every vertex at the left edge of the box has a
     * twin at the right edge (at the same place on the object, the same v)
     * or nothing of the chart across the edge from it, and the other way
     * round; and some have twins (a lathe's seam; a crate's four sides in
     * a row, its top and bottom beside one of them). The edges' vertices
     * sorted by v, so that a twin is looked for among a few. */
    Keyed *edge = malloc(sizeof *edge * (size_t)nv);
    if (!edge)
        return chart_oom(c, err);
    double eps = 1e-6 * fmax(c->width, c->height), eps_pos = 1e-6 * sqrt(a3), b[3];
    int ne = 0, twins = 0, lone = 0;
    for (int i = 0; i < nv; i++)
        if (c->uv[2 * i] <= eps || c->uv[2 * i] >= c->width - eps)
            edge[ne++] = (Keyed){c->uv[2 * i + 1], i};
    qsort(edge, (size_t)ne, sizeof *edge, by_key);
    for (int k = 0; k < ne && !lone; k++) {
        int i = edge[k].i, left = c->uv[2 * i] <= eps, twin = 0;
        double other = left ? c->width : 0, vi = edge[k].key;
        /* the run of edge vertices within eps of v, either side of k */
        for (int dir = -1; dir <= 1 && !twin; dir += 2)
            for (int q = k + dir; q >= 0 && q < ne && fabs(edge[q].key - vi) <= eps && !twin; q += dir) {
                int j = edge[q].i;
                double d[3];
                peel_v3_sub(&c->pos[3 * (size_t)i], &c->pos[3 * (size_t)j], d);
                twin = fabs(c->uv[2 * j] - other) <= eps && sqrt(peel_v3_dot(d, d)) <= eps_pos;
            }
        if (twin)
            twins++;
        else if (peel_chart_locate(c, left ? c->width - 2 * eps : 2 * eps, vi, 1, b) >= 0)
            lone++;
    }
    free(edge);
    c->wrap = twins >= 4 && !lone;
    if (find_seams(c, eps_pos))
        return chart_oom(c, err);
    return 0;
}

/* ---- a sphere's band: the mesh cut by two planes ---- */

/* A mesh as flat arrays, grown a vertex and a triangle at a time (the
 * shapes peel makes: the box's and the sphere's cross, an arc of a
 * cylinder, a band of the sphere). oom: an allocation failed on the way. */
typedef struct {
    double *pos, *uv, *nrm;
    int *tri;
    int nv, nt, cap_pos, cap_uv, cap_nrm, cap_tri, oom;
} Flat;

static int flat_vertex(Flat *f, const double *pos, const double *uv, const double *nrm)
{
    if (peel_array_reserve(&f->pos, &f->cap_pos, f->nv + 1, 3 * sizeof *f->pos) ||
        peel_array_reserve(&f->uv, &f->cap_uv, f->nv + 1, 2 * sizeof *f->uv) ||
        peel_array_reserve(&f->nrm, &f->cap_nrm, f->nv + 1, 3 * sizeof *f->nrm))
        return f->oom = 1, -1;
    memcpy(&f->pos[3 * (size_t)f->nv], pos, sizeof *pos * 3);
    memcpy(&f->uv[2 * (size_t)f->nv], uv, sizeof *uv * 2);
    memcpy(&f->nrm[3 * (size_t)f->nv], nrm, sizeof *nrm * 3);
    return f->nv++;
}

static int flat_triangle(Flat *f, int a, int b, int c)
{
    if (peel_array_reserve(&f->tri, &f->cap_tri, f->nt + 1, 3 * sizeof *f->tri))
        return f->oom = 1, -1;
    f->tri[3 * f->nt] = a, f->tri[3 * f->nt + 1] = b, f->tri[3 * f->nt + 2] = c;
    f->nt++;
    return 0;
}

static void flat_free(Flat *f)
{
    free(f->pos);
    free(f->uv);
    free(f->nrm);
    free(f->tri);
    memset(f, 0, sizeof *f);
}

/* The chart of a mesh made here; the mesh is freed either way. */
static int flat_chart(Flat *f, PeelChart *out, PeelError *err)
{
    int rc = -1;
    if (f->oom)
        peel_error_set(err, NULL, 0, "out of memory for the shape's mesh");
    else
        rc = peel_chart_build(f->nv, f->pos, f->uv, f->nrm, f->nt, f->tri, out, err);
    flat_free(f);
    return rc;
}

/* A polygon corner while clipping: a vertex of the sphere's mesh (>= 0),
 * or a point on an edge of two at height y = c (the edge and the plane
 * name it, so the triangles either side share it). */
typedef struct {
    int v;           /* the mesh's vertex, or -1 */
    int a, b, plane; /* else: on the edge a-b (a < b), plane 0 the low one */
} Corner2;

typedef struct {
    int a, b, plane, v;
} Cut;

/* The vertex of corner k in out: the mesh's own (renumbered), or the point
 * where the edge meets y = c on the sphere, made once. */
static int corner_vertex(Flat *out, int *renum, Cut **cuts, int *ncut, int *capcut, const double *pos, const double *uv,
                         const double *nrm, double radius, const double cy[2], Corner2 k)
{
    if (k.v >= 0) {
        if (renum[k.v] < 0)
            renum[k.v] = flat_vertex(out, &pos[3 * (size_t)k.v], &uv[2 * (size_t)k.v], &nrm[3 * (size_t)k.v]);
        return renum[k.v];
    }
    for (int i = 0; i < *ncut; i++)
        if ((*cuts)[i].a == k.a && (*cuts)[i].b == k.b && (*cuts)[i].plane == k.plane)
            return (*cuts)[i].v;
    const double *pa = &pos[3 * (size_t)k.a], *pb = &pos[3 * (size_t)k.b];
    double c = cy[k.plane], t = (c - pa[1]) / (pb[1] - pa[1]), p[3], u[2], n[3];
    for (int q = 0; q < 3; q++)
        p[q] = pa[q] + t * (pb[q] - pa[q]);
    for (int q = 0; q < 2; q++)
        u[q] = uv[2 * (size_t)k.a + q] + t * (uv[2 * (size_t)k.b + q] - uv[2 * (size_t)k.a + q]);
    /* on the sphere, on the circle of that latitude */
    double xz = sqrt(p[0] * p[0] + p[2] * p[2]), r = sqrt(fmax(0, radius * radius - c * c));
    if (xz > 0)
        p[0] *= r / xz, p[2] *= r / xz;
    p[1] = c;
    for (int q = 0; q < 3; q++)
        n[q] = p[q] / radius;
    int v = flat_vertex(out, p, u, n);
    if (v < 0 || peel_array_reserve(cuts, capcut, *ncut + 1, sizeof **cuts))
        return -1;
    (*cuts)[(*ncut)++] = (Cut){k.a, k.b, k.plane, v};
    return v;
}

/* The sphere's mesh cut to the band of latitudes lo ... hi (degrees): each
 * triangle clipped by the planes y = R sin lo and y = R sin hi, the new
 * corners put on the sphere at those heights. */
static int clip_band(const Flat *in, double radius, double lo, double hi, Flat *out)
{
    double cy[2] = {radius * sin(lo * M_PI / 180), radius * sin(hi * M_PI / 180)};
    int *renum = malloc(sizeof *renum * (size_t)in->nv);
    Cut *cuts = NULL;
    int ncut = 0, capcut = 0, rc = -1;
    if (!renum)
        return -1;
    for (int i = 0; i < in->nv; i++)
        renum[i] = -1;
    for (int t = 0; t < in->nt; t++) {
        Corner2 poly[8], next[8];
        int n = 3;
        for (int k = 0; k < 3; k++)
            poly[k] = (Corner2){in->tri[3 * t + k], 0, 0, 0};
        for (int plane = 0; plane < 2 && n > 0; plane++) {
            /* keep y >= cy[0], then y <= cy[1]; a corner on an edge is
             * inside (it lies on the plane already cut) */
            int m = 0;
            for (int k = 0; k < n; k++) {
                Corner2 A = poly[k], B = poly[(k + 1) % n];
                double ya = A.v >= 0 ? in->pos[3 * (size_t)A.v + 1] : cy[A.plane];
                double yb = B.v >= 0 ? in->pos[3 * (size_t)B.v + 1] : cy[B.plane];
                int ia = plane ? ya <= cy[1] : ya >= cy[0], ib = plane ? yb <= cy[1] : yb >= cy[0];
                if (ia)
                    next[m++] = A;
                if (ia != ib && A.v >= 0 && B.v >= 0)
                    next[m++] = (Corner2){-1, A.v < B.v ? A.v : B.v, A.v < B.v ? B.v : A.v, plane};
            }
            memcpy(poly, next, sizeof next[0] * (size_t)m);
            n = m;
        }
        if (n < 3)
            continue;
        int v0 = corner_vertex(out, renum, &cuts, &ncut, &capcut, in->pos, in->uv, in->nrm, radius, cy, poly[0]);
        for (int k = 1; k + 1 < n; k++) {
            int v1 = corner_vertex(out, renum, &cuts, &ncut, &capcut, in->pos, in->uv, in->nrm, radius, cy, poly[k]);
            int v2 = corner_vertex(out, renum, &cuts, &ncut, &capcut, in->pos, in->uv, in->nrm, radius, cy, poly[k + 1]);
            if (v0 < 0 || v1 < 0 || v2 < 0 || flat_triangle(out, v0, v1, v2))
                goto done;
        }
    }
    rc = 0;
done:
    free(renum);
    free(cuts);
    return rc;
}

/* ---- the box and the sphere: a cube's faces as a cross ---- */

/* Face k of the cube [0,1]^3 at (s, t) in [0,1]^2: the point, the outward
 * normal, and where the face lies in the cross (its corner and which of
 * the box's sizes are its width and height). The sides in a row, front
 * (facing -z) first, u running round them as on a cylinder; the top above
 * the front, the bottom below it; every face's uvs the plane's way round. */
typedef struct {
    double o[3], es[3], et[3], n[3];
    int w, h;        /* the box's sizes (0 x, 1 y, 2 z) across and up the face */
    int col, row;    /* the cross's cells: the column's width adds the sizes before it */
} NetFace;

static const NetFace net_faces[6] = {
    {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}, 0, 1, 0, 1},  /* front */
    {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}, 2, 1, 1, 1},   /* right */
    {{1, 0, 1}, {-1, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0, 1, 2, 1},  /* back */
    {{0, 0, 1}, {0, 0, -1}, {0, 1, 0}, {-1, 0, 0}, 2, 1, 3, 1}, /* left */
    {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}, 0, 2, 0, 2},   /* top */
    {{0, 0, 1}, {1, 0, 0}, {0, 0, -1}, {0, -1, 0}, 0, 2, 0, 0}, /* bottom */
};

/* The cross of faces n x n quads each; size the box's (the sphere's cube
 * is 1 x 1 x 1, each face's uvs a quarter round, its points pushed out
 * to the sphere by equal angles). */
static int chart_net(const double size[3], int n, double radius, double lat_lo, double lat_hi, PeelChart *out,
                     PeelError *err)
{
    Flat m = {0};
    int per = (n + 1) * (n + 1);
    /* the face sizes in the chart: a sphere's faces are quarter rounds */
    double fs[3];
    for (int k = 0; k < 3; k++)
        fs[k] = radius > 0 ? M_PI / 2 * radius : size[k];
    double col_u[4] = {0, fs[0], fs[0] + fs[2], 2 * fs[0] + fs[2]}, row_v[3] = {0, fs[2], fs[2] + fs[1]};
    for (int f = 0; f < 6; f++) {
        const NetFace *F = &net_faces[f];
        for (int j = 0; j <= n; j++)
            for (int i = 0; i <= n; i++) {
                double a = (double)i / n, b = (double)j / n, pos[3], nrm[3];
                double uv[2] = {col_u[F->col] + a * fs[F->w], row_v[F->row] + b * fs[F->h]};
                if (radius > 0) /* equal angles across the face */
                    a = 0.5 + 0.5 * tan((a - 0.5) * M_PI / 2), b = 0.5 + 0.5 * tan((b - 0.5) * M_PI / 2);
                double p[3];
                for (int k = 0; k < 3; k++)
                    p[k] = F->o[k] + a * F->es[k] + b * F->et[k];
                if (radius > 0) {
                    double d[3] = {p[0] - 0.5, p[1] - 0.5, p[2] - 0.5};
                    peel_v3_norm(d);
                    for (int k = 0; k < 3; k++)
                        pos[k] = radius * d[k], nrm[k] = d[k];
                } else
                    for (int k = 0; k < 3; k++)
                        pos[k] = p[k] * size[k], nrm[k] = F->n[k];
                flat_vertex(&m, pos, uv, nrm);
            }
        for (int j = 0; j < n; j++)
            for (int i = 0; i < n; i++) {
                int a = f * per + j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
                flat_triangle(&m, a, b, d);
                flat_triangle(&m, a, d, c);
            }
    }
    if (radius > 0 && (lat_lo > -90 || lat_hi < 90) && !m.oom) {
        /* a band of latitudes: the mesh cut to it */
        Flat band = {0};
        if (clip_band(&m, radius, lat_lo, lat_hi, &band))
            band.oom = 1;
        flat_free(&m);
        return flat_chart(&band, out, err);
    }
    return flat_chart(&m, out, err);
}

int peel_chart_arc(double radius, double height, double a0, double a1, PeelChart *out, PeelError *err)
{
    /* a quad every 3.75 degrees round (the sphere's), one up: the uvs are
     * the unrolled arc's, so the chart is the object's to the facets */
    Flat m = {0};
    int na = (int)ceil((a1 - a0) / 3.75);
    for (int i = 0; i <= na; i++)
        for (int j = 0; j < 2; j++) {
            double a = (a0 + (a1 - a0) * i / na) * M_PI / 180;
            /* as the cylinder's frame: u = 0 faces -z and runs towards +x */
            double n[3] = {sin(a), 0, -cos(a)}, p[3] = {radius * n[0], j * height, radius * n[2]};
            double uv[2] = {radius * (a - a0 * M_PI / 180), j * height};
            flat_vertex(&m, p, uv, n);
        }
    for (int i = 0; i < na; i++) {
        int a = 2 * i, b = a + 2, c = a + 1, d = a + 3;
        flat_triangle(&m, a, b, d);
        flat_triangle(&m, a, d, c);
    }
    return flat_chart(&m, out, err);
}

int peel_chart_box(const double size[3], PeelChart *out, PeelError *err)
{
    return chart_net(size, 1, 0, -90, 90, out, err);
}

int peel_chart_sphere(double radius, int n, double lat_lo, double lat_hi, PeelChart *out, PeelError *err)
{
    return chart_net((double[3]){1, 1, 1}, n, radius, lat_lo, lat_hi, out, err);
}

void peel_chart_free(PeelChart *c)
{
    free(c->pos);
    free(c->nrm);
    free(c->uv);
    free(c->vscale);
    free(c->tri);
    free(c->tscale);
    free(c->tmetric);
    free(c->bucket);
    free(c->bucket_tri);
    free(c->seam);
    free(c->seam_to);
    memset(c, 0, sizeof *c);
}

/* Barycentric weights of (u, v) in triangle t. */
static void bary_of(const PeelChart *c, int t, double u, double v, double b[3])
{
    const int *i = &c->tri[3 * (size_t)t];
    const double *p0 = &c->uv[2 * (size_t)i[0]], *p1 = &c->uv[2 * (size_t)i[1]], *p2 = &c->uv[2 * (size_t)i[2]];
    double det = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (p1[1] - p0[1]);
    b[1] = ((u - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (v - p0[1])) / det;
    b[2] = ((p1[0] - p0[0]) * (v - p0[1]) - (u - p0[0]) * (p1[1] - p0[1])) / det;
    b[0] = 1 - b[1] - b[2];
}

/* How far outside triangle t the weights put a point: 0 inside. */
static double outside_by(const double b[3]) { return fmax(0, -fmin(b[0], fmin(b[1], b[2]))); }

/* The distance on the chart from (u, v) to triangle t: 0 inside. */
static double tri_distance(const PeelChart *c, int t, double u, double v, const double b[3])
{
    if (outside_by(b) <= 1e-12)
        return 0;
    const int *i = &c->tri[3 * (size_t)t];
    double best = 1e300;
    for (int k = 0; k < 3; k++) {
        const double *p = &c->uv[2 * (size_t)i[k]], *q = &c->uv[2 * (size_t)i[(k + 1) % 3]];
        best = fmin(best, peel_seg_dist(peel_v2(u, v), peel_v2(p[0], p[1]), peel_v2(q[0], q[1]), NULL));
    }
    return best;
}

/* Triangle t as a candidate for (u, v): the image of the point nearest it
 * round a closing chart, its weights there, and how far off it is. */
static double candidate(const PeelChart *c, int t, double u, double v, double b[3])
{
    double best = 1e300, bb[3];
    for (int k = c->wrap ? -1 : 0; k <= (c->wrap ? 1 : 0); k++) {
        bary_of(c, t, u + k * c->width, v, bb);
        double d = tri_distance(c, t, u + k * c->width, v, bb);
        if (d < best)
            best = d, memcpy(b, bb, sizeof bb);
    }
    return best;
}

int peel_chart_locate(const PeelChart *c, double u, double v, int inside, double bary[3])
{
    if (c->wrap && (u < 0 || u >= c->width))
        u -= c->width * floor(u / c->width);
    int bi = bucket_of(u, c->gw, c->gx), bj = bucket_of(v, c->gh, c->gy);
    int best = -1;
    double best_d = 1e300, b[3];
    /* the point's bucket, then rings round it (for a point off the chart) */
    for (int ring = 0; ring <= (inside ? 0 : 2) && best_d > 0; ring++) {
        for (int j = bj - ring; j <= bj + ring; j++)
            for (int i = bi - ring; i <= bi + ring; i++) {
                if (ring && i > bi - ring && i < bi + ring && j > bj - ring && j < bj + ring)
                    continue; /* the inner rings were seen */
                int ii = c->wrap ? ((i % c->gx) + c->gx) % c->gx : i;
                if (ii < 0 || ii >= c->gx || j < 0 || j >= c->gy)
                    continue;
                size_t k = (size_t)j * (size_t)c->gx + (size_t)ii;
                for (int q = c->bucket[k]; q < c->bucket[k + 1]; q++) {
                    int t = c->bucket_tri[q];
                    double d = inside ? (bary_of(c, t, u, v, b), outside_by(b) <= 1e-9 ? 0 : 1e300)
                                      : candidate(c, t, u, v, b);
                    if (d < best_d - 1e-15) {
                        best_d = d, best = t;
                        memcpy(bary, b, sizeof b);
                    }
                }
            }
    }
    if (inside)
        return best_d == 0 ? best : -1;
    /* a point far off: the nearest of every triangle (the rings may hold
     * one that is not the nearest, when buckets are small) */
    if (best < 0 || best_d > fmin(c->gw, c->gh))
        for (int t = 0; t < c->nt; t++) {
            double du[3], dv[3];
            if (tri_jacobian(c, t, du, dv) == 0)
                continue;
            double d = candidate(c, t, u, v, b);
            if (d < best_d)
                best_d = d, best = t, memcpy(bary, b, sizeof b);
        }
    return best;
}

double peel_chart_stretch_at(const PeelChart *c, double u, double v, PeelVec2 dir)
{
    double b[3];
    int t = peel_chart_locate(c, u, v, 0, b);
    if (t < 0)
        return 1;
    const double *m = &c->tmetric[3 * (size_t)t];
    return sqrt(m[0] * dir.x * dir.x + 2 * m[1] * dir.x * dir.y + m[2] * dir.y * dir.y);
}

double peel_chart_scale_at(const PeelChart *c, double u, double v)
{
    double b[3];
    int t = peel_chart_locate(c, u, v, 0, b);
    if (t < 0)
        return 1;
    const int *i = &c->tri[3 * (size_t)t];
    double s = b[0] * c->vscale[i[0]] + b[1] * c->vscale[i[1]] + b[2] * c->vscale[i[2]];
    return fmin(fmax(s, c->scale_min), c->scale_max);
}

void peel_chart_point(const PeelChart *c, const double uvh[3], double xyz[3])
{
    double b[3];
    int t = peel_chart_locate(c, uvh[0], uvh[1], 0, b);
    const int *i = &c->tri[3 * (size_t)(t < 0 ? 0 : t)];
    double n[3] = {0, 0, 0}, s = 0;
    for (int k = 0; k < 3; k++) {
        xyz[k] = 0;
        for (int q = 0; q < 3; q++) {
            xyz[k] += b[q] * c->pos[3 * (size_t)i[q] + k];
            n[k] += b[q] * c->nrm[3 * (size_t)i[q] + k];
        }
    }
    for (int q = 0; q < 3; q++)
        s += b[q] * c->vscale[i[q]];
    s = fmin(fmax(s, c->scale_min), c->scale_max);
    peel_v3_norm(n);
    for (int k = 0; k < 3; k++)
        xyz[k] += n[k] * s * uvh[2];
}

void peel_chart_frame(const PeelChart *c, double u, double v, double eu[3], double ev[3], double eh[3])
{
    double b[3], du[3], dv[3];
    int t = peel_chart_locate(c, u, v, 0, b);
    const int *i = &c->tri[3 * (size_t)(t < 0 ? 0 : t)];
    for (int k = 0; k < 3; k++)
        eh[k] = b[0] * c->nrm[3 * (size_t)i[0] + k] + b[1] * c->nrm[3 * (size_t)i[1] + k] +
                b[2] * c->nrm[3 * (size_t)i[2] + k];
    peel_v3_norm(eh);
    tri_jacobian(c, t < 0 ? 0 : t, du, dv);
    /* e_u: the way u runs, in the tangent plane; e_v square to it, on the
     * side the chart's uvs run (a mirror image has e_u x e_v out of the
     * paint) */
    double along = peel_v3_dot(du, eh);
    for (int k = 0; k < 3; k++)
        eu[k] = du[k] - along * eh[k];
    if (!(peel_v3_norm(eu) > 0)) {
        double any[3] = {fabs(eh[0]) < 0.9 ? 1 : 0, fabs(eh[0]) < 0.9 ? 0 : 1, 0};
        peel_v3_cross(any, eh, eu);
        peel_v3_norm(eu);
    }
    if (c->mirrored)
        peel_v3_cross(eh, eu, ev);
    else
        peel_v3_cross(eu, eh, ev);
}

/* The unit way along seam s (its first vertex to its second) on the
 * chart, and the unit way across it into its triangle. */
static void seam_frame(const PeelChart *c, int s, PeelVec2 *along, PeelVec2 *in)
{
    const double *a = &c->uv[2 * (size_t)c->seam[3 * s]], *b = &c->uv[2 * (size_t)c->seam[3 * s + 1]];
    const double *o = &c->uv[2 * (size_t)c->seam[3 * s + 2]];
    *along = peel_v2_norm(peel_v2(b[0] - a[0], b[1] - a[1]));
    *in = peel_v2_left(*along);
    if (peel_v2_dot(*in, peel_v2(o[0] - a[0], o[1] - a[1])) < 0)
        *in = peel_v2_scale(*in, -1);
}

int peel_chart_cross_seam(const PeelChart *c, PeelVec2 p, PeelVec2 dir, double tol, PeelVec2 *q, PeelVec2 *qdir)
{
    int best = -1;
    double bd = tol, bt = 0;
    for (int s = 0; s < c->n_seams; s++) {
        const double *a = &c->uv[2 * (size_t)c->seam[3 * s]], *b = &c->uv[2 * (size_t)c->seam[3 * s + 1]];
        PeelVec2 pa = peel_v2(a[0], a[1]), pb = peel_v2(b[0], b[1]), pp = p;
        /* round a closing chart, the image of p nearest the edge */
        if (c->wrap)
            pp.x = pa.x + peel_wrap(pp.x - pa.x, c->width);
        double t, d = peel_seg_dist(pp, pa, pb, &t);
        PeelVec2 along, in;
        seam_frame(c, s, &along, &in);
        if (d <= bd && peel_v2_dot(dir, in) < 0) /* heading out across it */
            bd = d, best = s, bt = t;
    }
    if (best < 0)
        return 0;
    PeelVec2 along, in, along2, in2;
    seam_frame(c, best, &along, &in);
    int o = c->seam_to[2 * best], same = c->seam_to[2 * best + 1];
    seam_frame(c, o, &along2, &in2);
    /* the partner's first vertex is this one's second when it runs back */
    const double *a2 = &c->uv[2 * (size_t)c->seam[3 * o]], *b2 = &c->uv[2 * (size_t)c->seam[3 * o + 1]];
    double t2 = same ? bt : 1 - bt;
    PeelVec2 at = peel_v2(a2[0] + t2 * (b2[0] - a2[0]), a2[1] + t2 * (b2[1] - a2[1]));
    /* the way along keeps its sense on the object, the way across turns
     * from out of this side to into that one */
    double al = peel_v2_dot(dir, along), ac = -peel_v2_dot(dir, in);
    PeelVec2 d2 = peel_v2_add(peel_v2_scale(along2, same ? al : -al), peel_v2_scale(in2, ac));
    *qdir = peel_v2_norm(d2);
    /* just inside the other side, off the edge's line */
    double len = sqrt((b2[0] - a2[0]) * (b2[0] - a2[0]) + (b2[1] - a2[1]) * (b2[1] - a2[1]));
    *q = peel_v2_add(at, peel_v2_scale(in2, 1e-4 * len));
    return 1;
}
