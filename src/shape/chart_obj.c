/* The Wavefront OBJ reader of the mesh shape (peel_chart_read_obj,
 * chart.h): v, vt, vn and f statements into a chart. */
#include "shape/chart.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "io/infile.h"
#include "core/alloc.h"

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

/* The file as read so far: its positions, uvs and normals, the triangles'
 * corners (three a triangle), where a message points, and the memory it
 * may take (the reading and the chart made of it). */
typedef struct {
    const char *path;
    int lineno;
    Vals vp, vt, vn;
    Corners cs;
    PeelError *err;
    double max_bytes;
} ObjRead;

/* The longest line read: a face of thousands of corners fits, a
 * multi-gigabyte comment is refused rather than held. */
#define OBJ_MAX_LINE (1 << 20)
/* What the chart made of the file costs beyond the reading: a corner's
 * share of obj_chart's arrays (an index, a triangle's vertex, a position,
 * a uv and a normal); a vertex of the chart (its 10 doubles and a
 * weight; about as many as the file's positions or uvs, whichever are
 * more); a triangle's ints, scale, metric, buckets and sort (chart_tris.c). */
#define OBJ_CORNER_BYTES (sizeof(void *) + sizeof(int) + 8 * sizeof(double))
#define OBJ_VERTEX_BYTES (11 * sizeof(double))
#define OBJ_TRIANGLE_BYTES (3 * sizeof(int) + 4 * sizeof(double) + 8 * sizeof(int))

static double held_bytes(const ObjRead *r)
{
    return (double)sizeof(double) * (3.0 * r->vp.cap + 2.0 * r->vt.cap + 3.0 * r->vn.cap) +
           (double)sizeof(Corner) * r->cs.cap + OBJ_MAX_LINE;
}

/* 0 while what is read, and the chart it makes, fit r->max_bytes; -1 with
 * the message past it. */
static int within_memory(ObjRead *r)
{
    double need = held_bytes(r) + (double)OBJ_CORNER_BYTES * r->cs.n +
                  (double)OBJ_VERTEX_BYTES * (r->vp.n > r->vt.n ? r->vp.n : r->vt.n) + (double)OBJ_TRIANGLE_BYTES * (r->cs.n / 3);
    if (need <= r->max_bytes)
        return 0;
    peel_error_set(r->err, r->path, r->lineno,
                   "the mesh needs more than %.0f MB to read (%d positions, %d triangles so far), above the %.0f MB "
                   "the run has left for it (--max-memory)",
                   need / (1024.0 * 1024.0), r->vp.n, r->cs.n / 3, r->max_bytes / (1024.0 * 1024.0));
    return -1;
}

/* The next line of f into line (room for OBJ_MAX_LINE + 1), NUL-ended
 * (a NUL inside ends what the statements see, as before). Returns 1, 0 at
 * the end of the file, -1 with the message for a line too long. */
static int read_line(ObjRead *r, FILE *f, char *line)
{
    int ch = 0;
    size_t n = 0;
    while ((ch = getc(f)) != EOF && ch != '\n') {
        if (n == OBJ_MAX_LINE) {
            peel_error_set(r->err, r->path, r->lineno + 1, "a line longer than %d bytes: not a mesh's line", OBJ_MAX_LINE);
            return -1;
        }
        line[n++] = (char)ch;
    }
    line[n] = 0;
    return ch == EOF && n == 0 ? 0 : 1;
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

/* A v, vt or vn statement at s. Returns 0, or -1 with the message. */
static int read_vertex(ObjRead *r, const char *s)
{
    Vals *v = s[1] == 'n' ? &r->vn : (s[1] == 't' ? &r->vt : &r->vp);
    double x[3];
    if (read_numbers(s + (s[1] == ' ' || s[1] == '\t' ? 1 : 2), v->k, x)) {
        peel_error_set(r->err, r->path, r->lineno, "'%.2s' needs %d finite numbers", s, v->k);
        return -1;
    }
    if (vals_push(v, x)) {
        peel_error_set(r->err, r->path, r->lineno, "out of memory reading the mesh");
        return -1;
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

/* The face corner at *pp (v/vt or v/vt/vn), *pp moved past it. Returns 0,
 * or -1 with the message. */
static int read_corner(ObjRead *r, char **pp, Corner *out)
{
    char *p = *pp, *end;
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
        peel_error_set(r->err, r->path, r->lineno, "a face corner must be v/vt or v/vt/vn");
        return -1;
    }
    *pp = end;
    if (!has_t) {
        peel_error_set(r->err, r->path, r->lineno, "a face without uvs (v/vt): the mesh shape lays its paint out by the uvs");
        return -1;
    }
    Corner c = {obj_index(iv, r->vp.n), obj_index(it, r->vt.n), has_n ? obj_index(in, r->vn.n) : -1};
    if (c.v < 0 || c.t < 0 || (has_n && c.n < 0)) {
        peel_error_set(r->err, r->path, r->lineno, "a face refers to a %s not given before it",
                       c.v < 0 ? "vertex" : (c.t < 0 ? "uv" : "normal"));
        return -1;
    }
    *out = c;
    return 0;
}

/* An f statement at s: a polygon, fanned from its first corner into
 * triangles. Returns how many, or -1 with the message. */
static int read_face(ObjRead *r, char *s)
{
    Corner poly[3];
    int k = 0, rc = 0, faces = 0;
    char *p = s + 1;
    for (;;) {
        while (*p == ' ' || *p == '\t')
            p++;
        if (!*p || *p == '\n' || *p == '\r' || *p == '#')
            break;
        Corner c;
        if (read_corner(r, &p, &c)) {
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
                if (corners_push(&r->cs, poly[q])) {
                    peel_error_set(r->err, r->path, r->lineno, "out of memory reading the mesh");
                    rc = -1;
                }
            faces++;
        }
    }
    if (!rc && k < 3) {
        peel_error_set(r->err, r->path, r->lineno, "a face needs at least three corners");
        rc = -1;
    }
    return rc ? -1 : faces;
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
static int obj_chart(const ObjRead *r, PeelChart *out)
{
    const Corners *cs = &r->cs;
    int n = cs->n, rc = -1;
    const Corner **order = malloc(sizeof *order * (size_t)(n ? n : 1));
    int *tri = malloc(sizeof *tri * (size_t)(n ? n : 1));
    double *pos = malloc(sizeof *pos * 3 * (size_t)(n ? n : 1));
    double *uv = malloc(sizeof *uv * 2 * (size_t)(n ? n : 1));
    double *nrm = malloc(sizeof *nrm * 3 * (size_t)(n ? n : 1));
    if (!order || !tri || !pos || !uv || !nrm) {
        peel_error_set(r->err, r->path, 0, "out of memory reading the mesh");
        goto done;
    }
    for (int i = 0; i < n; i++)
        order[i] = &cs->c[i];
    qsort(order, (size_t)n, sizeof *order, corner_cmp);
    int nv = 0, all_normals = 1;
    for (int i = 0; i < n; i++) {
        const Corner *c = order[i];
        if (i == 0 || corner_cmp(&order[i - 1], &order[i])) {
            memcpy(&pos[3 * (size_t)nv], &r->vp.d[3 * (size_t)c->v], sizeof *pos * 3);
            memcpy(&uv[2 * (size_t)nv], &r->vt.d[2 * (size_t)c->t], sizeof *uv * 2);
            if (c->n >= 0)
                memcpy(&nrm[3 * (size_t)nv], &r->vn.d[3 * (size_t)c->n], sizeof *nrm * 3);
            else
                all_normals = 0;
            nv++;
        }
        tri[c - cs->c] = nv - 1;
    }
    rc = peel_chart_build(nv, pos, uv, all_normals ? nrm : NULL, n / 3, tri, out, r->err);
    if (rc) {
        /* the builder's message, on the file */
        PeelError why = *r->err;
        peel_error_set(r->err, r->path, 0, "%s", why.msg);
    }
done:
    free(order);
    free(tri);
    free(pos);
    free(uv);
    free(nrm);
    return rc;
}

/* Every statement of f; o, g, s, usemtl, mtllib and comments change
 * nothing. Returns the triangles read, or -1 with the message. */
static int read_statements(ObjRead *r, FILE *f)
{
    char *line = malloc(OBJ_MAX_LINE + 1);
    int rc = line ? 0 : -1, faces = 0, got = 0;
    if (!line)
        peel_error_set(r->err, r->path, 0, "out of memory reading the mesh");
    while (!rc && (got = read_line(r, f, line)) > 0) {
        r->lineno++;
        char *s = line;
        while (*s == ' ' || *s == '\t')
            s++;
        if (!strncmp(s, "v ", 2) || !strncmp(s, "v\t", 2) || !strncmp(s, "vn ", 3) || !strncmp(s, "vt ", 3)) {
            rc = read_vertex(r, s);
        } else if (!strncmp(s, "f ", 2) || !strncmp(s, "f\t", 2)) {
            int t = read_face(r, s);
            if (t < 0)
                rc = -1;
            else
                faces += t;
        }
        if (!rc && s[0] != '#' && within_memory(r))
            rc = -1;
    }
    if (got < 0)
        rc = -1;
    free(line);
    if (!rc && ferror(f)) {
        peel_error_set(r->err, r->path, 0, "cannot read the mesh");
        rc = -1;
    }
    return rc ? -1 : faces;
}

int peel_chart_read_obj(const char *path, double metres, PeelChart *out, PeelError *err)
{
    return peel_chart_read_obj_within(path, metres, 1e300, out, err);
}

int peel_chart_read_obj_within(const char *path, double metres, double max_mb, PeelChart *out, PeelError *err)
{
    memset(out, 0, sizeof *out);
    char why[200];
    FILE *f = peel_infile_open(path, "a mesh", 0, why, sizeof why);
    if (!f) {
        peel_error_set(err, path, 0, "%s%s", errno ? "cannot open the mesh: " : "", why);
        return -1;
    }
    ObjRead r = {path, 0, {NULL, 0, 0, 3}, {NULL, 0, 0, 2}, {NULL, 0, 0, 3}, {NULL, 0, 0}, err, max_mb * 1024.0 * 1024.0};
    int faces = read_statements(&r, f), rc = faces < 0 ? -1 : 0;
    fclose(f);
    if (!rc && faces == 0) {
        peel_error_set(err, path, 0, "the mesh has no faces");
        rc = -1;
    }
    for (int i = 0; !rc && i < 3 * r.vp.n; i++)
        r.vp.d[i] *= metres;
    if (!rc)
        rc = obj_chart(&r, out);
    free(r.vp.d);
    free(r.vt.d);
    free(r.vn.d);
    free(r.cs.c);
    return rc;
}
