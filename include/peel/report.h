/* What a run tells: stats.json (Table 2's figures), cracks.json (the
 * network for scripts) and cracks.svg (a quick look). */
#ifndef PEEL_REPORT_H
#define PEEL_REPORT_H

#include "peel/crack.h"
#include "peel/merge.h"
#include "peel/scene.h"
#include "peel/sim.h"
#include "peel/writer.h"

typedef struct PeelSurfaceResult {
    const PeelSurfaceDef *def;
    PeelNetwork net;
    PeelMerged merged;
    long long polygons;  /* curl triangles */
    PeelSimStats sim;
    long long grid_cells;
    double sim_seconds;
    double state_bytes;  /* the simulation's own state: grid and network */
} PeelSurfaceResult;

void peel_report_stats(PeelWriter *w, const PeelScene *scene, const PeelSurfaceResult *r,
                       int n, double peak_rss_mb);
void peel_report_cracks(PeelWriter *w, const PeelScene *scene, const PeelSurfaceResult *r, int n);
void peel_report_svg(PeelWriter *w, const PeelScene *scene, const PeelSurfaceResult *r, int n);

#endif
