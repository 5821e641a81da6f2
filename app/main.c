/* build/peel: reads the arguments, schedules the run's pieces on the
 * processors (the library starts no threads) and commits the outputs;
 * everything else is library calls (run.h). */
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "peel/peel.h"
#include "pool.h"

static volatile sig_atomic_t interrupted;
static void on_signal(int sig) { (void)sig, interrupted = 1; }
static int stop_requested(void *user) { return (void)user, interrupted; }

static const char usage_text[] =
    "usage: peel SCENE [options]\n"
    "Simulates paint cracking and peeling on the surfaces of SCENE and writes\n"
    "POV-Ray declarations, crack masks and reports (SCENE -: read from standard input).\n\n"
    "options:\n"
    "  --out DIR          write into DIR (default build/NAME)\n"
    "  --seed N           add N to every surface's seed\n"
    "  --set KEY=VALUE    override a scene parameter on every surface\n"
    "  --set SURFACE:KEY=VALUE   ... or on one surface (repeatable); layers.N.KEY\n"
    "                     for paint layer N of a surface with layers (1 the top)\n"
    "  --prefix NAME      name the outputs and POV-Ray identifiers NAME instead of\n"
    "                     the scene's name (two simulations of a scene in one .pov)\n"
    "  --print-scene      print the scene as read, every default filled in, and exit\n"
    "  --check            read and validate the scene (and its textures), write nothing\n"
    "  --debug            also write pictures of the fields (NAME_SURFACE_*.png)\n"
    "  --export LIST      also write, of the final state (comma-separated, or all):\n"
    "                     obj (NAME_SURFACE_curls.obj), height, normal, distance,\n"
    "                     state (NAME_SURFACE_KIND.png)\n"
    "  --frames N         also write N frames of the aging, one simulation going\n"
    "                     through them: DIR/frames/0001 ... and DIR/frames.inc\n"
    "  --max-memory MB    refuse surfaces and runs needing more (default 8192)\n"
    "  --max-output MB    stop when the run's outputs (all frames' together) would\n"
    "                     need more disk (default: the output folder's free space)\n"
    "  --threads N        threads at most (default: the processors)\n"
    "  --quiet            no progress line\n"
    "  --help, --version\n\n"
    "writes into DIR: NAME.inc (which includes NAME_curls.inc), NAME_draft.inc (its\n"
    "names, lighter curls in it, for a draft's render), NAME_SURFACE_mask.png\n"
    "(and NAME_SURFACE_mask_K.png for layer K >= 2 of a surface with `layers`),\n"
    "stats.json, cracks.json, cracks.svg. Exit status: 0 done (warnings say what\n"
    "is likely a mistake), 1 bad input or failure, 2 bad usage.\n";

typedef struct {
    const char *scene_path, *out_dir;
    int quiet, print_scene, check, debug, finished; /* finished: --help or --version */
    int exports;                                    /* PEEL_EXPORT_* */
    long threads, frames;
    double max_output_mb;
    PeelSceneOptions scene;
} Options;

/* An argument as a message shows it: control characters escaped. */
/* An error, each of its lines as a message of its own (a scene's errors
 * are one a line). */
static void print_error(const char *msg)
{
    for (const char *nl; (nl = strchr(msg, '\n')); msg = nl + 1)
        fprintf(stderr, "peel: %.*s\n", (int)(nl - msg), msg);
    fprintf(stderr, "peel: %s\n", msg);
}

static const char *shown(const char *arg, char *buf, size_t n)
{
    peel_printable(arg, buf, n);
    return buf;
}

static int bad_usage(const char *msg, const char *arg)
{
    char a[256];
    fprintf(stderr, "peel: %s%s%s\n", msg, arg ? shown(arg, a, sizeof a) : "", arg ? "' (see peel --help)" : "");
    return 2;
}

/* Sets the switch named a; 0 when a names none. */
static int flag(Options *o, const char *a)
{
    int *flags[] = {&o->quiet, &o->quiet, &o->print_scene, &o->check, &o->debug};
    const char *names[] = {"--quiet", "-q", "--print-scene", "--check", "--debug"};
    for (int k = 0; k < 5; k++)
        if (!strcmp(a, names[k]))
            return *flags[k] = 1;
    return 0;
}

/* --help or --version: printed, o->finished set; 0, or 1 when standard
 * output could not be written. */
static int print_info(Options *o, const char *a)
{
    if (!strcmp(a, "--version"))
        printf("peel %s\n", peel_version());
    else
        fputs(usage_text, stdout);
    o->finished = 1;
    if (fflush(stdout) || ferror(stdout))
        return fprintf(stderr, "peel: cannot write to standard output: %s\n", strerror(errno)), 1;
    return 0;
}

/* The options that take a value: 0 when a is one of them and v is good,
 * 2 (bad usage, message printed) when v is not, -1 when a is none of them. */
static int valued(Options *o, const char *a, const char *v, const char **sets)
{
    char buf[256], *end = NULL;
    errno = 0;
    if (!strcmp(a, "--out")) {
        o->out_dir = v;
        if (!v[0] || strlen(v) > 4000)
            return bad_usage("--out wants a folder name of 1 to 4000 characters", NULL);
    } else if (!strcmp(a, "--seed")) {
        long long s = strtoll(v, &end, 10);
        if (*end || errno || s < 0 || s > 4294967295LL)
            return fprintf(stderr, "peel: --seed wants a whole number from 0 to 4294967295, not '%s'\n",
                           shown(v, buf, sizeof buf)), 2;
        o->scene.seed = s;
        o->scene.has_seed = 1;
    } else if (!strcmp(a, "--set")) {
        sets[o->scene.n_sets++] = v;
    } else if (!strcmp(a, "--prefix")) {
        o->scene.prefix = v;
        if (!peel_name_is_valid(v))
            return fprintf(stderr, "peel: --prefix '%s' must be an identifier (a letter, then letters, digits or _; at most 40)\n",
                           shown(v, buf, sizeof buf)), 2;
    } else if (!strcmp(a, "--export")) {
        if (!peel_export_parse(v, &o->exports, buf, sizeof buf))
            return fprintf(stderr, "peel: %s\n", buf), 2;
    } else if (!strcmp(a, "--max-memory")) {
        o->scene.max_memory_mb = strtod(v, &end);
        if (*end || !(o->scene.max_memory_mb > 0))
            return bad_usage("--max-memory wants a positive number of MB", NULL);
    } else if (!strcmp(a, "--max-output")) {
        o->max_output_mb = strtod(v, &end);
        if (*end || !(o->max_output_mb > 0) || !isfinite(o->max_output_mb))
            return bad_usage("--max-output wants a positive number of MB", NULL);
    } else if (!strcmp(a, "--frames")) {
        o->frames = strtol(v, &end, 10);
        if (*end || errno || o->frames < 1 || o->frames > 9999)
            return bad_usage("--frames wants a number from 1 to 9999", NULL);
    } else if (!strcmp(a, "--threads")) {
        o->threads = strtol(v, &end, 10);
        if (*end || o->threads < 1 || o->threads > 64)
            return bad_usage("--threads wants a number from 1 to 64", NULL);
    } else {
        return -1;
    }
    return 0;
}

/* Fills o from the command line; 0, or 2 (bad usage, message printed), or
 * 1 when --help or --version could not be written. */
static int parse_args(int argc, char **argv, Options *o, const char **sets)
{
    char buf[256], buf2[256];
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        int rc = i + 1 < argc ? valued(o, a, argv[i + 1], sets) : -1;
        if (rc >= 0) {
            if (rc)
                return rc;
            i++;
        } else if (!strcmp(a, "--help") || !strcmp(a, "-h") || !strcmp(a, "--version")) {
            return print_info(o, a);
        } else if (flag(o, a)) {
            continue;
        } else if (a[0] == '-' && a[1]) {
            return bad_usage("unknown option or missing value: '", a);
        } else if (o->scene_path) {
            return fprintf(stderr, "peel: one scene at a time ('%s' and '%s')\n",
                           shown(o->scene_path, buf, sizeof buf), shown(a, buf2, sizeof buf2)), 2;
        } else {
            o->scene_path = a;
        }
    }
    if (!o->scene_path)
        return fputs(usage_text, stderr), 2;
    o->scene.load_textures = !o->print_scene;
    o->scene.threads = (int)o->threads;
    return 0;
}

/* Runs a loaded scene into its folder and commits; the exit status. */
static int simulate(const Options *o, const PeelScene *scene)
{
    char dir[4096];
    snprintf(dir, sizeof dir, o->out_dir ? "%s" : "build/%s", o->out_dir ? o->out_dir : peel_scene_name(scene));
    Pool pool = {.tty = isatty(2) && !o->quiet};
    pthread_mutex_init(&pool.lock, NULL);
    PeelRunDef def = {scene, dir, o->debug, (int)o->threads, (int)o->frames, o->max_output_mb, o->exports,
                      stop_requested, pool.tty ? pool_progress : NULL, &pool};
    PeelError err = {{0}};
    int rc = 1;
    if (!peel_run_create(&def, &pool.run, &err)) {
        pool_schedule(&pool, (int)o->threads);
        rc = peel_run_commit(pool.run, &err) ? 1 : 0;
    }
    if (pool.tty)
        fprintf(stderr, "\r\033[K");
    if (rc)
        print_error(err.msg);
    long long cracks = 0, triangles = 0;
    if (!rc)
        peel_run_totals(pool.run, &cracks, &triangles);
    /* a scene that made no crack at all: not an error (the outputs are
     * written) but a warning, even with --quiet; a surface left intact
     * among cracked ones is the scene's business */
    for (int i = 0; !rc && cracks == 0 && i < peel_scene_surfaces(scene); i++) {
        double ratio;
        /* no ratio at all (-1): every cell is near the border, none where a crack may start */
        if (peel_run_uncracked(pool.run, i, &ratio) && ratio < 0)
            fprintf(stderr,
                    "peel: warning: surface '%s' made no crack: it has no cell where a crack may start (every cell is "
                    "near its border: give it more cells, a smaller cell_size)\n",
                    peel_surface_def_name(peel_scene_surface(scene, i)));
        else if (peel_run_uncracked(pool.run, i, &ratio))
            fprintf(stderr,
                    "peel: warning: surface '%s' made no crack: its largest stress / break strength ratio is %.3g, "
                    "and a crack needs more than 1 (raise paint.stress or lower paint.strength_break)\n",
                    peel_surface_def_name(peel_scene_surface(scene, i)), ratio);
    }
    if (!rc && !o->quiet) {
        fprintf(stderr, "peel: %s: %d surface(s), %lld cracks, %lld curl triangles -> %s/%s\n", peel_scene_name(scene),
                peel_scene_surfaces(scene), cracks, triangles, dir, o->frames ? " (and frames/, frames.inc)" : "");
    }
    peel_run_destroy(pool.run);
    pthread_mutex_destroy(&pool.lock);
    return rc;
}

int main(int argc, char **argv)
{
    Options o = {.threads = sysconf(_SC_NPROCESSORS_ONLN), .scene = peel_scene_options_default()};
    const char **sets = calloc((size_t)argc, sizeof *sets);
    if (!sets)
        return fprintf(stderr, "peel: out of memory\n"), 1;
    o.scene.sets = sets;
    o.threads = o.threads < 1 ? 1 : o.threads;
    int rc = parse_args(argc, argv, &o, sets);
    PeelScene *scene = NULL;
    PeelError err = {{0}};
    if (rc || o.finished || peel_scene_load(o.scene_path, &o.scene, &scene, &err)) {
        free(sets);
        return rc || o.finished ? rc : (print_error(err.msg), 1);
    }
    free(sets);
    for (int i = 0; i < peel_scene_warnings(scene); i++)
        fprintf(stderr, "peel: warning: %s: %s\n", strcmp(o.scene_path, "-") ? o.scene_path : "stdin",
                peel_scene_warning(scene, i));
    if (o.print_scene) {
        peel_scene_print(scene, stdout);
        if (fflush(stdout) || ferror(stdout))
            rc = (fprintf(stderr, "peel: cannot write the scene to standard output: %s\n", strerror(errno)), 1);
    }
    if (!o.print_scene && !o.check) {
        signal(SIGINT, on_signal);
        signal(SIGTERM, on_signal);
        rc = simulate(&o, scene);
    }
    peel_scene_destroy(scene);
    return rc;
}
