/* lathe: the vase of scenes/vase.scene as a Wavefront OBJ, a surface of
 * revolution about the y axis with uvs the mesh shape can use (`make
 * meshes` writes scenes/vase.obj again; a test checks it is up to date).
 *
 *     build/lathe [-closed] [-inward] [-nonormals] AROUND ALONG OUT.obj
 *
 * -closed puts a cap on the foot and on the lip (a fan from the axis, its
 * uvs a disc below and one above the side's, joined to the side by seams:
 * every edge is then two faces'); -inward lists every face the other way
 * round (clockwise seen from outside); -nonormals writes no vn (faces
 * v/vt). The tests make meshes of their own so (tests/e2e/shapes.sh).
 *
 * The profile r(t), t from the foot (0) to the lip (1), is in metres. Its
 * uvs are conformal: u the angle round, v the integral of ds / r along the
 * profile, both over 2 pi, so that a small square of the chart is a small
 * square on the vase (of side r times its side on the chart); rows are
 * spaced equally in v, so the triangles are of one size in the chart. At
 * u = 0 the vase faces -z, and u runs towards +x, as a cylinder's surface
 * does (povray/peel.inc). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define HEIGHT 0.36

/* the radius at t: a belly low down, a neck, a lip that flares */
static double radius_at(double t)
{
    double belly = (t - 0.36) / 0.23, lip = (t - 1) / 0.09;
    return 0.052 + 0.068 * exp(-belly * belly) + 0.03 * exp(-lip * lip);
}

/* What the flags ask for. */
typedef struct {
    int closed, inward, normals;
} Options;

/* One face of corners (1-based v, vt, vn indices, vn ignored without
 * normals), listed the other way round when the options ask. */
static void face(FILE *f, const Options *o, const int v[3], const int t[3], const int n[3])
{
    int order[3] = {0, o->inward ? 2 : 1, o->inward ? 1 : 2};
    fputs("f", f);
    for (int k = 0; k < 3; k++) {
        int q = order[k];
        if (o->normals)
            fprintf(f, " %d/%d/%d", v[q], t[q], n[q]);
        else
            fprintf(f, " %d/%d", v[q], t[q]);
    }
    fputs("\n", f);
}

/* A cap over row j (its first vertex `row`, 1-based; at height y): a
 * vertex on the axis, a disc of uvs about (0.5, vc) of the side's scale at
 * its rim, a fan of faces counter-clockwise seen from outside (down at the
 * foot, up at the lip). nv, nt, nn: the vertices, uvs and normals so far. */
static void cap(FILE *f, const Options *o, int na, int row, double y, double vc, int lip, int *nv, int *nt, int *nn)
{
    double rd = 1 / (2 * M_PI), s = lip ? 1 : -1;
    fprintf(f, "v 0 %.6f 0\nvt 0.5 %.6f\n", y, vc);
    for (int i = 0; i <= na; i++) {
        double a = 2 * M_PI * (i % na) / na;
        /* e_u x e_v into the paint, as the side's: v along -z at the foot, +z at the lip */
        fprintf(f, "vt %.6f %.6f\n", 0.5 + rd * sin(a), vc - s * rd * cos(a));
    }
    if (o->normals)
        fprintf(f, "vn 0 %.0f 0\n", s);
    int c = ++*nv, tc = *nt + 1, n = ++*nn;
    for (int i = 0; i < na; i++) {
        int v[3] = {c, row + i, row + i + 1}, t[3] = {tc, tc + 1 + i, tc + 2 + i}, nr[3] = {n, n, n};
        if (lip)
            v[1] = row + i + 1, v[2] = row + i, t[1] = tc + 2 + i, t[2] = tc + 1 + i;
        face(f, o, v, t, nr);
    }
    *nt += na + 2;
}

int main(int argc, char **argv)
{
    Options o = {0, 0, 1};
    int arg = 1;
    for (; arg < argc && argv[arg][0] == '-'; arg++) {
        if (!strcmp(argv[arg], "-closed"))
            o.closed = 1;
        else if (!strcmp(argv[arg], "-inward"))
            o.inward = 1;
        else if (!strcmp(argv[arg], "-nonormals"))
            o.normals = 0;
        else
            break;
    }
    if (argc - arg != 3) {
        fprintf(stderr, "usage: %s [-closed] [-inward] [-nonormals] AROUND ALONG OUT.obj\n", argv[0]);
        return 2;
    }
    argv += arg - 1;
    int na = atoi(argv[1]), nl = atoi(argv[2]);
    if (na < 3 || nl < 2 || na > 4096 || nl > 4096) {
        fprintf(stderr, "%s: AROUND must be 3 ... 4096 and ALONG 2 ... 4096\n", argv[0]);
        return 2;
    }
    /* the profile finely: arc length, and the conformal v */
    enum { FINE = 4000 };
    static double tv[FINE + 1], vv[FINE + 1];
    vv[0] = 0;
    for (int i = 0; i <= FINE; i++) {
        tv[i] = (double)i / FINE;
        if (i) {
            double dr = radius_at(tv[i]) - radius_at(tv[i - 1]), dz = HEIGHT / FINE;
            double ds = sqrt(dr * dr + dz * dz), rm = 0.5 * (radius_at(tv[i]) + radius_at(tv[i - 1]));
            vv[i] = vv[i - 1] + ds / rm;
        }
    }
    FILE *f = fopen(argv[3], "w");
    if (!f) {
        perror(argv[3]);
        return 1;
    }
    fprintf(f, "# a vase for peel's mesh shape: build/lathe %d %d (tools/lathe.c)\n"
               "# conformal uvs: u round, v = integral of ds / r, both over 2 pi\n",
            na, nl);
    /* rows equally spaced in v: t at each, by the fine table */
    double *trow = malloc(sizeof *trow * (size_t)(nl + 1));
    if (!trow)
        return 1;
    for (int j = 0, k = 0; j <= nl; j++) {
        double want = vv[FINE] * j / nl;
        while (k < FINE && vv[k + 1] < want)
            k++;
        double a = k < FINE ? (want - vv[k]) / (vv[k + 1] - vv[k]) : 0;
        trow[j] = tv[k] + a * (k < FINE ? tv[k + 1] - tv[k] : 0);
    }
    for (int j = 0; j <= nl; j++) {
        double t = trow[j], r = radius_at(t), y = HEIGHT * t;
        for (int i = 0; i <= na; i++) {
            double a = 2 * M_PI * (i % na) / na;
            fprintf(f, "v %.6f %.6f %.6f\n", r * sin(a), y, -r * cos(a));
        }
    }
    for (int j = 0; j <= nl; j++)
        for (int i = 0; i <= na; i++)
            fprintf(f, "vt %.6f %.6f\n", (double)i / na, vv[FINE] * j / nl / (2 * M_PI));
    for (int j = 0; j <= nl && o.normals; j++) {
        double t = trow[j], e = 1e-5;
        double drdy = (radius_at(fmin(1, t + e)) - radius_at(fmax(0, t - e))) / (HEIGHT * (fmin(1, t + e) - fmax(0, t - e)));
        double l = sqrt(1 + drdy * drdy);
        for (int i = 0; i <= na; i++) {
            double a = 2 * M_PI * (i % na) / na;
            /* outwards: away from the axis, tipped down where the vase widens upwards */
            fprintf(f, "vn %.6f %.6f %.6f\n", sin(a) / l, -drdy / l, -cos(a) / l);
        }
    }
    for (int j = 0; j < nl; j++)
        for (int i = 0; i < na; i++) {
            int a = j * (na + 1) + i + 1, b = a + 1, c = a + na + 1, d = c + 1;
            face(f, &o, (int[3]){a, d, b}, (int[3]){a, d, b}, (int[3]){a, d, b});
            face(f, &o, (int[3]){a, c, d}, (int[3]){a, c, d}, (int[3]){a, c, d});
        }
    if (o.closed) {
        int nv = (nl + 1) * (na + 1), nt = nv, nn = o.normals ? nv : 0;
        double vtop = vv[FINE] / (2 * M_PI), gap = 0.2 + 1 / (2 * M_PI);
        cap(f, &o, na, 1, 0, -gap, 0, &nv, &nt, &nn);
        cap(f, &o, na, nl * (na + 1) + 1, HEIGHT * trow[nl], vtop + gap, 1, &nv, &nt, &nn);
    }
    free(trow);
    if (fclose(f)) {
        perror(argv[3]);
        return 1;
    }
    return 0;
}
