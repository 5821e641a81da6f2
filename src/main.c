/* build/peel: reads a scene, simulates every surface, writes the outputs.
 * The only file that wires the modules together. */
#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "peel/base.h"
#include "peel/curl.h"
#include "peel/debug.h"
#include "peel/grid.h"
#include "peel/image.h"
#include "peel/mask.h"
#include "peel/merge.h"
#include "peel/pov.h"
#include "peel/report.h"
#include "peel/scene.h"
#include "peel/sim.h"
#include "peel/writer.h"
#include "alloc.h"

static volatile sig_atomic_t interrupted;
/* surfaces are simulated on several threads; they share the output list
 * and the terminal */
static pthread_mutex_t lock = PTHREAD_MUTEX_INITIALIZER;

static void on_signal(int sig)
{
    (void)sig;
    interrupted = 1;
}

static void usage(FILE *f)
{
    fprintf(f,
            "usage: peel SCENE [options]\n"
            "Simulates paint cracking and peeling on the surfaces of SCENE and writes\n"
            "POV-Ray declarations, crack masks and reports.\n\n"
            "options:\n"
            "  --out DIR          write into DIR (default build/NAME)\n"
            "  --seed N           add N to every surface's seed\n"
            "  --set KEY=VALUE    override a scene parameter on every surface\n"
            "  --set SURFACE:KEY=VALUE   ... or on one surface (repeatable)\n"
            "  --print-scene      print the scene as read, every default filled in, and exit\n"
            "  --check            read and validate the scene (and its textures), write nothing\n"
            "  --debug            also write pictures of the fields (NAME_SURFACE_*.png)\n"
            "  --max-memory MB    refuse surfaces needing more (default 8192)\n"
            "  --threads N        surfaces simulated at once (default: the processors)\n"
            "  --quiet            no progress line\n"
            "  --help, --version\n\n"
            "writes into DIR: NAME.inc, NAME_SURFACE_mask.png, stats.json, cracks.json,\n"
            "cracks.svg. Exit status: 0 done, 1 bad input or failure, 2 bad usage.\n");
}

typedef struct {
    int tty;
    int count;        /* surfaces */
    int done;         /* surfaces finished */
    long long cracks; /* cracks of the finished surfaces */
    struct timespec last;
} Progress;

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

typedef struct {
    Progress *pg;
    const char *surface;
} SurfaceProgress;

static int progress(void *user, int cracks, int max_cracks)
{
    SurfaceProgress *sp = user;
    Progress *p = sp->pg;
    if (interrupted)
        return 1;
    if (!p->tty)
        return 0;
    pthread_mutex_lock(&lock);
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    double dt = (t.tv_sec - p->last.tv_sec) + (t.tv_nsec - p->last.tv_nsec) * 1e-9;
    if (dt >= 0.1) {
        p->last = t;
        fprintf(stderr, "\rpeel: %d/%d surfaces done; %s: %d cracks (at most %d)   ", p->done, p->count,
                sp->surface, cracks, max_cracks);
    }
    pthread_mutex_unlock(&lock);
    return 0;
}

/* Peak resident memory: the kernel's high-water mark (VmHWM), which counts
 * the shared libraries' pages too; getrusage where /proc is missing. */
static double peak_rss_mb(void)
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

static int make_dirs(const char *path, PeelError *err)
{
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *p = buf + 1;; p++) {
        if (*p == '/' || *p == 0) {
            char c = *p;
            *p = 0;
            if (mkdir(buf, 0777) != 0 && errno != EEXIST) {
                peel_error_set(err, buf, 0, "cannot create folder: %s", strerror(errno));
                return -1;
            }
            *p = c;
            if (!c)
                break;
        }
    }
    struct stat st;
    if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode)) {
        peel_error_set(err, path, 0, "not a folder");
        return -1;
    }
    return 0;
}

static int write_text(PeelOutputs *o, const char *dir, const char *file,
                      void (*fn)(PeelWriter *, const PeelScene *, const PeelSurfaceResult *, int),
                      const PeelScene *scene, const PeelSurfaceResult *r, int n, PeelError *err)
{
    char final[4096], tmp[4096];
    snprintf(final, sizeof final, "%s/%s", dir, file);
    if (peel_outputs_add(o, final, tmp, sizeof tmp)) {
        peel_error_set(err, NULL, 0, "out of memory");
        return -1;
    }
    PeelWriter *w = malloc(sizeof *w);
    if (!w) {
        peel_error_set(err, NULL, 0, "out of memory");
        return -1;
    }
    int rc = peel_writer_open(w, tmp, err);
    if (!rc) {
        fn(w, scene, r, n);
        rc = peel_writer_close(w, final, err);
    }
    free(w);
    return rc;
}

static void stats_writer(PeelWriter *w, const PeelScene *s, const PeelSurfaceResult *r, int n)
{
    peel_report_stats(w, s, r, n, peak_rss_mb());
}

/* Registers final as an output and writes the picture to its temporary
 * name: 16-bit grey (channels 1) or 8-bit RGB (3). */
static int write_picture(PeelOutputs *o, const char *final, int w, int h, int channels,
                         const void *px, PeelError *err)
{
    char tmp[4096], msg[512];
    pthread_mutex_lock(&lock);
    int added = peel_outputs_add(o, final, tmp, sizeof tmp);
    pthread_mutex_unlock(&lock);
    if (added) {
        peel_error_set(err, NULL, 0, "out of memory");
        return -1;
    }
    int rc = channels == 1 ? peel_image_write_gray16(tmp, w, h, px, msg, sizeof msg)
                           : peel_image_write_rgb8(tmp, w, h, px, msg, sizeof msg);
    if (rc)
        peel_error_set(err, NULL, 0, "%s", msg);
    return rc;
}

/* Simulates one surface and writes its mask (and debug pictures). */
static int run_surface(const PeelScene *scene, int index, const char *dir, int debug, Progress *pg,
                       PeelOutputs *outs, PeelSurfaceResult *r, PeelPovCurls *curls, PeelError *err)
{
    const PeelSurfaceDef *def = &scene->surfaces[index];
    r->def = def;
    peel_network_init(&r->net);
    PeelGrid *grid = NULL;
    float *ratio = NULL;
    uint16_t *mask = NULL;
    int rc = -1;
    if (peel_grid_create(def, scene->path, &grid, err))
        return -1;
    r->grid_cells = (long long)grid->nx * grid->ny;
    r->state_bytes = (double)r->grid_cells * sizeof(PeelCell) + (grid->sc ? r->grid_cells * 16.0 : 0) +
                     2.0 * sizeof(float) * 2 * grid->nleaf;
    if (debug && !(ratio = peel_debug_ratio_snapshot(grid))) {
        peel_error_set(err, NULL, 0, "out of memory");
        goto done;
    }
    SurfaceProgress sp = {pg, def->name};
    double t0 = now();
    if (peel_sim_run(grid, def, &r->net, &r->sim, progress, &sp, err))
        goto done;
    r->sim_seconds = now() - t0;
    for (int i = 0; i < r->net.n; i++)
        r->state_bytes += r->net.cracks[i].n * (sizeof(PeelVec2) + sizeof(PeelSeg) + 1.0);
    if (peel_merge(&r->net, grid, def, &r->merged, err))
        goto done;
    if (!debug) { /* what follows needs only the network: a lower peak */
        peel_grid_destroy(grid);
        grid = NULL;
    }
    /* the curls go to scratch writers as they are made (pov.h) */
    if (peel_pov_curls_open(curls, dir, err) ||
        peel_curl_stream(&r->net, &r->merged, def, peel_pov_curls_add, curls, &r->polygons, err))
        goto done;
    mask = malloc(sizeof *mask * (size_t)def->mask_width * def->mask_height);
    if (!mask) {
        peel_error_set(err, NULL, 0, "out of memory for a mask of %d x %d", def->mask_width,
                       def->mask_height);
        goto done;
    }
    if (peel_mask_render(&r->net, &r->merged, def, mask, err))
        goto done;
    char path[4096];
    snprintf(path, sizeof path, "%s/%s_%s_mask.png", dir, scene->name, def->name);
    if (write_picture(outs, path, def->mask_width, def->mask_height, 1, mask, err))
        goto done;
    if (debug) {
        int scale = (int)fmax(1, ceil(512.0 / fmax(grid->nx, grid->ny))), w, h;
        static const char *names[] = {"ratio", "deformation", "shear", "detached"};
        for (int k = 0; k < 4; k++) {
            snprintf(path, sizeof path, "%s/%s_%s_%s.png", dir, scene->name, def->name, names[k]);
            uint8_t *px = k == 0 ? peel_debug_ratio_picture(grid, ratio, scale, &w, &h)
                                 : peel_debug_picture(grid, (PeelDebugKind)k, scale, &w, &h);
            if (!px) {
                peel_error_set(err, NULL, 0, "out of memory for a debug picture");
                goto done;
            }
            int bad = write_picture(outs, path, w, h, 3, px, err);
            free(px);
            if (bad)
                goto done;
        }
    }
    rc = 0;
    pthread_mutex_lock(&lock);
    pg->done++;
    pthread_mutex_unlock(&lock);
done:
    free(mask);
    free(ratio);
    peel_grid_destroy(grid);
    return rc;
}

/* Surfaces are independent (each has its own grid and seed), so they are
 * simulated on several threads with results identical to one thread; a
 * failure reports the first failing surface in scene order. */
typedef struct {
    const PeelScene *scene;
    const char *dir;
    int debug;
    Progress *pg;
    PeelOutputs *outs;
    PeelSurfaceResult *res;
    PeelPovCurls *curls;
    PeelError *errs;
    int *failed;   /* per surface */
    int next;
    int stop;
} Work;

static void *worker(void *arg)
{
    Work *w = arg;
    for (;;) {
        pthread_mutex_lock(&lock);
        int i = w->stop ? w->scene->n_surfaces : w->next++;
        pthread_mutex_unlock(&lock);
        if (i >= w->scene->n_surfaces)
            return NULL;
        if (run_surface(w->scene, i, w->dir, w->debug, w->pg, w->outs, &w->res[i], &w->curls[i], &w->errs[i])) {
            pthread_mutex_lock(&lock);
            w->failed[i] = 1;
            w->stop = 1;
            pthread_mutex_unlock(&lock);
        }
    }
}

static int run_all(Work *w, int threads, PeelError *err)
{
    int n = w->scene->n_surfaces;
    if (threads > n)
        threads = n;
    pthread_t tid[64];
    int started = 0;
    for (int t = 1; t < threads && t < 64; t++)
        if (pthread_create(&tid[started], NULL, worker, w) == 0)
            started++;
    worker(w);
    for (int t = 0; t < started; t++)
        pthread_join(tid[t], NULL);
    for (int i = 0; i < n; i++)
        if (w->failed[i]) {
            *err = w->errs[i];
            return -1;
        }
    return 0;
}

static int write_inc(PeelOutputs *o, const char *dir, const PeelScene *scene,
                     const PeelSurfaceResult *r, PeelPovCurls *curls, int n, PeelError *err)
{
    char final[4096], tmp[4096];
    snprintf(final, sizeof final, "%s/%s.inc", dir, scene->name);
    if (peel_outputs_add(o, final, tmp, sizeof tmp)) {
        peel_error_set(err, NULL, 0, "out of memory");
        return -1;
    }
    PeelWriter *w = malloc(sizeof *w);
    if (!w || peel_writer_open(w, tmp, err)) {
        if (!w)
            peel_error_set(err, NULL, 0, "out of memory");
        free(w);
        return -1;
    }
    peel_pov_begin(w, scene);
    int rc = 0;
    for (int i = 0; i < n && !rc; i++) {
        char mask[512];
        snprintf(mask, sizeof mask, "%s_%s_mask.png", scene->name, r[i].def->name);
        rc = peel_pov_surface(w, scene, r[i].def, mask, &curls[i], err);
    }
    if (peel_writer_close(w, final, err))
        rc = -1;
    free(w);
    return rc;
}

int main(int argc, char **argv)
{
    const char *scene_path = NULL, *out_dir = NULL;
    int quiet = 0, print_scene = 0, check = 0, debug = 0;
    long threads = sysconf(_SC_NPROCESSORS_ONLN);
    if (threads < 1)
        threads = 1;
    PeelSceneOptions opt = peel_scene_options_default();
    const char **sets = calloc((size_t)argc, sizeof *sets);
    if (!sets) {
        fprintf(stderr, "peel: out of memory\n");
        return 1;
    }
    opt.sets = sets;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int has_next = i + 1 < argc;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            usage(stdout);
            free(sets);
            return 0;
        } else if (!strcmp(a, "--version")) {
            printf("peel %s\n", PEEL_VERSION);
            free(sets);
            return 0;
        } else if (!strcmp(a, "--out") && has_next) {
            out_dir = argv[++i];
        } else if (!strcmp(a, "--seed") && has_next) {
            char *end;
            errno = 0;
            long long v = strtoll(argv[++i], &end, 10);
            if (*end || errno || v < 0 || v > 4294967295LL) {
                fprintf(stderr, "peel: --seed wants a whole number from 0 to 4294967295, not '%s'\n", argv[i]);
                free(sets);
                return 2;
            }
            opt.seed = v;
            opt.has_seed = 1;
        } else if (!strcmp(a, "--set") && has_next) {
            sets[opt.n_sets++] = argv[++i];
        } else if (!strcmp(a, "--max-memory") && has_next) {
            char *end;
            opt.max_memory_mb = strtod(argv[++i], &end);
            if (*end || !(opt.max_memory_mb > 0)) {
                fprintf(stderr, "peel: --max-memory wants a positive number of MB\n");
                free(sets);
                return 2;
            }
        } else if (!strcmp(a, "--threads") && has_next) {
            char *end;
            threads = strtol(argv[++i], &end, 10);
            if (*end || threads < 1 || threads > 64) {
                fprintf(stderr, "peel: --threads wants a number from 1 to 64\n");
                free(sets);
                return 2;
            }
        } else if (!strcmp(a, "--quiet") || !strcmp(a, "-q")) {
            quiet = 1;
        } else if (!strcmp(a, "--print-scene")) {
            print_scene = 1;
        } else if (!strcmp(a, "--check")) {
            check = 1;
        } else if (!strcmp(a, "--debug")) {
            debug = 1;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "peel: unknown option or missing value: '%s' (see peel --help)\n", a);
            free(sets);
            return 2;
        } else if (!scene_path) {
            scene_path = a;
        } else {
            fprintf(stderr, "peel: one scene at a time ('%s' and '%s')\n", scene_path, a);
            free(sets);
            return 2;
        }
    }
    if (!scene_path) {
        usage(stderr);
        free(sets);
        return 2;
    }
    opt.load_textures = !print_scene;
    PeelScene scene;
    PeelError err = {{0}};
    if (peel_scene_load(scene_path, &opt, &scene, &err)) {
        fprintf(stderr, "peel: %s\n", err.msg);
        free(sets);
        return 1;
    }
    free(sets);
    if (print_scene || check) {
        if (print_scene)
            peel_scene_print(&scene, stdout);
        peel_scene_free(&scene);
        return 0;
    }
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    /* a surface whose curls pass PEEL_SCRATCH_MEMORY keeps four scratch
     * files open until NAME.inc is written: allow as many as the system
     * lets this process have */
    struct rlimit files;
    if (getrlimit(RLIMIT_NOFILE, &files) == 0 && files.rlim_cur < files.rlim_max) {
        files.rlim_cur = files.rlim_max;
        setrlimit(RLIMIT_NOFILE, &files);
    }
    char dir[4096];
    if (out_dir)
        snprintf(dir, sizeof dir, "%s", out_dir);
    else
        snprintf(dir, sizeof dir, "build/%s", scene.name);
    int rc = 1;
    PeelOutputs outs = {0};
    PeelSurfaceResult *res = calloc((size_t)scene.n_surfaces, sizeof *res);
    PeelPovCurls *curls = calloc((size_t)scene.n_surfaces, sizeof *curls);
    Progress pg = {isatty(2) && !quiet, scene.n_surfaces, 0, 0, {0, 0}};
    if (!res || !curls) {
        peel_error_set(&err, NULL, 0, "out of memory");
        goto out;
    }
    if (make_dirs(dir, &err))
        goto out;
    {
        PeelError *errs = calloc((size_t)scene.n_surfaces, sizeof *errs);
        int *failed = calloc((size_t)scene.n_surfaces, sizeof *failed);
        if (!errs || !failed) {
            free(errs);
            free(failed);
            peel_error_set(&err, NULL, 0, "out of memory");
            goto out;
        }
        Work work = {&scene, dir, debug, &pg, &outs, res, curls, errs, failed, 0, 0};
        int bad = run_all(&work, (int)threads, &err);
        free(errs);
        free(failed);
        if (bad)
            goto out;
    }
    if (interrupted) {
        peel_error_set(&err, NULL, 0, "interrupted");
        goto out;
    }
    if (write_inc(&outs, dir, &scene, res, curls, scene.n_surfaces, &err) ||
        write_text(&outs, dir, "cracks.json", peel_report_cracks, &scene, res, scene.n_surfaces, &err) ||
        write_text(&outs, dir, "cracks.svg", peel_report_svg, &scene, res, scene.n_surfaces, &err) ||
        write_text(&outs, dir, "stats.json", stats_writer, &scene, res, scene.n_surfaces, &err))
        goto out;
    if (interrupted) {
        peel_error_set(&err, NULL, 0, "interrupted");
        goto out;
    }
    if (peel_outputs_commit(&outs, &err))
        goto out;
    rc = 0;
    if (pg.tty)
        fprintf(stderr, "\r\033[K");
    if (!quiet) {
        long long cracks = 0, polys = 0;
        for (int i = 0; i < scene.n_surfaces; i++) {
            cracks += res[i].net.n;
            polys += res[i].polygons;
        }
        fprintf(stderr, "peel: %s: %d surface(s), %lld cracks, %lld curl triangles -> %s/\n",
                scene.name, scene.n_surfaces, cracks, polys, dir);
    }
out:
    if (rc) {
        peel_outputs_abort(&outs);
        if (pg.tty)
            fprintf(stderr, "\r\033[K");
        fprintf(stderr, "peel: %s\n", err.msg);
    }
    for (int i = 0; res && i < scene.n_surfaces; i++) {
        peel_network_free(&res[i].net);
        peel_merged_free(&res[i].merged);
    }
    for (int i = 0; curls && i < scene.n_surfaces; i++)
        peel_pov_curls_close(&curls[i]);
    free(res);
    free(curls);
    peel_scene_free(&scene);
    return rc;
}
