/* What a run tells: stats.json (Table 2's figures), cracks.json (the
 * network for scripts) and cracks.svg (a quick look). */
#ifndef PEEL_REPORT_H
#define PEEL_REPORT_H

#include "scene/scene.h"
#include "strip/surface.h"
#include "io/writer.h"

typedef struct PeelSurfaceResult {
    const PeelSurfaceDef *def;
    PeelSnapshot snap;   /* what the surface came to */
    long long polygons;  /* curl triangles */
    double sim_seconds;
    /* a run that streams (run.c) formats the surface's share of
     * cracks.json and cracks.svg as soon as the surface is done, into these
     * scratch writers, and frees the snapshot's paths; the writers below
     * then copy them. NULL: formatted from snap. */
    PeelWriter *part[2];
    /* kept when the paths are freed (peel_report_count): the cracks of
     * the first two generations (the paper's Table 2 counts), their
     * merged segments, the loose area (peel_network_loose_area), their
     * segments, and the hairlines inside the cells apart */
    int cracks, merged_segments;
    double loose_area;
    int segments, hairlines;
} PeelSurfaceResult;

/* A run: its scene and what each surface came to. */
typedef struct PeelReport {
    const PeelScene *scene;
    const PeelSurfaceResult *res;  /* scene->n_surfaces */
} PeelReport;

/* The snapshot's cracks into res's counts: the hairlines (sim.fine_cracks)
 * apart, and the segments their junctions split into older cracks, so
 * that the counts stay the paper's (Table 2: cracks that open). */
void peel_report_count(const PeelSnapshot *snap, PeelSurfaceResult *res);

/* PeelWriteFns (writer.h) of a const PeelReport *: they always return 0. */
int peel_report_stats(PeelWriter *w, const void *report, PeelError *err);
int peel_report_cracks(PeelWriter *w, const void *report, PeelError *err);
int peel_report_svg(PeelWriter *w, const void *report, PeelError *err);
/* Surface i's share of cracks.json (part 0) and cracks.svg (part 1), as
 * the writers above put it, of a report of scene's surfaces: for a run
 * that formats each surface as it is done. */
void peel_report_cracks_part(PeelWriter *w, const PeelScene *scene, const PeelSurfaceResult *r, int i);
void peel_report_svg_part(PeelWriter *w, const PeelScene *scene, const PeelSurfaceResult *r, int i);
/* The process's peak resident memory so far, in MB. */
double peel_report_peak_rss_mb(void);

#endif
