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
    int cracks, merged_segments; /* kept when the paths are freed */
    double loose_area;           /* peel_network_loose_area, kept so too */
} PeelSurfaceResult;

/* A run: its scene and what each surface came to. */
typedef struct PeelReport {
    const PeelScene *scene;
    const PeelSurfaceResult *res;  /* scene->n_surfaces */
} PeelReport;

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
