/* What a run tells: stats.json (Table 2's figures), cracks.json (the
 * network for scripts) and cracks.svg (a quick look). */
#ifndef PEEL_REPORT_H
#define PEEL_REPORT_H

#include "peel/scene.h"
#include "peel/surface.h"
#include "peel/writer.h"

typedef struct PeelSurfaceResult {
    const PeelSurfaceDef *def;
    PeelSnapshot snap;   /* what the surface came to */
    long long polygons;  /* curl triangles */
    double sim_seconds;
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
/* The process's peak resident memory so far, in MB. */
double peel_report_peak_rss_mb(void);

#endif
