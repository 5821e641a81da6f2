/* lathe: the vase of scenes/vase.scene as a Wavefront OBJ, a surface of
 * revolution about the y axis with uvs the mesh shape can use (`make
 * meshes` writes scenes/vase.obj again; a test checks it is up to date).
 *
 *     build/lathe AROUND ALONG OUT.obj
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

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: %s AROUND ALONG OUT.obj\n", argv[0]);
        return 2;
    }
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
    for (int j = 0; j <= nl; j++) {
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
            fprintf(f, "f %d/%d/%d %d/%d/%d %d/%d/%d\n", a, a, a, d, d, d, b, b, b);
            fprintf(f, "f %d/%d/%d %d/%d/%d %d/%d/%d\n", a, a, a, c, c, c, d, d, d);
        }
    free(trow);
    if (fclose(f)) {
        perror(argv[3]);
        return 1;
    }
    return 0;
}
