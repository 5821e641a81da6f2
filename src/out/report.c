#include "out/report.h"

#include "shape/chart.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include "core/alloc.h"

static const char *end_kind(PeelEndKind k)
{
    return k == PEEL_END_FREE ? "free" : (k == PEEL_END_BOUNDARY ? "boundary" : "junction");
}

/* Peak resident memory: the kernel's high-water mark (VmHWM), which counts
 * the shared libraries' pages too; getrusage where /proc is missing. */
double peel_report_peak_rss_mb(void)
{
    FILE *f = fopen("/proc/self/status", "r");
    if (f) {
        char line[256];
        long kb = -1;
        while (fgets(line, sizeof line, f))
            if (sscanf(line, "VmHWM: %ld kB", &kb) == 1)
                break;
        fclose(f);
        if (kb >= 0)
            return kb / 1024.0;
    }
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss / 1024.0;
}

void peel_report_count(const PeelSnapshot *snap, PeelSurfaceResult *res)
{
    res->cracks = res->hairlines = res->segments = res->merged_segments = 0;
    for (int c = 0; c < snap->net.n; c++) {
        const PeelCrack *k = &snap->net.cracks[c];
        if (k->fine) {
            res->hairlines++;
            continue;
        }
        res->cracks++;
        /* as peel_network_segments and the merge count them */
        res->segments += k->n - 1;
        res->merged_segments += c < snap->merged.n ? snap->merged.cracks[c].n - 1 : 0;
    }
    /* less the vertices the hairlines' junctions split into those cracks */
    for (int c = 0; c < snap->net.n; c++)
        for (int e = 0; e < 2 && snap->net.cracks[c].fine; e++) {
            const PeelEnd *end = &snap->net.cracks[c].ends[e];
            if (end->kind != PEEL_END_JUNCTION || end->joins < 0 || end->joins >= snap->net.n)
                continue;
            const PeelCrack *b = &snap->net.cracks[end->joins];
            for (int v = 1; v + 1 < b->n && !b->fine; v++)
                if (b->split[v] && peel_v2_len(peel_v2_sub(b->pts[v], end->at)) < 1e-9) {
                    res->segments--;
                    break;
                }
        }
}

int peel_report_stats(PeelWriter *w, const void *report, PeelError *err)
{
    (void)err;
    const PeelScene *scene = ((const PeelReport *)report)->scene;
    const PeelSurfaceResult *r = ((const PeelReport *)report)->res;
    int n = scene->n_surfaces;
    long long cracks = 0, segs = 0, merged = 0, cells = 0, polys = 0, junctions = 0, detached = 0, hairlines = 0;
    double secs = 0, state = 0, loose = 0, area = 0;
    peel_writer_printf(w, "{\n  \"scene\": \"%s\",\n  \"surfaces\": [\n", scene->name);
    for (int i = 0; i < n; i++) {
        const PeelSurfaceResult *s = &r[i];
        peel_writer_printf(w,
                           "    {\"name\": \"%s\", \"cracks\": %d, \"segments\": %d, \"segments_after_merge\": %d, "
                           "\"grid_cells\": %lld, \"polygons\": %lld, \"junctions\": %d, \"detached_cells\": %d, "
                           "\"detached_share\": %.4f, \"relax_updates\": %lld, \"sim_seconds\": %.4f, \"age\": %g",
                           s->def->name, s->cracks, s->segments, s->merged_segments, s->snap.grid_cells,
                           s->polygons, s->snap.sim.junctions, s->snap.sim.detached_cells,
                           s->loose_area / (s->snap.width * s->snap.height),
                           s->snap.sim.relax_updates, s->sim_seconds, s->snap.age);
        /* the hairlines inside the cells, apart from the paper's counts;
         * named only where the scene makes them */
        if (s->def->sim.fine_cracks > 0)
            peel_writer_printf(w, ", \"hairlines\": %d", s->hairlines);
        peel_writer_printf(w, "}%s\n", i + 1 < n ? "," : "");
        hairlines += s->hairlines;
        cracks += s->cracks;
        segs += s->segments;
        merged += s->merged_segments;
        cells += s->snap.grid_cells;
        polys += s->polygons;
        junctions += s->snap.sim.junctions;
        detached += s->snap.sim.detached_cells;
        loose += s->loose_area;
        area += s->snap.width * s->snap.height;
        secs += s->sim_seconds;
        state += s->snap.state_bytes;
    }
    peel_writer_printf(w,
                       "  ],\n  \"totals\": {\"cracks\": %lld, \"segments\": %lld, \"segments_after_merge\": %lld, "
                       "\"grid_cells\": %lld, \"polygons\": %lld, \"junctions\": %lld, \"detached_cells\": %lld, "
                       "\"detached_share\": %.4f, \"sim_seconds\": %.4f, \"sim_state_mb\": %.2f, \"peak_rss_mb\": %.1f",
                       cracks, segs, merged, cells, polys, junctions, detached, area > 0 ? loose / area : 0, secs,
                       state / 1048576.0,
                       peel_report_peak_rss_mb());
    if (hairlines > 0)
        peel_writer_printf(w, ", \"hairlines\": %lld", hairlines);
    peel_writer_puts(w, "}\n}\n");
    return 0;
}

static void num_list(PeelWriter *w, const PeelCrack *c, PeelWidth which, int side, const PeelUnit *u)
{
    peel_writer_puts(w, "[");
    for (int i = 0; i + 1 < c->n; i++) {
        if (i)
            peel_writer_puts(w, ",");
        peel_writer_len(w, peel_seg_width_of(&c->segs[i], which, side), 6, u);
    }
    peel_writer_puts(w, "]");
}

/* , "key": [a, b] */
static void number_pair(PeelWriter *w, const char *key, const double v[2])
{
    peel_writer_printf(w, ", \"%s\": [", key);
    peel_writer_num(w, v[0], 6);
    peel_writer_puts(w, ", ");
    peel_writer_num(w, v[1], 6);
    peel_writer_puts(w, "]");
}

/* u on a cylinder, in [0, width) */
static double wrap_u(double u, double width)
{
    double x = fmod(u, width);
    return x < 0 ? x + width : x;
}

/* [x,y],[x,y],... in the unit; u wrapped into [0, wrap) on a cylinder
 * (wrap > 0) */
static void point_list(PeelWriter *w, const PeelVec2 *pts, int n, double wrap, const PeelUnit *u)
{
    for (int p = 0; p < n; p++) {
        peel_writer_puts(w, p ? ",[" : "[");
        peel_writer_len(w, wrap > 0 ? wrap_u(pts[p].x, wrap) : pts[p].x, 6, u);
        peel_writer_puts(w, ",");
        peel_writer_len(w, pts[p].y, 6, u);
        peel_writer_puts(w, "]");
    }
}

/* A station field per segment of the written path: the mean of its two
 * stations'. */
static void station_list(PeelWriter *w, const PeelStations *s, int adhesion, int side, const PeelUnit *u)
{
    peel_writer_puts(w, "[");
    for (int i = 0; i + 1 < s->n; i++) {
        if (i)
            peel_writer_puts(w, ",");
        const PeelStation *a = &s->st[i], *b = &s->st[i + 1];
        peel_writer_len(w, adhesion ? 0.5 * (a->wa[side] + b->wa[side]) : 0.5 * (a->wc[side] + b->wc[side]), 6, u);
    }
    peel_writer_puts(w, "]");
}

/* The cracks of one layer's network; ids (and the ids they join) from
 * `first`, "layer" said below the top. The points are the stations' (the
 * rough path the mask and the curls follow, stations.h), the widths one
 * per segment of it; a crack without stations writes its simulated path. */
static void crack_list(PeelWriter *w, const PeelNetwork *net, const PeelStations *sts, int first, int layer,
                       int more, int cyl, const PeelSurfaceDef *d, const PeelUnit *u)
{
    for (int c = 0; c < net->n; c++) {
        const PeelCrack *k = &net->cracks[c];
        const PeelStations *s = sts && sts[c].n >= 2 ? &sts[c] : NULL;
        if (layer > 1)
            peel_writer_printf(w, "  {\"id\": %d, \"layer\": %d, \"points\": [", first + k->id, layer);
        else
            peel_writer_printf(w, "  {\"id\": %d, \"points\": [", k->id);
        if (s)
            for (int p = 0; p < s->n; p++) {
                peel_writer_puts(w, p ? ",[" : "[");
                peel_writer_len(w, cyl ? wrap_u(s->st[p].p.x, d->width) : s->st[p].p.x, 6, u);
                peel_writer_puts(w, ",");
                peel_writer_len(w, s->st[p].p.y, 6, u);
                peel_writer_puts(w, "]");
            }
        else
            point_list(w, k->pts, k->n, cyl ? d->width : 0, u);
        for (int q = 0; q < 4; q++) {
            static const char *key[4] = {"],\n   \"width_left\": ", ", \"width_right\": ",
                                         ",\n   \"adhesion_left\": ", ", \"adhesion_right\": "};
            peel_writer_puts(w, key[q]);
            if (s)
                station_list(w, s, q >= 2, q % 2, u);
            else
                num_list(w, k, q >= 2 ? PEEL_WIDTH_ADHESION : PEEL_WIDTH_CRACK, q % 2, u);
        }
        peel_writer_puts(w, ",\n   \"ends\": [");
        for (int e = 0; e < 2; e++) {
            const PeelEnd *en = &k->ends[e];
            /* where the end lies on the rough path: a junction's on the
             * rough path of the crack it meets; a growing tip is free */
            PeelVec2 at = s ? s->st[e ? s->n - 1 : 0].p : en->at;
            PeelEndKind kind = s && s->cut[e] ? PEEL_END_FREE : en->kind;
            peel_writer_printf(w, "%s{\"kind\": \"%s\", \"joins\": ", e ? ", " : "", end_kind(kind));
            if (kind == PEEL_END_JUNCTION)
                peel_writer_printf(w, "%d", first + en->joins);
            else
                peel_writer_puts(w, "null");
            peel_writer_puts(w, ", \"at\": [");
            peel_writer_len(w, cyl ? wrap_u(at.x, d->width) : at.x, 6, u);
            peel_writer_puts(w, ",");
            peel_writer_len(w, at.y, 6, u);
            peel_writer_puts(w, "]}");
        }
        peel_writer_printf(w, "]}%s\n", c + 1 < net->n || more ? "," : "");
    }
}

/* One flake of a layer's (its cracks' ids from `first`). */
static void flake_entry(PeelWriter *w, const PeelFlake *k, int first, int layer, int more, int cyl,
                        const PeelSurfaceDef *d, const PeelUnit *u)
{
    peel_writer_puts(w, "  {");
    if (layer > 1)
        peel_writer_printf(w, "\"layer\": %d, ", layer);
    peel_writer_puts(w, "\"outline\": [");
    point_list(w, k->outline, k->n, cyl ? d->width : 0, u);
    peel_writer_puts(w, "],\n   \"area\": ");
    /* in the unit squared, the metres' digits with the point moved
     * twice as far, as lengths are */
    PeelUnit sq = *u;
    sq.metres = u->metres * u->metres;
    sq.exp10 = u->exp10 > 0 ? 1 : 2 * u->exp10;
    peel_writer_len(w, k->area, 9, &sq);
    peel_writer_puts(w, ", \"cracks\": [");
    for (int c = 0; c < k->n_cracks; c++)
        peel_writer_printf(w, "%s%d", c ? "," : "", first + k->cracks[c]);
    peel_writer_printf(w, "]}%s\n", more ? "," : "");
}

/* Surface d's head in cracks.json: its name, sizes, age and shape. */
static void surface_head(PeelWriter *w, const PeelSurfaceDef *d, const PeelSurfaceResult *r, const PeelUnit *u)
{
    peel_writer_printf(w, "{\"name\": \"%s\", \"width\": ", d->name);
    peel_writer_len(w, d->width, 6, u);
    peel_writer_puts(w, ", \"height\": ");
    peel_writer_len(w, d->height, 6, u);
    peel_writer_puts(w, ", \"cell_size\": ");
    peel_writer_len(w, d->cell_size, 6, u);
    peel_writer_puts(w, ", \"age\": ");
    peel_writer_num(w, r->snap.age, 6);
    /* a shaped surface names its shape (a plane's part has none) */
    if (d->shape == PEEL_SHAPE_CYLINDER || d->shape == PEEL_SHAPE_SPHERE) {
        peel_writer_printf(w, ", \"shape\": \"%s\", \"radius\": ", d->shape == PEEL_SHAPE_SPHERE ? "sphere" : "cylinder");
        peel_writer_len(w, d->radius, 6, u);
        if (d->shape == PEEL_SHAPE_CYLINDER && d->chart)
            number_pair(w, "angle", d->angle);
        if (d->shape == PEEL_SHAPE_SPHERE && (d->latitude[0] > -90 || d->latitude[1] < 90))
            number_pair(w, "latitude", d->latitude);
    } else if (d->shape == PEEL_SHAPE_MESH) {
        peel_writer_puts(w, ", \"shape\": \"mesh\", \"file\": ");
        peel_writer_json_string(w, d->mesh_file);
    } else if (d->shape == PEEL_SHAPE_BOX) {
        peel_writer_puts(w, ", \"shape\": \"box\", \"size\": [");
        for (int k = 0; k < 3; k++) {
            peel_writer_puts(w, k ? ", " : "");
            peel_writer_len(w, d->box[k], 6, u);
        }
        peel_writer_puts(w, "]");
    }
    if (d->chart) {
        /* a chart: whether its u closes round, and the range of its scale
         * (a length on the object per surface length, chart.h) */
        peel_writer_printf(w, ", \"wraps\": %s", d->chart->wrap ? "true" : "false");
        number_pair(w, "scale", (double[2]){d->chart->scale_min, d->chart->scale_max});
    }
}

/* Layer l's snapshot of r: the top one (l 0), then those below. */
static const PeelSnapshot *layer_of(const PeelSurfaceResult *r, int l)
{
    return l ? &r->snap.below[l - 1] : &r->snap;
}

/* The paint that broke off (flake.h), when some did, of every layer. */
static void flake_list(PeelWriter *w, const PeelSurfaceResult *r, int cyl, const PeelSurfaceDef *d,
                       const PeelUnit *u)
{
    int flakes = 0;
    for (int l = 0; l <= r->snap.n_below; l++)
        flakes += layer_of(r, l)->flakes.n;
    if (flakes > 0)
        peel_writer_puts(w, ",\n \"flakes\": [\n");
    int ids = 0;
    for (int l = 0, done = 0; l <= r->snap.n_below; l++) {
        const PeelSnapshot *sn = layer_of(r, l);
        for (int f = 0; f < sn->flakes.n; f++, done++)
            flake_entry(w, &sn->flakes.f[f], ids, l + 1, done + 1 < flakes, cyl, d, u);
        ids += sn->net.n;
    }
    if (flakes > 0)
        peel_writer_puts(w, " ]");
}

void peel_report_cracks_part(PeelWriter *w, const PeelScene *scene, const PeelSurfaceResult *r, int i)
{
    const PeelSurfaceDef *d = r->def;
    const PeelUnit *u = &d->unit;
    int n = scene->n_surfaces;
    surface_head(w, d, r, u);
    /* a cylinder's u runs over [0, 2 pi r): a crack across the seam is one
     * crack whose points come in at u = 0 again */
    int cyl = (d->shape == PEEL_SHAPE_CYLINDER && !d->chart) || (d->chart && d->chart->wrap);
    peel_writer_puts(w, ",\n \"cracks\": [\n");
    /* the top layer's cracks, then those of the layers below (ids go on
     * from the layer above's, and they say their layer) */
    int ids = 0, total = r->snap.net.n;
    for (int l = 0; l < r->snap.n_below; l++)
        total += r->snap.below[l].net.n;
    for (int l = 0; l <= r->snap.n_below; l++) {
        const PeelSnapshot *sn = layer_of(r, l);
        crack_list(w, &sn->net, sn->stations, ids, l + 1, ids + sn->net.n < total, cyl, d, u);
        ids += sn->net.n;
    }
    peel_writer_puts(w, " ]");
    flake_list(w, r, cyl, d, u);
    peel_writer_printf(w, "}%s\n", i + 1 < n ? "," : "");
}

/* Surface i's part: the one formatted already, or from its snapshot. */
static int part(PeelWriter *w, const PeelScene *scene, const PeelSurfaceResult *r, int i, int k,
                PeelError *err)
{
    if (r[i].part[k])
        return peel_writer_append(w, r[i].part[k], err);
    (k ? peel_report_svg_part : peel_report_cracks_part)(w, scene, &r[i], i);
    return 0;
}

int peel_report_cracks(PeelWriter *w, const void *report, PeelError *err)
{
    const PeelScene *scene = ((const PeelReport *)report)->scene;
    const PeelSurfaceResult *r = ((const PeelReport *)report)->res;
    /* "units" only for a scene not in metres (a scene in metres has none) */
    peel_writer_printf(w, "{\n\"scene\": \"%s\",\n", scene->name);
    if (scene->unit.metres != 1)
        peel_writer_printf(w, "\"units\": \"%s\",\n", scene->unit.name);
    peel_writer_puts(w, "\"surfaces\": [\n");
    for (int i = 0; i < scene->n_surfaces; i++)
        if (part(w, scene, r, i, 0, err))
            return -1;
    peel_writer_puts(w, "]\n}\n");
    return 0;
}

static void svg_point(PeelWriter *w, PeelVec2 p)
{
    peel_writer_num(w, p.x, 5);
    peel_writer_puts(w, ",");
    peel_writer_num(w, p.y, 5);
    peel_writer_puts(w, " ");
}

/* Surfaces side by side, y up, in scene units: the gap between them, the
 * whole width and height, and where surface i begins (i < 0: none). */
static double svg_layout(const PeelScene *scene, int i, double *tw, double *th, double *x0)
{
    int n = scene->n_surfaces;
    double gap = 0;
    *tw = *th = *x0 = 0;
    for (int k = 0; k < n; k++) {
        const PeelSurfaceDef *d = &scene->surfaces[k];
        gap = fmax(gap, 0.05 * fmax(d->width, d->height));
        *th = fmax(*th, d->height);
    }
    for (int k = 0; k < n; k++) {
        if (k == i)
            *x0 = *tw + (k ? gap : 0);
        *tw += scene->surfaces[k].width + (k ? gap : 0);
    }
    return gap;
}

void peel_report_svg_part(PeelWriter *w, const PeelScene *scene, const PeelSurfaceResult *r, int i)
{
    double tw, th, x0;
    svg_layout(scene, i, &tw, &th, &x0);
    const PeelSurfaceDef *d = r->def;
    peel_writer_printf(w, "<g transform=\"translate(%.6f %.6f) scale(1 -1)\">\n", x0, th);
    peel_writer_printf(w, "<rect x=\"0\" y=\"0\" width=\"%.6f\" height=\"%.6f\" fill=\"#e8e0c8\" stroke=\"#888\" stroke-width=\"%.6f\"/>\n",
                       d->width, d->height, d->cell_size * 0.2);
    const PeelNetwork *net = &r->snap.net;
    for (int c = 0; c < net->n; c++) {
        const PeelCrack *k = &net->cracks[c];
        if (k->n < 2)
            continue;
        const PeelStation *st = r->snap.stations[c].st;
        int ns = r->snap.stations[c].n;
        /* detached strips, then the opening, then the path */
        for (int pass = 0; pass < 2; pass++) {
            peel_writer_printf(w, "<polygon fill=\"%s\" points=\"", pass ? "#3a2a1a" : "#b9a27c");
            for (int s = 0; s < ns; s++) {
                double o = pass ? st[s].wc[0] : st[s].outer[0];
                svg_point(w, peel_v2_add(st[s].p, peel_v2_scale(st[s].n, o)));
            }
            for (int s = ns - 1; s >= 0; s--) {
                double o = pass ? st[s].wc[1] : st[s].outer[1];
                svg_point(w, peel_v2_sub(st[s].p, peel_v2_scale(st[s].n, o)));
            }
            peel_writer_puts(w, "\"/>\n");
        }
        peel_writer_printf(w, "<polyline fill=\"none\" stroke=\"#000\" stroke-width=\"%.6f\" points=\"", d->cell_size * 0.15);
        for (int p = 0; p < ns; p++)
            svg_point(w, st[p].p);
        peel_writer_puts(w, "\"/>\n");
    }
    peel_writer_puts(w, "</g>\n");
}

int peel_report_svg(PeelWriter *w, const void *report, PeelError *err)
{
    const PeelScene *scene = ((const PeelReport *)report)->scene;
    const PeelSurfaceResult *r = ((const PeelReport *)report)->res;
    double tw, th, x0;
    svg_layout(scene, -1, &tw, &th, &x0);
    double px = 1600 / fmax(tw, 1e-9);
    peel_writer_printf(w,
                       "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
                       "viewBox=\"0 0 %.6f %.6f\">\n<title>peel: %s</title>\n",
                       tw * px, th * px, tw, th, scene->name);
    for (int i = 0; i < scene->n_surfaces; i++)
        if (part(w, scene, r, i, 1, err))
            return -1;
    peel_writer_puts(w, "</svg>\n");
    return 0;
}
