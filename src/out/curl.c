/* For each side of each crack, the stations of the restored path are cut
 * into rows no further apart than curl.max_poly; a run of rows where the
 * detached strip is wide enough becomes one quad strip. A row is the
 * strip's cross-section: from the hinge, where the paint still holds, S
 * straight sections rising towards the crack, section i at angle
 * phi (1 + ... + i). */
#include "out/curl.h"
#include "out/curl_mesh.h"
#include "strip/cells.h"
#include "strip/vary.h"
#include "core/rng.h"

#include "shape/chart.h"

#include <stdlib.h>
#include <string.h>
#include "core/alloc.h"

double peel_curl_section_angle(double theta, int sections, int i)
{
    double tri = sections * (sections + 1) / 2.0;
    return theta / tri * (i * (i + 1) / 2.0);
}

double peel_curl_shell_angle(double theta, int sections, int i, double shell)
{
    double spiral = peel_curl_section_angle(theta, sections, i), x = (double)i / sections;
    return shell > 0 ? spiral + shell * (theta * peel_smoothstep(x) - spiral) : spiral;
}

typedef struct {
    PeelVec2 p, n;    /* path point, unit peel direction of this side */
    double wc, wa;    /* opening and adhesion width on this side */
    double theta;     /* radians, faded towards the crack ends */
    double s;
    double brittle;   /* the paint's brittleness: the curl breaks off past
                       * (1 - brittle / 2) 180 degrees */
    double dv;        /* the strip is this much longer on the simulated path
                       * (the station's rough move, stations.h, towards n) */
    double kn;        /* on a chart that stretches one way more than another:
                       * how much longer a length along n is on the object than
                       * the scale makes it (1 elsewhere); the curl rolls to
                       * radius / kn on the chart and rises kn times higher */
    double smooth;    /* how far the sheet's edge is the simulated path's (1) and
                       * not the rough path's (0) over the opening: the same
                       * on both sides */
    double min_width; /* curl.min_width */
    double tear;      /* how much of its roll tore off the free edge (vary.h) */
    double torn;      /* the length that tore off (tear_rows) */
    double roll;      /* the whole roll's length at curl.theta (radius theta / kn) */
} Row;

/* Points across a strip at most wmax wide: S sections, each cut into
 * pieces no wider than max_poly. */
static int strip_columns(double wmax, const PeelCurlDef *def)
{
    int per = (int)ceil(wmax / def->sections / def->max_poly);
    return def->sections * (per < 1 ? 1 : per) + 1;
}

/* x clipped to [0, size]: a peel stops at the surface's border (a
 * wrapped axis has none: its size is given as 0). */
static double clip_to(double x, double size) { return size > 0 ? fmin(fmax(x, 0), size) : x; }

/* A row's cross-section: its loose strip, the flat part of it (paint
 * rolls to curl.radius: only the last R theta of the strip, towards the
 * crack, curls, in S sections; the rest lies as a loose sheet, so a wide
 * peel never stands up as a fin), a curled section's length, the length
 * kept (brittle paint: the sections that roll past the break angle broke
 * off, and the strip ends where the last whole one does; a torn edge:
 * the tear off its end) and the angle the loose sheet has turned up by
 * where the roll begins (the cup). */
typedef struct {
    double strip, flat, piece, keep, cup;
} Profile;

/* The sheet's strip: from the hinge to the opening's edge on the
 * simulated path; but over the opening only as far as both sides are
 * wide (w->smooth), so that towards a sheet's point (a run's end,
 * narrowing as the mask does) it is no wider than the point, and the two
 * sides' sheets never reach over each other */
static double sheet_strip(const Row *w)
{
    double rough = fmax(w->wa - w->wc, 0);
    /* shorter than the rough strip: the simulated path's edge where the
     * strip is min_width wide, less where narrower; longer (over the
     * opening): as far as the narrower side lets it. A strip that widens
     * as the paint ages never shortens (its own width moves it at
     * 1 - |dv| / min_width at least, rough.amplitude being under
     * min_width), and the edges of the two sides stay apart by the
     * opening at least */
    return fmax(0, rough + w->dv * (w->dv < 0 ? fmin(1, rough / w->min_width) : w->smooth));
}

static Profile row_profile(const Row *w, const PeelCurlDef *def)
{
    int S = def->sections;
    /* the sheet reaches the opening's edge on the simulated path, not the
     * rough path's: a rolled sheet of paint is too stiff to follow an
     * edge that zigzags a few millimetres, and following it, its strip
     * (and the roll's height) swelled and shrank with every zigzag: a row
     * of beads along the crack. Where the rough edge lies further out
     * the paint between broke off; where it lies nearer the sheet's lip
     * hangs over the opening. Its own edge is torn (w->tear) */
    double strip = sheet_strip(w);
    double full = w->theta > 0 ? def->radius / w->kn * w->theta : 0;
    /* the paint torn off the free edge (w->torn) is gone before the rest
     * rolls: the kept sheet rolls its whole roll as an untorn one would,
     * only nearer the hinge, so the tear moves the free edge's outline
     * and not the roll's height (cut off the roll's tip instead, the
     * tear lowered the roll with every bite: the wall's 8 to 13 mm
     * curls, a saw-toothed shadow under a low sun). Only a sheet shorter
     * than its roll, with no loose part to give, rolls less */
    double sheet = fmax(0, strip - w->torn);
    double cs = fmin(sheet, full), flat = sheet - cs;
    /* every section as long as at the whole roll, R theta / S: a strip
     * narrower than that rolls part of the way, at the paint's radius,
     * instead of the whole way tighter (up as high as it is wide) */
    double piece = cs > 0 ? full / S : 0;
    double keep = strip;
    if (w->brittle > 0 && piece > 0) {
        int kept = 0;
        while (kept < S &&
               peel_curl_shell_angle(w->theta, S, kept + 1, def->shell) <= M_PI * (1 - 0.5 * w->brittle) + 1e-12)
            kept++;
        if (kept < S)
            keep = fmin(keep, flat + kept * piece);
    }
    keep = fmax(0, fmin(keep, sheet));
    /* the cup: over the loose sheet the paint turns up evenly by
     * curl.cup (less over a sheet shorter than the roll, untorn: a
     * tear does not tilt the roll), fading with theta towards a run's
     * ends */
    double cup = 0, loose = strip - fmin(strip, full);
    if (flat > 0 && w->roll > 0 && def->theta > 0)
        cup = fmin(def->cup * (M_PI / 180) * fmin(1, loose / w->roll) * w->theta / (def->theta * (M_PI / 180)),
                   0.5 * w->theta);
    return (Profile){strip, flat, piece, keep, cup};
}

/* The cross-section's angle over [at, ...) up to the next change, and
 * where that is: the loose sheet turns up evenly by pr->cup (returned as
 * its slope, *k), then section i at cup + (theta - cup) (1 + ... + i) /
 * (1 + ... + S), or with curl.shell nearer cup + (theta - cup) i / S (a
 * shell turns as much at its hinge as at its free edge). */
static double profile_angle(const Row *w, const PeelCurlDef *def, const Profile *pr, double at, double *end,
                            double *k)
{
    int S = def->sections;
    *k = 0;
    if (at < pr->flat || pr->piece <= 0) {
        *end = pr->piece <= 0 ? 1e300 : pr->flat;
        *k = pr->flat > 0 ? pr->cup / pr->flat : 0;
        return *k * at;
    }
    int sec = (int)fmin(S, floor((at - pr->flat) / pr->piece + 1e-9) + 1);
    *end = sec < S ? pr->flat + sec * pr->piece : 1e300;
    return pr->cup + (w->theta - pr->cup) * peel_curl_shell_angle(1, S, sec, def->shell);
}

/* From arc length *at to next along the profile, through its pieces;
 * (x, y, z) moves towards the crack (-n) and up. */
static void profile_walk(const Row *w, const PeelCurlDef *def, const Profile *pr, double next, double *at, double *x,
                         double *y, double *z)
{
    while (*at < next - 1e-15) {
        double end, k, a = profile_angle(w, def, pr, *at, &end, &k);
        end = fmin(end, next);
        if (end <= *at) /* a rounding edge: take the next piece */
            end = fmin(next, *at + (pr->piece > 0 ? pr->piece : next - *at));
        double d = end - *at, c, sn;
        if (fabs(k * d) > 1e-9) { /* the cup's even turn, exactly */
            c = (sin(a + k * d) - sin(a)) / k;
            sn = (cos(a) - cos(a + k * d)) / k;
        } else {
            c = cos(a + 0.5 * k * d) * d;
            sn = sin(a + 0.5 * k * d) * d;
        }
        *x -= w->n.x * c;
        *y -= w->n.y * c;
        *z += sn;
        *at = end;
    }
}

/* Row w's nc vertices from v0 on, and ang[0..nc - 1): the cross-section's
 * angle over each piece between two columns, for the faces' orientation. */
static void row_vertices(PeelMesh *m, int v0, int nc, double *ang, const Row *w, const PeelCurlDef *def,
                         double width, double height)
{
    Profile pr = row_profile(w, def);
    PeelVec2 hinge = peel_v2_add(w->p, peel_v2_scale(w->n, w->wa));
    double x = hinge.x, y = hinge.y, z = def->offset; /* z: height above the surface */
    double at = 0; /* arc length from the hinge */
    for (int j = 0; j < nc; j++) {
        double *v = &m->v[3 * (size_t)(v0 + j)];
        v[0] = clip_to(x, width);
        v[1] = clip_to(y, height);
        v[2] = z * w->kn;
        /* uv: where this paint lay before it peeled, in surface
         * coordinates, so textures follow the paint onto its curl */
        double *uv = &m->uv[2 * (size_t)(v0 + j)];
        uv[0] = clip_to(hinge.x - w->n.x * at, width);
        uv[1] = clip_to(hinge.y - w->n.y * at, height);
        double *nn = &m->n[3 * (size_t)(v0 + j)];
        nn[0] = nn[1] = nn[2] = 0;
        if (j == nc - 1)
            break;
        double next = pr.keep * (j + 1) / (nc - 1), end, k;
        ang[j] = profile_angle(w, def, &pr, 0.5 * (at + next), &end, &k);
        profile_walk(w, def, &pr, next, &at, &x, &y, &z);
    }
}

/* The faces between the nr rows of nc vertices from base on. */
static void strip_faces(PeelMesh *m, const Row *rows, int nr, int nc, int base, const double *ang)
{
    for (int r = 0; r + 1 < nr; r++) {
        const Row *w = &rows[r];
        for (int j = 0; j + 1 < nc; j++) {
            int a = base + r * nc + j, b = a + nc, c = b + 1, d = a + 1;
            /* cut along the shorter diagonal: where a rough crack's edge
             * shifts one row's columns against the next's, no slivers */
            double ac[3], bd[3];
            peel_v3_sub(&m->v[3 * (size_t)c], &m->v[3 * (size_t)a], ac);
            peel_v3_sub(&m->v[3 * (size_t)d], &m->v[3 * (size_t)b], bd);
            int alt = peel_v3_dot(bd, bd) < peel_v3_dot(ac, ac) * (1 - 1e-9);
            int tri[2][3] = {{a, b, alt ? d : c}, {alt ? b : a, c, d}};
            /* the painted side faces up at the hinge and away from the
             * crack as the strip curls: (sin a) n + (cos a) up */
            double an = ang[r * (nc - 1) + j];
            double up[3] = {w->n.x * sin(an), w->n.y * sin(an), cos(an)};
            for (int t = 0; t < 2; t++)
                peel_curl_face(m, tri[t], up, 1);
        }
    }
}

/* Averaged, unit vertex normals from base on; a vertex of no face looks up. */
static void unit_normals(PeelMesh *m, int base)
{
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
}

/* The draft's copy of the strip of nr rows of nc vertices from base on
 * in m, into d (curl_mesh.h): its rows PEEL_CURL_DRAFT_ROWS x max_poly
 * apart along the crack, the first and the last kept. */
static int draft_rows(PeelMesh *d, const PeelMesh *m, int base, const Row *rows, int nr, int nc,
                      const PeelCurlDef *def)
{
    int *kr = malloc(sizeof *kr * (size_t)nr), dr = 0;
    if (!kr)
        return -1;
    double step = PEEL_CURL_DRAFT_ROWS * def->max_poly;
    for (int r = 0; r < nr; r++)
        if (r == 0 || r == nr - 1 || fabs(rows[r].s - rows[kr[dr - 1]].s) >= step)
            kr[dr++] = r;
    int rc = peel_curl_draft(d, m, base, kr, dr, nc, def->thickness);
    free(kr);
    return rc;
}

/* Emits one quad strip over rows[0..nr), and its rim; and the draft's
 * copy of it into draft (not NULL). */
static int emit_strip(PeelMesh *m, PeelMesh *draft, const Row *rows, int nr, const PeelCurlDef *def, double width,
                      double height)
{
    double wmax = 0;
    for (int r = 0; r < nr; r++)
        wmax = fmax(wmax, rows[r].wa - rows[r].wc);
    int nc = strip_columns(wmax, def); /* points across */
    if (peel_curl_reserve(m, nr * nc, 2 * (nr - 1) * (nc - 1)))
        return -1;
    int base = m->nv;
    double *ang = malloc(sizeof *ang * (size_t)nr * (size_t)(nc - 1));
    if (!ang)
        return -1;
    for (int r = 0; r < nr; r++)
        row_vertices(m, base + r * nc, nc, ang + (size_t)r * (size_t)(nc - 1), &rows[r], def, width, height);
    m->nv += nr * nc;
    strip_faces(m, rows, nr, nc, base, ang);
    free(ang);
    unit_normals(m, base);
    if (draft && draft_rows(draft, m, base, rows, nr, nc, def))
        return -1;
    return def->thickness > 0 ? peel_curl_rim(m, base, nr, nc, def->thickness) : 0;
}

/* Where the curls go: the sink (NULL: they stay in the mesh). */
typedef struct {
    PeelMeshSink fn;
    void *ctx;
    PeelError *err;
    int failed;
    long long faces;  /* handed over so far */
    PeelMeshSink draft_fn; /* the draft's copy, or NULL */
    void *draft_ctx;
    PeelMesh *draft;  /* its chunk */
} Sink;

/* A chunk past this many vertices goes to the sink between two strips, so
 * that one heavy crack is handed over (and the program's stop heard) in
 * pieces. The text is the same: the sink counts over the whole block. */
#define CHUNK_VERTICES 16384

static int hand_over(PeelMesh *m, Sink *sink, int min_vertices)
{
    if (!sink->fn || m->nv == 0 || m->nv < min_vertices)
        return 0;
    if (sink->fn(sink->ctx, m, sink->err))
        return sink->failed = 1, -1;
    sink->faces += m->nf;
    m->nv = m->nf = 0;
    /* the draft's copy with it, so the two files' curls come in one order */
    PeelMesh *d = sink->draft;
    if (d && d->nv > 0) {
        if (sink->draft_fn(sink->draft_ctx, d, sink->err))
            return sink->failed = 1, -1;
        d->nv = d->nf = 0;
    }
    return 0;
}

/* The loose strip beside a row's opening. */
static double row_strip(const Row *w) { return w->wa - w->wc; }

static int cmp_t(const void *x, const void *y)
{
    double a = *(const double *)x, b = *(const double *)y;
    return (a > b) - (a < b);
}

/* The rows over the gap from station a to b on one side, as t in [0, 1)
 * from 0 up, into (*t, *cap); the count, or -1 (no memory). Every cut the
 * owners make (evenly spaced, no further apart than max_poly: stations.h),
 * and where the strip is narrower than min_width (towards a run's pointed
 * end, a dip) more: no further apart than along times its width there,
 * walking out from its narrow end. So the cells stay not much longer than
 * they are wide right into the point (no slivers). */
/* Where the hinge moves across the gap from a to b faster than it runs
 * along it (a rough path's zigzag, a rough band's sawtooth: the strip is
 * measured from the rough point), the cells by the hinge shear: a cell w
 * wide, ds long, sheared by m ds has an angle of about (w / ds) / (1 +
 * m^2), and at the wall's 1.8 that was under 5 degrees (0.5 % of its
 * triangles). Rows at t = k / parts (those not already near one of the
 * owners' cuts) then, as many as keep ds under 10 w / (1 + m^2) (5.7
 * degrees), w the narrower strip's cells (along times it, over 3.5:
 * side_rows), appended to (*t)[0..n); the count, or -1 (no memory). */
static int shear_rows(const PeelStation *a, const PeelStation *b, int side, double along, int pieces, double **t,
                      int *cap, int n)
{
    double sg = side ? -1 : 1, len = peel_v2_len(peel_v2_sub(b->p, a->p));
    double ea = peel_station_strip(a, side), eb = peel_station_strip(b, side);
    if (!(len > 0) || !(fmin(ea, eb) > 0))
        return n;
    PeelVec2 dir = peel_v2_norm(peel_v2_add(a->n, b->n));
    PeelVec2 ha = peel_v2_add(a->p, peel_v2_scale(a->n, sg * a->outer[side]));
    PeelVec2 hb = peel_v2_add(b->p, peel_v2_scale(b->n, sg * b->outer[side]));
    double m = fabs(peel_v2_dot(peel_v2_sub(hb, ha), dir)) / len;
    if (m <= 1)
        return n;
    double step = 10 * along * fmin(ea, eb) / 3.5 / (1 + m * m);
    int parts = (int)fmin(64, ceil(len / step));
    if (parts <= pieces)
        return n;
    if (peel_array_reserve(t, cap, n + parts, sizeof **t))
        return -1;
    for (int k = 1; k < parts; k++) {
        double tk = (double)k / parts;
        if (fabs(tk - floor(tk * pieces + 0.5) / pieces) >= 0.3 / parts)
            (*t)[n++] = tk;
    }
    return n;
}

static int gap_rows(const PeelStation *a, const PeelStation *b, int side, const PeelCurlDef *def, double wmin,
                    double along, double **t, int *cap)
{
    double max_poly = def->max_poly, len = peel_v2_len(peel_v2_sub(b->p, a->p));
    double ea = peel_station_strip(a, side), eb = peel_station_strip(b, side);
    double lo = fmin(ea, eb), hi = fmax(ea, eb);
    int pieces = peel_station_pieces(a, b, max_poly), n = 0;
    if (peel_array_reserve(t, cap, pieces + 2, sizeof **t))
        return -1;
    for (int q = 0; q < pieces; q++)
        (*t)[n++] = (double)q / pieces;
    int sq = peel_square_end(a, b, side, def);
    if (sq) {
        /* the end's row, and of the others those half a piece clear of it
         * on the sheet's side (nearer, they made cells a tenth as long as
         * wide, folded at the roll's top); past it the strip is none */
        double end = sq > 0 ? PEEL_SQUARE_AT : 1 - PEEL_SQUARE_AT;
        int m = 0;
        for (int q = 0; q < n; q++)
            if (q == 0 || (sq > 0 ? (*t)[q] < end - 0.5 / pieces : (*t)[q] > end + 0.5 / pieces))
                (*t)[m++] = (*t)[q];
        (*t)[m++] = end;
        qsort(*t, (size_t)m, sizeof **t, cmp_t);
        return m;
    }
    if (!(hi >= wmin) || !(len > 0) || !(along * lo < max_poly) || !(lo < def->min_width)) {
        int all = shear_rows(a, b, side, along, pieces, t, cap, n);
        if (all > n)
            qsort(*t, (size_t)all, sizeof **t, cmp_t);
        return all;
    }
    /* x: from the narrow end. Where a sheet starts there (the station
     * keeps its paint), the first row is where the strip is wmin wide;
     * but where the owners cut that station's strip (another crack's
     * paint is near), none before the first cut: a row between could lay
     * paint where the owners did not look (beside this crack's opening,
     * where an older crack's strip may reach into it at a junction) */
    int owned = lo < 0.5 * wmin && (ea <= eb ? a : b)->owned[side];
    double slope = (hi - lo) / len, x = owned ? len / pieces : (lo < wmin ? (wmin - lo) / slope : 0);
    int walk = n;
    if (!owned && x > 1e-9 * len)
        (*t)[n++] = x;
    for (;;) {
        double step = fmin(max_poly, along * (lo + slope * x));
        if (!(step > 1e-9 * len) || len - x <= 1.5 * step)
            break;
        x += step;
        if (peel_array_reserve(t, cap, n + 1, sizeof **t))
            return -1;
        (*t)[n++] = x;
    }
    /* as t from a; a walked row much nearer a cut (the owners took those)
     * or the walked row before it than its step goes is left out */
    int m = walk;
    for (int k = walk; k < n; k++) {
        double tk = ea <= eb ? (*t)[k] / len : 1 - (*t)[k] / len;
        double step = 0.3 * fmin(max_poly, along * (ea + (eb - ea) * tk)) / len;
        if (fabs(tk - floor(tk * pieces + 0.5) / pieces) >= step && (m == walk || fabs(tk - (*t)[m - 1]) >= step))
            (*t)[m++] = tk;
    }
    qsort(*t, (size_t)m, sizeof **t, cmp_t);
    return m;
}

double peel_sheet_lift(const PeelCurlDef *def, int crack, int side, double sa, double sb)
{
    double f = 1;
    /* a short sheet, between two cuts close together, is stiff across its
     * length: it barely rises (an even theta stood each one up as a tent) */
    if (def->lift_length > 0)
        f = peel_smoothstep(fmax(0, sb - sa) / def->lift_length);
    /* and each sheet its own rise: a slow noise of where its middle lies
     * along the crack (a sheet that grows between frames moves its middle
     * a little, its rise with it, smoothly) */
    if (def->lift_vary > 0 && def->vary_scale > 0) {
        uint64_t seed = peel_hash64(0x6c696674ull ^ ((uint64_t)crack << 1 | (uint64_t)side));
        double u = 0.5 + 0.5 * peel_vary_noise(seed, 0.5 * (sa + sb) / def->vary_scale);
        f *= 1 - def->lift_vary * u;
    }
    return f;
}

/* What every row of one side of a crack shares. */
typedef struct {
    const PeelCrack *c;
    int side;
    double sg;                /* 1 on side 0, -1 on side 1 */
    double total;             /* the path's length */
    double theta;             /* radians */
    const PeelCurlDef *def;
    const PeelChart *stretchy; /* a chart that stretches one way more, or NULL */
    const unsigned char *cut;  /* the stations' growing tips (stations.h) */
} Side;

/* Row w at t between stations a and b (pieces of the owners' rows
 * between them). */
static void side_row(const Side *sd, const PeelStation *a, const PeelStation *b, int pieces, double t, Row *w)
{
    int side = sd->side;
    double sg = sd->sg;
    /* between two of the owners' cuts, the path and the hinge run
     * straight from one to the next, as the owners took them */
    int k = (int)floor(t * pieces + 1e-9);
    double u = t * pieces - k;
    PeelStationRow r0 = peel_station_row(a, b, (double)k / pieces);
    w->p = r0.p;
    w->n = peel_v2_scale(r0.n, sg);
    w->s = r0.s;
    w->wc = r0.wc[side];
    w->wa = r0.outer[side];
    w->dv = sg * r0.rough;
    if (u > 1e-9) {
        PeelStationRow r1 = peel_station_row(a, b, (double)(k + 1) / pieces);
        PeelVec2 h0 = peel_v2_add(r0.p, peel_v2_scale(r0.n, sg * r0.outer[side]));
        PeelVec2 h1 = peel_v2_add(r1.p, peel_v2_scale(r1.n, sg * r1.outer[side]));
        PeelVec2 d = peel_v2_sub(peel_v2_lerp(h0, h1, u), w->p = peel_v2_lerp(r0.p, r1.p, u));
        w->s = r0.s + (r1.s - r0.s) * u;
        w->wc = r0.wc[side] + (r1.wc[side] - r0.wc[side]) * u;
        w->dv = sg * (r0.rough + (r1.rough - r0.rough) * u);
        w->wa = peel_v2_len(d);
        w->n = w->wa > 1e-12 ? peel_v2_scale(d, 1 / w->wa)
                             : peel_v2_scale(peel_v2_norm(peel_v2_lerp(r0.n, r1.n, u)), sg);
    }
    w->kn = sd->stretchy ? peel_chart_stretch_at(sd->stretchy, w->p.x, w->p.y, w->n) : 1;
    /* paint that broke off does not curl: the row is only the opening,
     * so a run beside it ends there */
    if (a->gone[side] || b->gone[side])
        w->wa = w->wc;
    /* a square end: the wide station's width to PEEL_SQUARE_AT, then none;
     * where the owners cut the end station's strip (another crack's paint
     * is near), never past the strip as they cut it */
    int sq = peel_square_end(a, b, side, sd->def);
    if (sq) {
        double owned = a->owned_outer[side] + (b->owned_outer[side] - a->owned_outer[side]) * t;
        double wide = (sq > 0 ? a : b)->outer[side];
        if ((sq > 0 ? b : a)->owned[side])
            wide = fmin(wide, owned);
        w->wa = (sq > 0 ? t : 1 - t) <= PEEL_SQUARE_AT + 1e-9 ? fmax(w->wa, wide) : w->wc;
    }
    w->theta = sd->theta * peel_end_fade(sd->c, sd->cut, w->s, sd->total, peel_end_taper(sd->def));
    /* the tear varies along the crack (vary.h) */
    w->tear = r0.tear[side] + (peel_station_row(a, b, fmin(1, (double)(k + 1) / pieces)).tear[side] - r0.tear[side]) * u;
    w->roll = sd->def->radius / w->kn * sd->theta;
    /* the narrower side's strip against min_width: where either side's
     * sheet narrows to its point both edges go back to the rough path,
     * together, so the two never cross over the opening */
    PeelStationRow r1 = peel_station_row(a, b, fmin(1, (double)(k + 1) / pieces));
    double narrow = 1e300;
    for (int q = 0; q < 2; q++)
        narrow = fmin(narrow, r0.outer[q] - r0.wc[q] + (r1.outer[q] - r1.wc[q] - r0.outer[q] + r0.wc[q]) * u);
    w->smooth = fmin(1, fmax(0, narrow / sd->def->min_width));
    w->min_width = fmax(sd->def->min_width, 1e-12);
    w->brittle = a->brittle[side] + (b->brittle[side] - a->brittle[side]) * t;
}

/* The rows of one side: every station, plus cuts between them
 * (gap_rows), into (*rows, *cap); the count, or -1 (no memory). */
static int side_rows(const Side *sd, const PeelStation *st, int ns, double wmin, Row **rows, int *cap, double **tv,
                     int *tcap)
{
    const PeelCurlDef *def = sd->def;
    int nr = 0;
    /* a cell of a narrow row is its strip / (columns - 1) wide: rows at
     * most 3.5 of them apart there (an angle over 16 degrees; 4 left the
     * wall, its widths varied, 0.57 % of slivers), the columns
     * counted for this side's widest strip (a run has no more) */
    double wside = 0;
    for (int i = 0; i < ns; i++)
        wside = fmax(wside, peel_station_strip(&st[i], sd->side));
    double along = 3.5 / (strip_columns(wside, def) - 1);
    for (int i = 0; i < ns; i++) {
        const PeelStation *a = &st[i], *b = &st[i + 1 < ns ? i + 1 : i];
        int nt = 1;
        if (i + 1 < ns && (nt = gap_rows(a, b, sd->side, def, wmin, along, tv, tcap)) < 0)
            return -1;
        int pieces = i + 1 < ns ? peel_station_pieces(a, b, def->max_poly) : 1;
        for (int q = 0; q < nt; q++) {
            if (peel_array_reserve(rows, cap, nr + 1, sizeof **rows))
                return -1;
            side_row(sd, a, b, pieces, i + 1 < ns ? (*tv)[q] : 0, &(*rows)[nr++]);
        }
        if (i + 1 >= ns)
            break;
    }
    return nr;
}

/* The length torn off each row's free edge: tear times the sheet's roll,
 * and less on a sheet narrower than its roll, tear w^2 / roll (towards a
 * sheet's point the rows are as far apart as the strip is wide, and a
 * torn row narrower still made slivers of them); so a sheet that widens
 * as the paint ages keeps more of its roll, never less (a curl never
 * sinks); deepening and shallowing no faster than TEAR_SLOPE along the
 * crack (a notch's sides at 27 degrees at most: steeper, the quads at
 * the edge sheared into slivers). */
#define TEAR_SLOPE 0.5
static void tear_rows(Row *rows, int nr)
{
    for (int r = 0; r < nr; r++) {
        double w = sheet_strip(&rows[r]), R = rows[r].roll;
        rows[r].torn = R > 0 ? rows[r].tear * fmin(R, w * w / R) : 0;
    }
    for (int pass = 0; pass < 2; pass++)
        for (int q = 1; q < nr; q++) {
            int j = pass ? nr - 1 - q : q, o = pass ? j + 1 : j - 1;
            rows[j].torn = fmin(rows[j].torn, rows[o].torn + TEAR_SLOPE * fabs(rows[j].s - rows[o].s));
        }
}

static int crack_side(PeelMesh *m, const PeelCrack *c, const PeelStations *sts, int side, const PeelCurlDef *def,
                      double width, double height, const PeelChart *stretchy, Row **rows, int *cap, double **tv,
                      int *tcap, Sink *sink)
{
    const PeelStation *st = sts->st;
    int ns = sts->n;
    Side sd = {c, side, side == 0 ? 1 : -1, st[ns - 1].s, def->theta * M_PI / 180, def, stretchy, sts->cut};
    double theta = sd.theta;
    /* a sheet takes the rows whose strip is at least wmin / 2 (a row
     * where it narrows to nothing is the opening's alone) */
    double wmin = 0.05 * def->min_width;
    int nr = side_rows(&sd, st, ns, wmin, rows, cap, tv, tcap);
    if (nr < 0)
        return -1;
    tear_rows(*rows, nr);
    /* runs of rows with a loose strip (the stations say where a curl takes
     * it, narrowing to nothing at its ends: stations.h, pass 5) */
    int i = 0;
    while (i < nr) {
        while (i < nr && !(row_strip(&(*rows)[i]) >= 0.5 * wmin))
            i++;
        if (i >= nr)
            break;
        int j = i;
        while (j < nr && row_strip(&(*rows)[j]) >= 0.5 * wmin)
            j++;
        int a = i, b = j;
        /* theta also fades towards the ends of the run, over the length
         * the curl rolls up (radius x theta; at most curl.taper), so a
         * peel rises from the surface no steeper than 45 degrees and
         * sinks back instead of standing up as a fin where the strip
         * begins. Over a length that is not the run's: faded over a third
         * of the run, a row's theta fell as its run grew longer between
         * aging frames, and its curl sank */
        double sa = (*rows)[a].s, sb = (*rows)[b - 1].s;
        double taper = fmin(def->taper, def->radius * theta);
        double sheet = peel_sheet_lift(def, c->id, side, sa, sb);
        for (int r = a; r < b; r++)
            (*rows)[r].theta = fmin(M_PI, sheet * (*rows)[r].theta *
                                              peel_run_lift(fmin((*rows)[r].s - sa, sb - (*rows)[r].s), taper,
                                                            def->square));
        if (b - a >= 2 && emit_strip(m, sink->draft, *rows + a, b - a, def, width, height))
            return -1;
        if (hand_over(m, sink, CHUNK_VERTICES))
            return -1;
        i = j;
    }
    return 0;
}

/* Builds into mesh; with a sink, hands mesh over after every crack and
 * empties it. */
static int build(const PeelSnapshot *snap, const PeelCurlDef *def, PeelMesh *mesh, Sink sk, long long *faces,
                 PeelError *err)
{
    memset(mesh, 0, sizeof *mesh);
    Row *rows = NULL;
    double *tv = NULL; /* a gap's rows */
    int cap = 0, tcap = 0, rc = 0;
    for (int i = 0; i < snap->net.n && !rc; i++) {
        const PeelCrack *c = &snap->net.cracks[i];
        const PeelStations *st = &snap->stations[i];
        if (c->n < 2 || st->n < 2)
            continue;
        /* on a chart, the paint's own lengths in surface lengths where the
         * crack runs (the map scales them back: map.h) */
        PeelCurlDef local = *def;
        if (snap->chart && st->n > 0) {
            const PeelStation *mid = &st->st[st->n / 2];
            double scale = peel_chart_scale_at(snap->chart, mid->p.x, mid->p.y);
            local.radius /= scale;
            local.thickness /= scale;
            local.offset /= scale;
        }
        for (int side = 0; side < 2 && !rc; side++)
            rc = crack_side(mesh, c, st, side, &local, snap->wrap[0] ? 0 : snap->width,
                            snap->wrap[1] ? 0 : snap->height,
                            snap->chart && snap->chart->stretch_max > PEEL_CONFORMAL ? snap->chart : NULL, &rows, &cap,
                            &tv, &tcap, &sk);
        /* and every crack's rest at its end */
        if (!rc)
            rc = hand_over(mesh, &sk, 1);
    }
    free(rows);
    free(tv);
    *faces = sk.faces + mesh->nf;
    if (rc && !sk.failed)
        peel_error_set(err, NULL, 0, "out of memory building the curls");
    return rc;
}

int peel_curl_build(const PeelSnapshot *snap, const PeelCurlDef *def, PeelMesh *mesh, PeelError *err)
{
    long long faces;
    int rc = build(snap, def, mesh, (Sink){NULL, NULL, err, 0, 0, NULL, NULL, NULL}, &faces, err);
    if (rc)
        peel_mesh_free(mesh);
    return rc;
}

int peel_curl_stream_draft(const PeelSnapshot *snap, const PeelCurlDef *def, PeelMeshSink sink, void *ctx,
                           PeelMeshSink draft, void *draft_ctx, long long *faces, PeelError *err)
{
    PeelMesh chunk, dchunk = {0};
    int rc = build(snap, def, &chunk, (Sink){sink, ctx, err, 0, 0, draft, draft_ctx, draft ? &dchunk : NULL}, faces,
                   err);
    peel_mesh_free(&chunk);
    peel_mesh_free(&dchunk);
    return rc;
}

int peel_curl_stream(const PeelSnapshot *snap, const PeelCurlDef *def, PeelMeshSink sink, void *ctx,
                     long long *faces, PeelError *err)
{
    return peel_curl_stream_draft(snap, def, sink, ctx, NULL, NULL, faces, err);
}
