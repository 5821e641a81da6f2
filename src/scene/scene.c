/* Scene files through libconfig: a schema table gives every key its type,
 * default, range and place in PeelSurfaceDef, so reading, validation,
 * --set and --print-scene all follow the same list. */
#include "scene/scene.h"

#include "shape/chart.h"
#include "model/grid.h"

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <libconfig.h>
#include <sys/stat.h>
#include <stdlib.h>
#include <string.h>
#include "core/alloc.h"

typedef enum { K_FLOAT, K_INT, K_BOOL, K_FIELD } Kind;

typedef struct {
    const char *path;
    Kind kind;
    size_t off;
    double def, min, max; /* in metres for a length */
    int length;           /* read and printed in the scene's units */
    /* a field's default when the scene does not name it: def times
     * (1 + noise_amp x noise of this scale, in metres); 0: constant */
    double noise_amp, noise_scale;
} Key;

#define F(path, member, def, min, max) \
    {path, K_FLOAT, offsetof(PeelSurfaceDef, member), def, min, max, 0, 0, 0}
#define L(path, member, def, min, max) \
    {path, K_FLOAT, offsetof(PeelSurfaceDef, member), def, min, max, 1, 0, 0}
#define I(path, member, def, min, max) \
    {path, K_INT, offsetof(PeelSurfaceDef, member), def, min, max, 0, 0, 0}
#define B(path, member, def) \
    {path, K_BOOL, offsetof(PeelSurfaceDef, member), def, 0, 1, 0, 0, 0}
#define FLD(path, member, def, min, max) \
    {path, K_FIELD, offsetof(PeelSurfaceDef, member), def, min, max, 0, 0, 0}
#define FLDL(path, member, def, min, max) \
    {path, K_FIELD, offsetof(PeelSurfaceDef, member), def, min, max, 1, 0, 0}
/* a field whose default varies: amplitude, feature size in metres */
#define FLDN(path, member, def, min, max, amp, scale) \
    {path, K_FIELD, offsetof(PeelSurfaceDef, member), def, min, max, 0, amp, scale}

/* The order here is the order of --print-scene. */
static const Key keys[] = {
    L("width", width, 1.0, 1e-6, 1e6),
    L("height", height, 1.0, 1e-6, 1e6),
    L("cell_size", cell_size, 0.0, 0.0, 1e6),
    I("cells", cells, 200, 0, 1000000),
    I("seed", seed, 1, 0, 4294967295.0),
    F("age", age, 1.0, 0.0, 1.0),
    F("coverage", coverage, 0.5, 0.0, 1.0),
    B("tile", tile, 0),
    FLD("paint.stress", paint.stress, 1.0, 0.0, 1e9),
    /* the defaults make lightly cracked paint (README, "Defaults"): a
     * gently varying strength, so that the first cracks are spread over
     * the surface, an adhesion a little below the stress, and a cap */
    FLDN("paint.strength_break", paint.strength_break, 0.8, 1e-9, 1e9, 0.2, 0.15),
    FLD("paint.strength_crack", paint.strength_crack, 0.0, 1e-9, 1e9),
    F("paint.strength_crack_factor", paint.strength_crack_factor, 2.0 / 3.0, 1e-3, 1.0),
    FLDL("paint.relax_dist", paint.relax_dist, 0.05, 1e-9, 1e6),
    FLD("paint.adhesion", paint.adhesion, 0.92, 0.0, 1e9),
    FLD("paint.brittleness", paint.brittleness, 0.0, 0.0, 1.0),
    I("sim.max_cracks", sim.max_cracks, 60, 0, 10000000),
    F("sim.sharpness", sim.sharpness, 4.0, 0.0, 64.0),
    F("sim.inertia", sim.inertia, 0.7, 0.0, 1.0),
    F("sim.guidance", sim.guidance, 0.0, 0.0, 100.0),
    F("sim.width_scale", sim.width_scale, 0.2, 0.0, 1e6),
    F("sim.relax_reach", sim.relax_reach, 4.0, 1.0, 100.0),
    I("sim.max_steps", sim.max_steps, 100000, 1, 100000000),
    F("merge.max_turn", merge.max_turn, 35.0, 0.0, 180.0),
    F("merge.adhesion_ratio", merge.adhesion_ratio, 0.5, 0.0, 1e6),
    F("merge.max_deviation", merge.max_deviation, 0.75, 0.0, 1e6),
    I("merge.levels", merge.levels, 4, 0, 64),
    F("curl.theta", curl.theta, 90.0, 0.0, 180.0),
    I("curl.sections", curl.sections, 3, 1, 64),
    L("curl.max_poly", curl.max_poly, 0.0, 0.0, 1e6),
    L("curl.offset", curl.offset, 0.0, 0.0, 1e6),
    L("curl.taper", curl.taper, 0.0, 0.0, 1e6),
    L("curl.min_width", curl.min_width, 0.0, 0.0, 1e6),
    L("curl.radius", curl.radius, 0.004, 1e-9, 1e6),
    L("curl.thickness", curl.thickness, 0.0003, 0.0, 1e6),
    L("rough.amplitude", rough.amplitude, 0.0, 0.0, 1e6),
    L("rough.scale", rough.scale, 0.008, 1e-6, 1e6),
    L("rough.fine", rough.fine, 0.0035, 1e-6, 1e6),
    F("rough.hurst", rough.hurst, -0.5, -2.0, 2.0),
    I("mask.width", mask.width, 1024, 1, 65536),
};
#define N_KEYS (sizeof keys / sizeof keys[0])

static const char *field_keys[] = {"value", "dir", "texture", "noise"};
static const char *texture_keys[] = {"file", "channel", "min", "max", "scale", "offset", "repeat"};
static const char *noise_keys[] = {"scale", "octaves", "amplitude", "seed"};

PeelSceneOptions peel_scene_options_default(void)
{
    PeelSceneOptions o;
    memset(&o, 0, sizeof o);
    o.max_memory_mb = 8192;
    o.threads = 1;
    o.load_textures = 1;
    return o;
}

typedef struct {
    const char *file;   /* the scene path, for messages */
    PeelError *err;
    PeelUnit unit;      /* the scene's units */
    const char *dir;    /* the scene's folder: textures and meshes are found from it */
} Ctx;

static int line_of(const config_setting_t *s)
{
    return s ? (int)config_setting_source_line(s) : 0;
}

/* A message about a setting: FILE:LINE when it came from the file, the
 * --set option when it came from the command line. */
static int fail(Ctx *c, const config_setting_t *s, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static int fail(Ctx *c, const config_setting_t *s, const char *fmt, ...)
{
    char what[700];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    int line = line_of(s);
    if (s && line == 0)
        peel_error_set(c->err, NULL, 0, "--set: %s", what);
    else
        peel_error_set(c->err, c->file, line, "%s", what);
    return -1;
}

/* A setting's key as --set and --print-scene name it: its path within the
 * surface or the defaults group (paint.stress.value), or from the top for
 * the scene's own keys (name). The FILE:LINE before it says which. */
static void setting_path(const config_setting_t *s, char *buf, size_t n)
{
    const char *parts[32];
    int np = 0;
    for (const config_setting_t *p = s; p && np < 32; p = config_setting_parent(p)) {
        const char *nm = config_setting_name(p);
        if (nm)
            parts[np++] = nm;
    }
    if (np > 1 && (!strcmp(parts[np - 1], "surfaces") || !strcmp(parts[np - 1], "defaults")))
        np--;
    buf[0] = 0;
    for (int i = np - 1; i >= 0; i--) {
        strncat(buf, parts[i], n - strlen(buf) - 1);
        if (i)
            strncat(buf, ".", n - strlen(buf) - 1);
    }
}

static int get_number(Ctx *c, const config_setting_t *s, double *out)
{
    int t = config_setting_type(s);
    char p[256];
    setting_path(s, p, sizeof p);
    if (t == CONFIG_TYPE_INT || t == CONFIG_TYPE_INT64)
        *out = (double)config_setting_get_int64(s);
    else if (t == CONFIG_TYPE_FLOAT)
        *out = config_setting_get_float(s);
    else
        return fail(c, s, "'%s' must be a number", p);
    if (!peel_is_valid(*out))
        return fail(c, s, "'%s' must be finite", p);
    return 0;
}

/* A number within [min, max]; unbounded: max only stands for "no upper
 * bound" and the message says "at least". */
static int ranged(Ctx *c, const config_setting_t *s, double min, double max, int unbounded, double *out)
{
    if (get_number(c, s, out))
        return -1;
    if (*out < min || *out > max) {
        char p[256];
        setting_path(s, p, sizeof p);
        if (unbounded)
            return fail(c, s, "'%s' = %.10g is out of range: it must be at least %.10g", p, *out, min);
        return fail(c, s, "'%s' = %.10g is out of range [%.10g, %.10g]", p, *out, min, max);
    }
    return 0;
}

/* 1e9 stands for "no upper bound" in the schema */
static int get_ranged(Ctx *c, const config_setting_t *s, double min, double max, double *out)
{
    return ranged(c, s, min, max, max >= 1e9, out);
}

/* A length: read in the scene's units (its range too), kept in metres. */
static int get_length(Ctx *c, const config_setting_t *s, double min_m, double max_m, double *out)
{
    double v;
    if (ranged(c, s, peel_unit_from_metres(&c->unit, min_m), peel_unit_from_metres(&c->unit, max_m), max_m >= 1e9, &v))
        return -1;
    *out = peel_unit_to_metres(&c->unit, v);
    return 0;
}

/* A list of n numbers in [min, max], or of n lengths (get_length). */
static int get_vec(Ctx *c, const config_setting_t *s, int n, double min,
                   double max, int length, double *out)
{
    char p[256];
    setting_path(s, p, sizeof p);
    if (!config_setting_is_aggregate(s) || config_setting_length(s) != n)
        return fail(c, s, "'%s' must be a list of %d numbers", p, n);
    for (int i = 0; i < n; i++) {
        const config_setting_t *e = config_setting_get_elem(s, (unsigned)i);
        if (length ? get_length(c, e, min, max, &out[i]) : get_ranged(c, e, min, max, &out[i]))
            return -1;
    }
    return 0;
}

/* Edit distance (insertions, deletions, substitutions, swaps of two
 * neighbours), for "did you mean". */
static int edit_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 63 || lb > 63)
        return 99;
    int d[64][64];
    for (size_t i = 0; i <= la; i++)
        d[i][0] = (int)i;
    for (size_t j = 0; j <= lb; j++)
        d[0][j] = (int)j;
    for (size_t i = 1; i <= la; i++)
        for (size_t j = 1; j <= lb; j++) {
            int cost = tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]);
            int v = d[i - 1][j - 1] + cost;
            if (d[i - 1][j] + 1 < v)
                v = d[i - 1][j] + 1;
            if (d[i][j - 1] + 1 < v)
                v = d[i][j - 1] + 1;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && d[i - 2][j - 2] + 1 < v)
                v = d[i - 2][j - 2] + 1;
            d[i][j] = v;
        }
    return d[la][lb];
}

/* " (did you mean 'X'?)" for the nearest of the names, when it is near:
 * within 2 edits, 1 for words of 4 letters or fewer. "" otherwise. */
static void suggest(const char *word, const char *const *names, int n, char *buf, size_t size)
{
    int best = 99;
    const char *pick = NULL;
    for (int i = 0; i < n; i++) {
        int d = edit_distance(word, names[i]);
        if (d < best)
            best = d, pick = names[i];
    }
    size_t len = strlen(word);
    if (pick && best <= (len <= 4 ? 1 : 2))
        snprintf(buf, size, " (did you mean '%s'?)", pick);
    else
        buf[0] = 0;
}

static int check_known(Ctx *c, const config_setting_t *g, const char **names,
                       int n, const char *what)
{
    for (int i = 0; i < config_setting_length(g); i++) {
        const config_setting_t *e = config_setting_get_elem(g, (unsigned)i);
        const char *nm = config_setting_name(e);
        int ok = 0;
        for (int k = 0; k < n && !ok; k++)
            ok = strcmp(nm, names[k]) == 0;
        if (!ok) {
            char hint[128];
            suggest(nm, names, n, hint, sizeof hint);
            return fail(c, e, "unknown key '%s' in %s%s", nm, what, hint);
        }
    }
    return 0;
}

static int read_texture(Ctx *c, const config_setting_t *g, PeelTextureDef *t)
{
    if (!config_setting_is_group(g))
        return fail(c, g, "'texture' must be a group { file = \"...\"; ... }");
    if (check_known(c, g, texture_keys, 7, "a texture"))
        return -1;
    const config_setting_t *s;
    const char *file = NULL;
    if (!(s = config_setting_get_member(g, "file")) || !(file = config_setting_get_string(s)))
        return fail(c, s ? s : g, "a texture needs 'file', a string");
    if (!file[0] || strlen(file) > 1000)
        return fail(c, s, "texture 'file' must be a non-empty path");
    t->line = line_of(s);
    t->file = strdup(file);
    if (!t->file)
        return fail(c, g, "out of memory");
    double v;
    if ((s = config_setting_get_member(g, "channel"))) {
        if (get_ranged(c, s, -1, 63, &v))
            return -1;
        t->channel = (int)v;
    }
    if ((s = config_setting_get_member(g, "min")) && get_ranged(c, s, -1e9, 1e9, &t->min))
        return -1;
    if ((s = config_setting_get_member(g, "max")) && get_ranged(c, s, -1e9, 1e9, &t->max))
        return -1;
    /* 0: the whole surface; lengths, in the scene's units */
    if ((s = config_setting_get_member(g, "scale")) && get_vec(c, s, 2, 0, 1e9, 1, t->scale))
        return -1;
    if ((s = config_setting_get_member(g, "offset")) && get_vec(c, s, 2, -1e9, 1e9, 1, t->offset))
        return -1;
    if ((s = config_setting_get_member(g, "repeat"))) {
        if (config_setting_type(s) != CONFIG_TYPE_BOOL)
            return fail(c, s, "'repeat' must be true or false");
        t->repeat = config_setting_get_bool(s);
    }
    return 0;
}

static int read_noise(Ctx *c, const config_setting_t *g, PeelNoiseDef *n)
{
    if (!config_setting_is_group(g))
        return fail(c, g, "'noise' must be a group { scale = ...; ... }");
    if (check_known(c, g, noise_keys, 4, "a noise"))
        return -1;
    const config_setting_t *s;
    double v;
    n->enabled = 1;
    if ((s = config_setting_get_member(g, "scale")) && get_length(c, s, 1e-9, 1e9, &n->scale))
        return -1;
    if ((s = config_setting_get_member(g, "octaves"))) {
        if (get_ranged(c, s, 1, 16, &v))
            return -1;
        n->octaves = (int)v;
    }
    if ((s = config_setting_get_member(g, "amplitude")) && get_ranged(c, s, 0, 100, &n->amplitude))
        return -1;
    if ((s = config_setting_get_member(g, "seed"))) {
        if (get_ranged(c, s, 0, 4294967295.0, &v))
            return -1;
        n->seed = (uint64_t)v;
    }
    return 0;
}

/* A field is a number, or a group { value; dir; texture; noise }. */
static int read_field(Ctx *c, const config_setting_t *s, const Key *k,
                      PeelFieldDef *f)
{
    *f = peel_field_def_constant(k->def);
    if (!config_setting_is_group(s))
        return k->length ? get_length(c, s, k->min, k->max, &f->value) : get_ranged(c, s, k->min, k->max, &f->value);
    if (check_known(c, s, field_keys, 4, k->path))
        return -1;
    const config_setting_t *e;
    if ((e = config_setting_get_member(s, "value")) &&
        (k->length ? get_length(c, e, k->min, k->max, &f->value) : get_ranged(c, e, k->min, k->max, &f->value)))
        return -1;
    if ((e = config_setting_get_member(s, "dir")) &&
        get_vec(c, e, PEEL_DIRS, 1e-6, 1e6, 0, f->dir))
        return -1;
    if ((e = config_setting_get_member(s, "texture")) && read_texture(c, e, &f->texture))
        return -1;
    if ((e = config_setting_get_member(s, "noise")) && read_noise(c, e, &f->noise))
        return -1;
    return 0;
}

/* Every key of a surface (or the defaults group) must be in the schema. */
static int check_surface_keys(Ctx *c, const config_setting_t *g, const char *prefix)
{
    for (int i = 0; i < config_setting_length(g); i++) {
        const config_setting_t *e = config_setting_get_elem(g, (unsigned)i);
        char p[256];
        snprintf(p, sizeof p, "%s%s%s", prefix, prefix[0] ? "." : "", config_setting_name(e));
        if (!prefix[0] && (strcmp(p, "name") == 0 || strcmp(p, "shape") == 0 || strcmp(p, "layers") == 0))
            continue; /* read_shape's, read_layers' */
        int found = 0, is_prefix = 0;
        size_t pl = strlen(p);
        for (size_t k = 0; k < N_KEYS; k++) {
            if (strcmp(keys[k].path, p) == 0)
                found = 1;
            else if (strncmp(keys[k].path, p, pl) == 0 && keys[k].path[pl] == '.')
                is_prefix = 1;
        }
        if (found)
            continue;
        if (is_prefix && config_setting_is_group(e)) {
            if (check_surface_keys(c, e, p))
                return -1;
            continue;
        }
        if (is_prefix)
            return fail(c, e, "'%s' must be a group", p);
        /* the nearest key of the schema, or group of it, for a hint */
        const char *names[N_KEYS * 2 + 1];
        char groups[N_KEYS][32];
        int nn = 0;
        for (size_t k = 0; k < N_KEYS; k++) {
            names[nn++] = keys[k].path;
            const char *dot = strchr(keys[k].path, '.');
            snprintf(groups[k], sizeof groups[k], "%.*s", dot ? (int)(dot - keys[k].path) : 0, keys[k].path);
            if (groups[k][0])
                names[nn++] = groups[k];
        }
        if (!prefix[0])
            names[nn++] = "name";
        char hint[128];
        suggest(p, names, nn, hint, sizeof hint);
        return fail(c, e, "unknown key '%s'%s", p, hint);
    }
    return 0;
}

static int valid_name(const char *s)
{
    if (!s[0] || strlen(s) > 40 || !isalpha((unsigned char)s[0]))
        return 0;
    for (; *s; s++)
        if (!isalnum((unsigned char)*s) && *s != '_')
            return 0;
    return 1;
}

/* A field key's default (the schema's, when the scene does not name it). */
static PeelFieldDef default_field(const Key *k)
{
    PeelFieldDef f = peel_field_def_constant(k->def);
    if (k->noise_amp > 0) {
        f.noise.enabled = 1;
        f.noise.amplitude = k->noise_amp;
        f.noise.scale = k->noise_scale;
    }
    return f;
}

/* Where a key's value lives in a def. */
static void *key_member(PeelSurfaceDef *s, const Key *key) { return (char *)s + key->off; }

/* Stores a number for a K_INT or K_FLOAT key (already range-checked). */
static void set_number(PeelSurfaceDef *s, const Key *key, double v)
{
    if (key->kind == K_FLOAT)
        *(double *)key_member(s, key) = v;
    else if (key->off == offsetof(PeelSurfaceDef, seed))
        s->seed = (long long)v;
    else
        *(int *)key_member(s, key) = (int)v;
}

/* The schema path of field f of s (paint.stress). */
static const char *field_path(const PeelSurfaceDef *s, const PeelFieldDef *f)
{
    for (size_t k = 0; k < N_KEYS; k++)
        if (keys[k].kind == K_FIELD && (const char *)f == (const char *)s + keys[k].off)
            return keys[k].path;
    return "?";
}

/* A paint key's member in paint p (the top layer's or one below): the
 * schema's offsets are the surface's, paint.* within its paint group. */
static void *paint_member(PeelPaintDef *p, const Key *key)
{
    return (char *)p + (key->off - offsetof(PeelSurfaceDef, paint));
}
static int is_paint_key(const Key *key) { return strncmp(key->path, "paint.", 6) == 0; }

/* The paint fields, in schema order (the table says which keys they are),
 * then those of the layers below. */
static int def_fields(PeelSurfaceDef *s, PeelFieldDef **out)
{
    int n = 0;
    for (size_t k = 0; k < N_KEYS; k++)
        if (keys[k].kind == K_FIELD)
            out[n++] = key_member(s, &keys[k]);
    for (int l = 0; l + 1 < s->layers; l++)
        for (size_t k = 0; k < N_KEYS; k++)
            if (keys[k].kind == K_FIELD && is_paint_key(&keys[k]))
                out[n++] = paint_member(&s->below[l], &keys[k]);
    return n;
}
#define MAX_FIELDS (8 * PEEL_MAX_LAYERS)

int peel_surface_def_resolve(PeelSurfaceDef *s)
{
    if (s->cell_size <= 0) {
        if (s->cells <= 0)
            return -1;
        s->cell_size = fmax(s->width, s->height) / s->cells;
    }
    s->cells = 0;
    s->wrap[0] = s->tile || (s->shape == PEEL_SHAPE_CYLINDER && !s->chart) || (s->chart && s->chart->wrap);
    s->wrap[1] = s->tile;
    /* round a cylinder (or a mesh that closes round): a whole number of
     * cells, the nearest to the size asked */
    if (s->wrap[0] && !s->tile) {
        double n = floor(s->width / s->cell_size + 0.5);
        s->cell_size = s->width / (n < 2 ? 2 : n);
    }
    double h = s->cell_size;
    if (s->curl.max_poly <= 0)
        s->curl.max_poly = h * 0.75;
    if (s->curl.offset <= 0)
        s->curl.offset = h * 0.02;
    if (s->curl.taper <= 0)
        s->curl.taper = h * 6;
    if (s->curl.min_width <= 0)
        s->curl.min_width = h;
    s->mask.height = (int)fmax(1, floor(s->mask.width * s->height / s->width + 0.5));
    return 0;
}

PeelSurfaceDef peel_surface_def_default(void)
{
    PeelSurfaceDef s;
    memset(&s, 0, sizeof s);
    snprintf(s.name, sizeof s.name, "s1");
    s.unit = peel_unit_metres();
    for (size_t k = 0; k < N_KEYS; k++) {
        if (keys[k].kind == K_FIELD)
            *(PeelFieldDef *)key_member(&s, &keys[k]) = default_field(&keys[k]);
        else
            set_number(&s, &keys[k], keys[k].def);
    }
    s.layers = 1;
    peel_surface_def_resolve(&s);
    return s;
}

/* The resolved surface against the limits: memory, grid size, mask size. */
static int check_surface(Ctx *c, config_setting_t *g, const PeelSceneOptions *opt,
                         const PeelSurfaceDef *s)
{
    const config_setting_t *ws = config_setting_lookup(g, "width");
    /* rounded as the grid rounds (peel_grid_create) */
    double nx = ceil(s->width / s->cell_size - 1e-9), ny = ceil(s->height / s->cell_size - 1e-9);
    /* the grid's own estimate, plus the mask's 16-bit pixels */
    double mb = (peel_grid_bytes(s) + (double)s->mask.width * s->mask.height * 2.0) / (1024.0 * 1024.0);
    if (mb > opt->max_memory_mb)
        return fail(c, ws ? ws : g, "surface '%s' would need %.0f MB (grid %.0f x %.0f cells, mask %d x %d), above the limit of %.0f MB (--max-memory)",
                    s->name, mb, nx, ny, s->mask.width, s->mask.height, opt->max_memory_mb);
    if (nx * ny > 4e9 || nx < 2 || ny < 2)
        return fail(c, ws ? ws : g, "surface '%s': a grid of %.0f x %.0f cells cannot be simulated (at least 2 x 2, at most 4e9 cells)",
                    s->name, nx, ny);
    if (s->mask.height > 65536)
        return fail(c, g, "surface '%s': mask of %d x %d pixels is too tall (at most 65536)",
                    s->name, s->mask.width, s->mask.height);
    /* a torus of square cells: whole numbers of them both ways */
    double fx = s->width / s->cell_size, fy = s->height / s->cell_size;
    if (s->tile && (fabs(fx - floor(fx + 0.5)) > 1e-6 * fx || fabs(fy - floor(fy + 0.5)) > 1e-6 * fy)) {
        const config_setting_t *ts = config_setting_lookup(g, "tile");
        return fail(c, ts ? ts : g, "surface '%s': a tiled surface is a whole number of cells each way, but %g x %g "
                    "with cell_size %g is %.4g x %.4g cells (give cell_size a common divisor of width and height)",
                    s->name, peel_unit_from_metres(&s->unit, s->width), peel_unit_from_metres(&s->unit, s->height),
                    peel_unit_from_metres(&s->unit, s->cell_size), fx, fy);
    }
    return 0;
}

/* Crack strength below break strength (4.2), where the grid will hold
 * them; a textured field only once its texture is loaded. */
static int check_layer_strengths(Ctx *c, const PeelSurfaceDef *s, int loaded, int layer);
static int check_strengths(Ctx *c, const PeelSurfaceDef *s, int loaded)
{
    for (int k = 0; k < s->layers; k++)
        if (check_layer_strengths(c, s, loaded, k))
            return -1;
    return 0;
}

/* Layer k's (0: the top) */
static int check_layer_strengths(Ctx *c, const PeelSurfaceDef *top, int loaded, int layer)
{
    PeelSurfaceDef one;
    const PeelSurfaceDef *s = top;
    if (layer > 0) {
        one = *top;
        one.paint = top->below[layer - 1];
        s = &one;
    }
    const PeelFieldDef *f[2] = {&s->paint.strength_crack, &s->paint.strength_break};
    for (int i = 0; i < 2 && !loaded; i++)
        if (f[i]->texture.file)
            return 0;
    double x, y, sc, sb;
    if (!peel_grid_strength_violation(s, &x, &y, &sc, &sb))
        return 0;
    peel_error_set(c->err, c->file, s->paint.strength_crack_line,
                   "surface '%s'%s: strength_crack (%g) is above strength_break (%g) at (%g, %g); cracks would never stop",
                   s->name, layer ? (layer == 1 ? ", layer 2" : (layer == 2 ? ", layer 3" : ", layer 4")) : "", sc, sb,
                   x, y);
    return -1;
}

static int read_shape(Ctx *c, const config_setting_t *g, const config_setting_t *defaults, PeelSurfaceDef *s);

/* One entry of `layers`: the keys it names over p (the surface's paint). */
static int read_layer(Ctx *c, const config_setting_t *e, int k, PeelPaintDef *p)
{
    char where[64];
    snprintf(where, sizeof where, "layer %d of 'layers'", k);
    if (!config_setting_is_group(e))
        return fail(c, e, "%s must be a group of paint keys ({ stress = ...; adhesion = ...; })", where);
    const char *names[N_KEYS];
    int nn = 0;
    for (size_t i = 0; i < N_KEYS; i++)
        if (is_paint_key(&keys[i]))
            names[nn++] = keys[i].path + 6;
    if (check_known(c, e, names, nn, where))
        return -1;
    for (size_t i = 0; i < N_KEYS; i++) {
        const Key *key = &keys[i];
        const config_setting_t *v = is_paint_key(key) ? config_setting_get_member(e, key->path + 6) : NULL;
        if (!v)
            continue;
        if (key->kind == K_FIELD) {
            PeelFieldDef *f = paint_member(p, key);
            peel_field_release(f); /* the surface's, copied: this layer names its own */
            if (read_field(c, v, key, f))
                return -1;
            if (f == &p->strength_crack) {
                p->has_strength_crack = 1;
                p->strength_crack_line = line_of(v);
            }
        } else {
            double x;
            if (key->length ? get_length(c, v, key->min, key->max, &x) : get_ranged(c, v, key->min, key->max, &x))
                return -1;
            *(double *)paint_member(p, key) = x;
        }
    }
    return 0;
}

/* `layers = ( {...}, {...} )`, top first (interfaces.md): each entry the
 * paint group's keys over the surface's paint (and the defaults'). */
static int read_layers(Ctx *c, const config_setting_t *g, const config_setting_t *defaults, PeelSurfaceDef *s)
{
    s->layers = 1;
    const config_setting_t *ls = config_setting_get_member(g, "layers");
    if (!ls && defaults)
        ls = config_setting_get_member(defaults, "layers");
    if (!ls)
        return 0;
    int n = config_setting_is_list(ls) ? config_setting_length(ls) : -1;
    if (n < 1 || n > PEEL_MAX_LAYERS)
        return fail(c, ls, "'layers' must be a list ( { ... }, ... ) of 1 to %d paint layers, top first", PEEL_MAX_LAYERS);
    /* the layers below start from the surface's paint, their own texture
     * names copied (each field frees its own) */
    for (int k = 1; k < n; k++) {
        PeelPaintDef *p = &s->below[k - 1];
        *p = s->paint;
        for (size_t i = 0; i < N_KEYS; i++) {
            PeelFieldDef *f = keys[i].kind == K_FIELD && is_paint_key(&keys[i]) ? paint_member(p, &keys[i]) : NULL;
            if (f && f->texture.file && !(f->texture.file = strdup(f->texture.file))) {
                for (size_t j = 0; j < i; j++)
                    if (keys[j].kind == K_FIELD && is_paint_key(&keys[j]))
                        peel_field_release(paint_member(p, &keys[j]));
                return fail(c, ls, "out of memory");
            }
        }
        s->layers = k + 1; /* freed with the surface from here */
    }
    for (int k = 0; k < n; k++)
        if (read_layer(c, config_setting_get_elem(ls, (unsigned)k), k + 1, k ? &s->below[k - 1] : &s->paint))
            return -1;
    return 0;
}

/* The wear dial (README, "Defaults"): below one half it is the age (0: fresh
 * paint, 0.25: half the scene's run, a few narrow cracks); above, the
 * scene's whole run with weaker adhesion and more cracks, up to 0.8 x the
 * adhesion and 2.5 x max_cracks at 1 (heavy peeling). Folded into those
 * keys, so that the rest of peel never sees it; 0.5 changes nothing. */
static void apply_coverage(PeelSurfaceDef *s)
{
    double cv = s->coverage;
    s->coverage = 0.5;
    if (cv < 0.5) {
        s->age *= 2 * cv;
    } else if (cv > 0.5) {
        double t = 2 * cv - 1;
        s->paint.adhesion.value *= 1 - 0.2 * t;
        for (int k = 0; k + 1 < s->layers; k++)
            s->below[k].adhesion.value *= 1 - 0.2 * t;
        s->sim.max_cracks = (int)floor(s->sim.max_cracks * (1 + 1.5 * t) + 0.5);
    }
}

static int read_surface(Ctx *c, config_setting_t *g,
                        config_setting_t *defaults, int index,
                        const PeelSceneOptions *opt, PeelSurfaceDef *s)
{
    memset(s, 0, sizeof *s);
    s->unit = c->unit;
    const char *nm = NULL;
    const config_setting_t *ns = config_setting_get_member(g, "name");
    if (ns) {
        if (!(nm = config_setting_get_string(ns)))
            return fail(c, ns, "surface 'name' must be a string");
        if (!valid_name(nm))
            return fail(c, ns, "surface name '%s' must be an identifier (a letter, then letters, digits or _; at most 40)", nm);
        snprintf(s->name, sizeof s->name, "%s", nm);
    } else {
        snprintf(s->name, sizeof s->name, "s%d", index + 1);
    }
    for (size_t k = 0; k < N_KEYS; k++) {
        const Key *key = &keys[k];
        const config_setting_t *e = config_setting_lookup(g, key->path);
        if (!e && defaults)
            e = config_setting_lookup(defaults, key->path);
        if (key->kind == K_FIELD) {
            PeelFieldDef *f = key_member(s, key);
            if (!e) {
                *f = default_field(key);
                continue;
            }
            if (read_field(c, e, key, f))
                return -1;
            if (f == &s->paint.strength_crack) {
                s->paint.has_strength_crack = 1;
                s->paint.strength_crack_line = line_of(e);
            }
            continue;
        }
        double v = key->def;
        if (e && key->kind == K_BOOL) {
            if (config_setting_type(e) != CONFIG_TYPE_BOOL)
                return fail(c, e, "'%s' must be true or false", key->path);
            v = config_setting_get_bool(e);
        } else if (e && (key->length ? get_length(c, e, key->min, key->max, &v) : get_ranged(c, e, key->min, key->max, &v)))
            return -1;
        if (key->kind == K_INT && v != floor(v))
            return fail(c, e, "'%s' must be a whole number", key->path);
        set_number(s, key, v);
    }
    if (read_shape(c, g, defaults, s) || read_layers(c, g, defaults, s))
        return -1;
    apply_coverage(s);
    if (peel_surface_def_resolve(s))
        return fail(c, g, "surface '%s' needs cell_size > 0 or cells > 0", s->name);
    if (opt->has_seed)
        s->seed = (long long)((uint64_t)s->seed + (uint64_t)opt->seed) & 0xffffffffLL;
    return check_surface(c, g, opt, s);
}

/* A shape laid out as a chart (a mesh's OBJ, found from the scene's
 * folder and read in the scene's units; a box's or a sphere's cross of
 * faces): the surface is the chart, its size the chart's (chart.h). */
/* The chart made for surface s (its builder's rc and message): kept by
 * the scene, and the surface's size is the chart's. */
static int take_chart(Ctx *c, const config_setting_t *at, const char *key, PeelSurfaceDef *s, int rc, PeelChart *chart,
                      const PeelError *why)
{
    if (rc)
        return fail(c, at, "'%s' (surface '%s'): %s", key, s->name, why->msg);
    if (!(s->chart = malloc(sizeof *s->chart))) {
        peel_chart_free(chart);
        return fail(c, at, "out of memory");
    }
    *s->chart = *chart;
    s->width = chart->width;
    s->height = chart->height;
    return 0;
}

static int read_chart(Ctx *c, const config_setting_t *sh, const config_setting_t *g, PeelSurfaceDef *s)
{
    static const char *size_keys[] = {"width", "height"};
    static const char *names[] = {"", "", "mesh", "box", "sphere"};
    for (int k = 0; k < 2; k++)
        if (config_setting_get_member(g, size_keys[k]))
            return fail(c, config_setting_get_member(g, size_keys[k]),
                        "a %s's size is its uv chart's (laid out with the object's area): give no '%s'", names[s->shape],
                        size_keys[k]);
    PeelChart chart;
    PeelError why;
    if (s->shape == PEEL_SHAPE_MESH) {
        const config_setting_t *fs = config_setting_get_member(sh, "file");
        const char *file = fs ? config_setting_get_string(fs) : NULL;
        if (!file || !file[0] || strlen(file) >= sizeof s->mesh_file)
            return fail(c, fs ? fs : sh, "a mesh shape needs 'file', the path of a Wavefront OBJ with uvs");
        snprintf(s->mesh_file, sizeof s->mesh_file, "%s", file);
        char path[8192];
        if (file[0] == '/' || !c->dir)
            snprintf(path, sizeof path, "%s", file);
        else
            snprintf(path, sizeof path, "%s/%s", c->dir, file);
        return take_chart(c, fs, "shape.file", s, peel_chart_read_obj(path, s->unit.metres, &chart, &why), &chart, &why);
    }
    if (s->shape == PEEL_SHAPE_BOX) {
        const config_setting_t *sz = config_setting_get_member(sh, "size");
        if (!sz)
            return fail(c, sh, "a box needs 'size', [x, y, z]");
        if (get_vec(c, sz, 3, 1e-6, 1e6, 1, s->box))
            return -1;
        return take_chart(c, sz, "shape", s, peel_chart_box(s->box, &chart, &why), &chart, &why);
    }
    const config_setting_t *r = config_setting_get_member(sh, "radius");
    if (!r)
        return fail(c, sh, "a sphere needs 'radius'");
    if (get_length(c, r, 1e-6, 1e6, &s->radius))
        return -1;
    /* a band of latitudes: degrees, lo < hi */
    s->latitude[0] = -90, s->latitude[1] = 90;
    const config_setting_t *lat = config_setting_get_member(sh, "latitude");
    if (lat && get_vec(c, lat, 2, -90, 90, 0, s->latitude))
        return -1;
    if (lat && !(s->latitude[1] - s->latitude[0] >= 1))
        return fail(c, lat, "'shape.latitude' must be [low, high] in degrees with high at least 1 above low");
    return take_chart(c, r, "shape", s,
                      peel_chart_sphere(s->radius, PEEL_SPHERE_QUADS, s->latitude[0], s->latitude[1], &chart, &why), &chart,
                      &why);
}

/* A surface's shape = { type = "plane" | "cylinder" | "mesh" | "box" |
 * "sphere"; ... } (interfaces.md), each type with its own keys: a
 * cylinder's radius (and height, or the surface's) fix its size, the
 * width being the way round, 2 pi r; the others are laid out as a chart,
 * which fixes theirs. */
static int read_shape(Ctx *c, const config_setting_t *g, const config_setting_t *defaults, PeelSurfaceDef *s)
{
    const config_setting_t *sh = config_setting_get_member(g, "shape");
    if (!sh && defaults)
        sh = config_setting_get_member(defaults, "shape");
    s->shape = PEEL_SHAPE_PLANE;
    if (!sh)
        return 0;
    static const char *shape_keys[] = {"type", "radius", "height", "file", "size", "latitude", "angle"};
    static const struct {
        const char *type, *keys, *says;
    } types[] = {
        {"plane", "", "a plane shape takes no other key (its size is width and height)"},
        {"cylinder", "radius height angle", "a cylinder takes 'radius', 'height' and 'angle'"},
        {"mesh", "file", "a mesh shape takes only 'file' (its size is its uvs')"},
        {"box", "size", "a box takes only 'size', [x, y, z]"},
        {"sphere", "radius latitude", "a sphere takes 'radius' and 'latitude'"},
    };
    if (!config_setting_is_group(sh))
        return fail(c, sh, "'shape' must be a group { type = \"cylinder\"; radius = ...; }");
    if (check_known(c, sh, shape_keys, 7, "a shape"))
        return -1;
    const config_setting_t *t = config_setting_get_member(sh, "type");
    const char *type = t ? config_setting_get_string(t) : NULL;
    if (!type)
        return fail(c, t ? t : sh, "a shape needs 'type', a string: \"plane\", \"cylinder\", \"mesh\", \"box\" or \"sphere\"");
    int k = 0;
    while (k < 5 && strcmp(type, types[k].type))
        k++;
    if (k == 5) {
        char shown[64];
        peel_printable(type, shown, sizeof shown);
        return fail(c, t, "shape type '%s' is not one peel makes: \"plane\", \"cylinder\", \"mesh\", \"box\" or \"sphere\"", shown);
    }
    /* each type's own keys */
    for (int i = 0; i < config_setting_length(sh); i++) {
        const config_setting_t *e = config_setting_get_elem(sh, (unsigned)i);
        const char *name = config_setting_name(e);
        const char *at = strstr(types[k].keys, name);
        size_t n = strlen(name);
        if (strcmp(name, "type") && !(at && (at == types[k].keys || at[-1] == ' ') && (at[n] == ' ' || !at[n])))
            return fail(c, e, "%s", types[k].says);
    }
    static const int shapes[] = {PEEL_SHAPE_PLANE, PEEL_SHAPE_CYLINDER, PEEL_SHAPE_MESH, PEEL_SHAPE_BOX, PEEL_SHAPE_SPHERE};
    s->shape = shapes[k];
    if (s->shape == PEEL_SHAPE_PLANE)
        return 0;
    if (s->shape != PEEL_SHAPE_CYLINDER)
        return read_chart(c, sh, g, s);
    const config_setting_t *r = config_setting_get_member(sh, "radius");
    if (!r)
        return fail(c, sh, "a cylinder needs 'radius'");
    if (get_length(c, r, 1e-6, 1e6, &s->radius))
        return -1;
    if (config_setting_get_member(g, "width"))
        return fail(c, config_setting_get_member(g, "width"), "a cylinder's width is its way round, 2 pi radius: give 'radius' instead");
    s->width = 2 * M_PI * s->radius;
    const config_setting_t *hs = config_setting_get_member(sh, "height");
    if (hs && get_length(c, hs, 1e-6, 1e6, &s->height))
        return -1;
    /* a part of the way round: [from, to] degrees, laid out as a chart
     * (an arc of the cylinder, its uvs the unrolled arc's) */
    s->angle[0] = 0, s->angle[1] = 360;
    const config_setting_t *an = config_setting_get_member(sh, "angle");
    if (!an)
        return 0;
    if (get_vec(c, an, 2, -360, 720, 0, s->angle))
        return -1;
    if (!(s->angle[1] - s->angle[0] >= 1 && s->angle[1] - s->angle[0] <= 360))
        return fail(c, an, "'shape.angle' must be [from, to] in degrees, to 1 to 360 above from");
    if (s->angle[1] - s->angle[0] >= 360)
        return 0; /* all the way round: the cylinder itself */
    PeelChart chart;
    PeelError why;
    s->arc_height = s->height;
    return take_chart(c, an, "shape.angle", s, peel_chart_arc(s->radius, s->height, s->angle[0], s->angle[1], &chart, &why),
                      &chart, &why);
}

/* --set KEY=VALUE: change the parsed tree before it is read, so the same
 * validation applies. */
/* A number as a scene file writes it, decimal only: [+-]digits[.digits]
 * [e[+-]digits]. Not nan, inf or hex (strtod takes those; a value that is
 * not a number stays a string and fails the key's type check). */
static int strict_number(const char *s, double *out, int *is_int)
{
    const char *p = s;
    int digits = 0;
    *is_int = 1;
    if (*p == '+' || *p == '-')
        p++;
    while (isdigit((unsigned char)*p))
        p++, digits++;
    if (*p == '.') {
        *is_int = 0;
        p++;
        while (isdigit((unsigned char)*p))
            p++, digits++;
    }
    if (!digits)
        return 0;
    if (*p == 'e' || *p == 'E') {
        *is_int = 0;
        p++;
        if (*p == '+' || *p == '-')
            p++;
        if (!isdigit((unsigned char)*p))
            return 0;
        while (isdigit((unsigned char)*p))
            p++;
    }
    if (*p)
        return 0;
    errno = 0;
    *out = strtod(s, NULL);
    return errno == 0 && peel_is_valid(*out);
}

/* A key path: components of letters, digits and _, joined by dots. */
static int valid_key(const char *k)
{
    int comp = 0;
    for (const char *p = k;; p++) {
        if (*p == '.' || *p == 0) {
            if (!comp)
                return 0;
            if (!*p)
                return 1;
            comp = 0;
        } else if (isalnum((unsigned char)*p) || *p == '_') {
            comp++;
        } else {
            return 0;
        }
    }
}

/* A copy of src (a group, list, array or scalar) as member name of parent
 * (name NULL inside a list or array). NULL when libconfig refuses. */
static config_setting_t *copy_setting(config_setting_t *parent, const char *name,
                                      const config_setting_t *src)
{
    int t = config_setting_type(src);
    config_setting_t *d = config_setting_add(parent, name, t);
    if (!d)
        return NULL;
    switch (t) {
    case CONFIG_TYPE_GROUP:
    case CONFIG_TYPE_LIST:
    case CONFIG_TYPE_ARRAY:
        for (int i = 0; i < config_setting_length(src); i++) {
            const config_setting_t *e = config_setting_get_elem(src, (unsigned)i);
            if (!copy_setting(d, t == CONFIG_TYPE_GROUP ? config_setting_name(e) : NULL, e))
                return NULL;
        }
        break;
    case CONFIG_TYPE_INT: config_setting_set_int(d, config_setting_get_int(src)); break;
    case CONFIG_TYPE_INT64: config_setting_set_int64(d, config_setting_get_int64(src)); break;
    case CONFIG_TYPE_FLOAT: config_setting_set_float(d, config_setting_get_float(src)); break;
    case CONFIG_TYPE_BOOL: config_setting_set_bool(d, config_setting_get_bool(src)); break;
    case CONFIG_TYPE_STRING: config_setting_set_string(d, config_setting_get_string(src)); break;
    default: break;
    }
    return d;
}

/* The paint field a --set key lies in (paint.adhesion for
 * paint.adhesion.noise.scale), or NULL. */
static const Key *field_of_path(const char *key)
{
    for (size_t k = 0; k < N_KEYS; k++) {
        size_t n = strlen(keys[k].path);
        if (keys[k].kind == K_FIELD && !strncmp(key, keys[k].path, n) && (!key[n] || key[n] == '.'))
            return &keys[k];
    }
    return NULL;
}

/* A --set value as a setting of parent: a number, true/false, a list of
 * numbers [a, b, ...], else a string (the key's check refuses what does
 * not fit). */
static config_setting_t *add_value(config_setting_t *parent, const char *part, const char *val)
{
    double d = 0;
    int is_int = 0, is_num = strict_number(val, &d, &is_int);
    config_setting_t *e;
    size_t n = strlen(val);
    if (n >= 2 && val[0] == '[' && val[n - 1] == ']') {
        e = config_setting_add(parent, part, CONFIG_TYPE_ARRAY);
        char items[1024];
        snprintf(items, sizeof items, "%.*s", (int)(n - 2), val + 1);
        char *save = NULL;
        for (char *it = strtok_r(items, ",", &save); e && it; it = strtok_r(NULL, ",", &save)) {
            while (isspace((unsigned char)*it))
                it++;
            char *end = it + strlen(it);
            while (end > it && isspace((unsigned char)end[-1]))
                *--end = 0;
            double x;
            int xi;
            config_setting_t *x_s;
            if (!strict_number(it, &x, &xi) || !(x_s = config_setting_add(e, NULL, CONFIG_TYPE_FLOAT)))
                return NULL;
            config_setting_set_float(x_s, x);
        }
        return e;
    }
    is_int = is_num && is_int;
    if (is_int)
        e = config_setting_add(parent, part, CONFIG_TYPE_INT64);
    else if (is_num)
        e = config_setting_add(parent, part, CONFIG_TYPE_FLOAT);
    else if (!strcmp(val, "true") || !strcmp(val, "false"))
        e = config_setting_add(parent, part, CONFIG_TYPE_BOOL);
    else
        e = config_setting_add(parent, part, CONFIG_TYPE_STRING);
    if (!e)
        return NULL;
    if (is_int)
        config_setting_set_int64(e, (long long)strtoll(val, NULL, 10));
    else if (is_num)
        config_setting_set_float(e, d);
    else if (config_setting_type(e) == CONFIG_TYPE_BOOL)
        config_setting_set_bool(e, !strcmp(val, "true"));
    else
        config_setting_set_string(e, val);
    return e;
}

/* Before a --set inside a paint field that the surface takes from the
 * defaults group: the surface gets its own copy of that field, so that
 * setting its value keeps the defaults' texture and noise. */
static int own_field(config_setting_t *g, config_setting_t *defaults, const Key *field)
{
    if (!field || !defaults || config_setting_lookup(g, field->path))
        return 0;
    const config_setting_t *src = config_setting_lookup(defaults, field->path);
    if (!src || !config_setting_is_group(src))
        return 0;
    char grp[64];
    const char *dot = strchr(field->path, '.');
    snprintf(grp, sizeof grp, "%.*s", (int)(dot - field->path), field->path);
    config_setting_t *pg = config_setting_get_member(g, grp);
    if (!pg)
        pg = config_setting_add(g, grp, CONFIG_TYPE_GROUP);
    if (!pg || !config_setting_is_group(pg))
        return pg ? 0 : -1; /* not a group: the key's check will say so */
    return copy_setting(pg, dot + 1, src) ? 0 : -1;
}

/* KEY=VAL under parent (a surface group, or a layer's): the groups of the
 * path walked or made; field_key the path of KEY's field relative to
 * parent (a number for a field given as a group sets its value). */
static int set_under(Ctx *c, config_setting_t *parent, const char *key, const char *val, const char *field_key,
                     const char *arg)
{
    char path[512];
    snprintf(path, sizeof path, "%s", key);
    char *save = NULL, *part = strtok_r(path, ".", &save);
    while (part) {
        char *next = strtok_r(NULL, ".", &save);
        config_setting_t *e = config_setting_get_member(parent, part);
        if (next) {
            if (e && !config_setting_is_group(e)) {
                /* a constant field opened up into a group */
                double v = 0;
                int had = config_setting_type(e) == CONFIG_TYPE_FLOAT ||
                          config_setting_type(e) == CONFIG_TYPE_INT;
                if (had)
                    v = config_setting_type(e) == CONFIG_TYPE_FLOAT ? config_setting_get_float(e)
                                                                    : (double)config_setting_get_int(e);
                config_setting_remove(parent, part);
                e = config_setting_add(parent, part, CONFIG_TYPE_GROUP);
                if (e && had)
                    config_setting_set_float(config_setting_add(e, "value", CONFIG_TYPE_FLOAT), v);
            }
            if (!e)
                e = config_setting_add(parent, part, CONFIG_TYPE_GROUP);
            if (!e) {
                peel_error_set(c->err, NULL, 0, "--set '%s': bad key", arg);
                return -1;
            }
            parent = e;
        } else {
            /* a number for a field given as a group { value; noise; ... }:
             * its value, keeping the rest */
            double d;
            int is_int;
            if (e && config_setting_is_group(e) && field_key && !strcmp(key, field_key) &&
                strict_number(val, &d, &is_int)) {
                parent = e;
                part = "value";
                e = config_setting_get_member(parent, part);
            }
            if (e)
                config_setting_remove(parent, part);
            if (!add_value(parent, part, val)) {
                peel_error_set(c->err, NULL, 0, "--set '%s': bad key or value (a list is [n, n, ...] of numbers)", arg);
                return -1;
            }
        }
        part = next;
    }
    return 0;
}

/* --set layers.N.KEY=VAL on surface g: layer N's entry (copied from the
 * defaults' layers when the surface has none of its own), a field it
 * does not name copied in from the paint it starts from (so that a value
 * keeps that field's noise and texture, as --set paint.KEY does). */
static int set_layer(Ctx *c, config_setting_t *g, config_setting_t *defaults, const char *nm, const char *key,
                     const char *val, const char *arg)
{
    const char *p = key + 7; /* past "layers." */
    char *end;
    long n = strtol(p, &end, 10);
    if (end == p || *end != '.' || !end[1]) {
        peel_error_set(c->err, NULL, 0, "--set '%s': a layer's key is layers.N.KEY, N from 1 (layers.2.adhesion)", arg);
        return -1;
    }
    const char *rest = end + 1;
    config_setting_t *ls = config_setting_get_member(g, "layers");
    const config_setting_t *dl = defaults ? config_setting_get_member(defaults, "layers") : NULL;
    if (!ls && dl && !(ls = copy_setting(g, "layers", dl))) {
        peel_error_set(c->err, NULL, 0, "--set '%s': out of memory", arg);
        return -1;
    }
    int have = ls && config_setting_is_list(ls) ? config_setting_length(ls) : 0;
    if (n < 1 || n > have) {
        peel_error_set(c->err, NULL, 0, "--set '%s': surface '%s' has %d layer%s (give them in the scene: layers = ( ... ))",
                       arg, nm, have ? have : 1, have > 1 ? "s" : "");
        return -1;
    }
    config_setting_t *entry = config_setting_get_elem(ls, (unsigned)(n - 1));
    if (!config_setting_is_group(entry))
        return 0; /* read_layers says what is wrong with it */
    char fp[300];
    snprintf(fp, sizeof fp, "paint.%s", rest);
    const Key *field = field_of_path(fp);
    const char *fname = field ? field->path + 6 : NULL;
    if (fname && !config_setting_get_member(entry, fname)) {
        const config_setting_t *src = config_setting_lookup(g, field->path);
        if (!src && defaults)
            src = config_setting_lookup(defaults, field->path);
        if (src && config_setting_is_group(src) && !copy_setting(entry, fname, src)) {
            peel_error_set(c->err, NULL, 0, "--set '%s': out of memory", arg);
            return -1;
        }
    }
    return set_under(c, entry, rest, val, fname, arg);
}

static int apply_set(Ctx *c, config_t *cfg, const char *arg)
{
    char buf[1024];
    if (strlen(arg) >= sizeof buf) {
        peel_error_set(c->err, NULL, 0, "--set: '%.40s...' is longer than %d characters", arg, (int)sizeof buf - 1);
        return -1;
    }
    snprintf(buf, sizeof buf, "%s", arg);
    char *eq = strchr(buf, '=');
    if (!eq || eq == buf) {
        peel_error_set(c->err, NULL, 0, "--set '%s': expected KEY=VALUE", arg);
        return -1;
    }
    *eq = 0;
    char *key = buf, *val = eq + 1, *only = NULL;
    char *colon = strchr(key, ':');
    if (colon) {
        *colon = 0;
        only = key;
        key = colon + 1;
    }
    if (!valid_key(key) || (only && !only[0])) {
        peel_error_set(c->err, NULL, 0, "--set '%s': expected [SURFACE:]KEY=VALUE with KEY like paint.adhesion", arg);
        return -1;
    }
    config_setting_t *list = config_lookup(cfg, "surfaces");
    if (!list) {
        peel_error_set(c->err, NULL, 0, "--set '%s': the scene has no surfaces", arg);
        return -1;
    }
    config_setting_t *defaults = config_lookup(cfg, "defaults");
    if (defaults && !config_setting_is_group(defaults))
        defaults = NULL;
    const Key *field = field_of_path(key);
    int matched = 0;
    for (int i = 0; i < config_setting_length(list); i++) {
        config_setting_t *g = config_setting_get_elem(list, (unsigned)i);
        const char *nm = NULL;
        char unnamed[32];
        if (!config_setting_lookup_string(g, "name", &nm)) {
            snprintf(unnamed, sizeof unnamed, "s%d", i + 1); /* as the surface will be named */
            nm = unnamed;
        }
        if (only && strcmp(nm, only) != 0)
            continue;
        matched++;
        if (config_setting_is_group(g) && own_field(g, defaults, field)) {
            peel_error_set(c->err, NULL, 0, "--set '%s': out of memory", arg);
            return -1;
        }
        if (!strncmp(key, "layers.", 7)) {
            if (set_layer(c, g, defaults, nm, key, val, arg))
                return -1;
            continue;
        }
        if (set_under(c, g, key, val, field ? field->path : NULL, arg))
            return -1;
    }
    if (!matched) {
        peel_error_set(c->err, NULL, 0, "--set '%s': no surface named '%s'", arg, only ? only : "");
        return -1;
    }
    return 0;
}

static void set_dir_and_name(PeelScene *scene, const char *path)
{
    snprintf(scene->path, sizeof scene->path, "%s", path);
    snprintf(scene->dir, sizeof scene->dir, "%s", path);
    char *slash = strrchr(scene->dir, '/');
    if (slash)
        *slash = 0;
    else
        snprintf(scene->dir, sizeof scene->dir, ".");
    const char *b = strrchr(path, '/');
    b = b ? b + 1 : path;
    snprintf(scene->name, sizeof scene->name, "%s", b);
    char *dot = strrchr(scene->name, '.');
    if (dot)
        *dot = 0;
}

/* libconfig keeps only the low 32 bits of a plain integer that does not
 * fit (99999999999999 reads as 276447231), silently; find such literals in
 * the text first, outside strings and comments (and any NUL byte). */
static int check_big_integers(const char *path, FILE *f, PeelError *err)
{
    int line = 1, in_str = 0, c, prev = ' ';
    char num[64];
    int n = 0;
    while ((c = fgetc(f)) != EOF) {
        /* a NUL byte: not text (libconfig would read a string, or an
         * @include path, as cut there) */
        if (c == 0) {
            peel_error_set(err, path, line, "a NUL byte: a scene file is text");
            return -1;
        }
        if (in_str) {
            if (c == '\\') {
                fgetc(f);
                continue;
            }
            if (c == '"')
                in_str = 0;
            if (c == '\n')
                line++;
            prev = c;
            continue;
        }
        if (c == '"') {
            in_str = 1;
            continue;
        }
        if (c == '#' || (c == '/' && prev == '/')) {
            while ((c = fgetc(f)) != EOF && c != '\n')
                ;
            line++;
            prev = ' ';
            n = 0;
            continue;
        }
        if (isdigit(c) && n < 60 && (n > 0 || !(isalnum(prev) || prev == '.' || prev == '_'))) {
            num[n++] = (char)c;
        } else if (n == 1 && num[0] == '0' && (c == 'x' || c == 'X')) {
            /* a hex literal: libconfig keeps only the low 32 bits of one
             * above 0x7fffffff without an L */
            char hex[64];
            int nh = 0;
            while ((c = fgetc(f)) != EOF && isxdigit(c) && nh < 60)
                hex[nh++] = (char)c;
            hex[nh] = 0;
            if (c != 'L' && nh > 0 && strtoull(hex, NULL, 16) > 0x7fffffffULL) {
                peel_error_set(err, path, line, "integer 0x%s is too large for a plain integer (at most 0x7fffffff; larger ones need an L suffix)", hex);
                return -1;
            }
            if (c == '\n')
                line++;
            if (c == EOF)
                break;
            n = 0;
        } else if (n > 0) {
            num[n] = 0;
            int is_float = c == '.' || c == 'e' || c == 'E' || c == 'L' || c == 'x' || c == 'X';
            if (!is_float && n >= 10 && strtod(num, NULL) > 2147483647.0) {
                peel_error_set(err, path, line, "integer %s is too large for a plain integer (at most 2147483647; larger ones need an L suffix)", num);
                return -1;
            }
            n = 0;
        }
        if (c == '\n')
            line++;
        prev = c;
    }
    rewind(f);
    return 0;
}

/* A scene file or an included one must be a regular file of sane size:
 * a folder, a FIFO or a device would hang libconfig or confuse it. */
#define SCENE_MAX_BYTES (64L << 20)
#define MAX_INCLUDE_DEPTH 10
static int check_scene_file(const char *path, const char *from, int line, PeelError *err)
{
    struct stat st;
    const char *what = NULL;
    if (stat(path, &st) != 0)
        what = strerror(errno);
    else if (S_ISDIR(st.st_mode))
        what = "is a folder, not a scene file";
    else if (!S_ISREG(st.st_mode))
        what = "not a regular file: a scene is read from a file"; /* a pipe, a FIFO, a device */
    else if (st.st_size > SCENE_MAX_BYTES)
        what = "larger than 64 MB: not a scene file";
    if (!what)
        return 0;
    if (from)
        peel_error_set(err, from, line, "@include \"%s\": %s", path, what);
    else
        peel_error_set(err, path, 0, "%s", what);
    return -1;
}

/* Every @include of file, before libconfig follows it: each is a regular
 * file (found, as libconfig finds it, in the scene's folder unless its
 * path is absolute) with no too-large integer, and so are its own, at
 * most MAX_INCLUDE_DEPTH deep. */
static int check_includes(const char *file, const char *dir, int depth, PeelError *err)
{
    FILE *f = fopen(file, "r");
    if (!f) {
        peel_error_set(err, file, 0, "cannot open: %s", strerror(errno));
        return -1;
    }
    char buf[4096];
    int line = 0, rc = 0;
    while (!rc && fgets(buf, sizeof buf, f)) {
        line++;
        const char *p = buf + strspn(buf, " \t");
        if (strncmp(p, "@include", 8) != 0)
            continue;
        p = strchr(p + 8, '"');
        const char *q = p ? strchr(p + 1, '"') : NULL;
        if (!q)
            continue; /* libconfig reports the syntax */
        char inc[4096], path[8192];
        snprintf(inc, sizeof inc, "%.*s", (int)(q - p - 1), p + 1);
        snprintf(path, sizeof path, "%s/%s", dir, inc);
        if (inc[0] == '/') {
            /* libconfig puts the include folder before any path */
            peel_error_set(err, file, line, "@include \"%s\": give a path relative to the folder of the scene", inc);
            rc = -1;
        } else if (depth >= MAX_INCLUDE_DEPTH) {
            peel_error_set(err, file, line, "@include nested more than %d deep", MAX_INCLUDE_DEPTH);
            rc = -1;
        } else if (check_scene_file(path, file, line, err)) {
            rc = -1;
        } else {
            FILE *g = fopen(path, "r");
            if (!g) {
                peel_error_set(err, file, line, "@include \"%s\": %s", path, strerror(errno));
                rc = -1;
            } else {
                rc = check_big_integers(path, g, err);
                fclose(g);
                rc = rc || check_includes(path, dir, depth + 1, err);
            }
        }
    }
    fclose(f);
    return rc;
}

/* Every surface's textures, each file loaded once and shared by the
 * fields that name it; then the whole run against --max-memory: the
 * textures, and the largest surface once for each thread that may
 * simulate one at the same time. */
static int load_textures(Ctx *c, PeelScene *scene, config_setting_t *list, const PeelSceneOptions *opt)
{
    int n = scene->n_surfaces, n_owners = 0;
    PeelFieldDef **owners = malloc(sizeof *owners * (size_t)n * MAX_FIELDS);
    if (!owners) {
        peel_error_set(c->err, NULL, 0, "out of memory");
        return -1;
    }
    double textures = 0, largest = 0;
    int rc = 0;
    for (int i = 0; i < n && !rc; i++) {
        PeelSurfaceDef *s = &scene->surfaces[i];
        PeelFieldDef *fl[MAX_FIELDS];
        int nfl = def_fields(s, fl);
        for (int k = 0; k < nfl && !rc; k++) {
            if (!fl[k]->texture.file)
                continue;
            int o = 0;
            while (o < n_owners && strcmp(owners[o]->texture.file, fl[k]->texture.file))
                o++;
            if (o < n_owners) {
                rc = peel_field_share(fl[k], owners[o], scene->dir, c->err);
            } else if (!(rc = peel_field_load(fl[k], scene->dir, c->err))) {
                owners[n_owners++] = fl[k];
                textures += peel_field_texture_bytes(fl[k]);
            }
            if (rc) {
                /* FILE:LINE: 'paint.stress.texture.file' (surface 's'): what the loader said */
                PeelError why = *c->err;
                peel_error_set(c->err, c->file, fl[k]->texture.line, "'%s.texture.file' (surface '%s'): %s",
                               field_path(s, fl[k]), s->name, why.msg);
            }
        }
        largest = fmax(largest, peel_grid_bytes(s) + (double)s->mask.width * s->mask.height * 2.0);
    }
    free(owners);
    if (rc)
        return -1;
    int threads = opt->threads > 1 ? (opt->threads < n ? opt->threads : n) : 1;
    double mb = (textures + threads * largest) / (1024.0 * 1024.0);
    if (mb > opt->max_memory_mb)
        return fail(c, list, "the run would need %.0f MB (textures %.0f MB, %d surface(s) at a time of up to %.0f MB), above the limit of %.0f MB (--max-memory)",
                    mb, textures / (1024.0 * 1024.0), threads, largest / (1024.0 * 1024.0), opt->max_memory_mb);
    return 0;
}

/* Lengths that the grid cannot resolve: relax_dist or a noise finer than
 * a cell works, but not as the scene means (the spacing and the pattern
 * are set by the cells then). */
static void warn_scales(PeelScene *scene, const PeelSurfaceDef *s)
{
    const PeelUnit *u = &s->unit;
    char what[200] = "";
    /* a chart that stretches one way much more than the other: the
     * pattern is measured on the object, but its cells are long one way */
    if (s->chart && s->chart->anisotropic > 0.1 && scene->n_warnings < 8) {
        char shown[200];
        peel_printable(s->mesh_file, shown, sizeof shown);
        snprintf(scene->warnings[scene->n_warnings++], sizeof scene->warnings[0],
                 "surface '%s': the uvs of '%s' stretch %.0f %% of its area over %g x more one way than the other, so "
                 "its cells are that much longer one way on the object (README, \"Shapes\")",
                 s->name, shown, 100 * s->chart->anisotropic, PEEL_STRETCHED);
    }
    /* on a chart, D_r is shortest on it where it is most stretched */
    double dr = s->paint.relax_dist.value / (s->chart ? s->chart->scale_max : 1);
    if (dr < s->cell_size)
        snprintf(what, sizeof what, "paint.relax_dist (%g %s%s)", peel_unit_from_metres(u, s->paint.relax_dist.value), u->name,
                 s->chart ? ", over the chart's largest scale" : "");
    for (size_t k = 0; k < N_KEYS && !what[0]; k++) {
        const PeelFieldDef *f = (const PeelFieldDef *)((const char *)s + keys[k].off);
        if (keys[k].kind == K_FIELD && f->noise.enabled && f->noise.scale < s->cell_size)
            snprintf(what, sizeof what, "%s.noise.scale (%g %s)", keys[k].path, peel_unit_from_metres(u, f->noise.scale), u->name);
    }
    if (!what[0] || scene->n_warnings >= 8)
        return;
    snprintf(scene->warnings[scene->n_warnings++], sizeof scene->warnings[0],
             "surface '%s': %s is smaller than a cell (%g %s): the grid cannot resolve it%s", s->name, what,
             peel_unit_from_metres(u, s->cell_size), u->name,
             u->metres == 1 ? " (are the lengths in another unit than metres? see 'units')" : "");
}

int peel_scene_read(const char *path, const PeelSceneOptions *opt,
                    PeelScene *scene, PeelError *err)
{
    memset(scene, 0, sizeof *scene);
    Ctx c = {path, err, peel_unit_metres(), NULL};
    struct stat st;
    if (stat(path, &st) == 0 && check_scene_file(path, NULL, 0, err))
        return -1;
    FILE *f = fopen(path, "r");
    if (!f) {
        peel_error_set(err, path, 0, "cannot open scene: %s", strerror(errno));
        return -1;
    }
    set_dir_and_name(scene, path);
    c.dir = scene->dir;
    if (check_big_integers(path, f, err) || check_includes(path, scene->dir, 0, err)) {
        fclose(f);
        return -1;
    }
    config_t cfg;
    config_init(&cfg);
    /* includes are found beside the scene, as textures are */
    config_set_include_dir(&cfg, scene->dir);
    int ok = config_read(&cfg, f);
    fclose(f);
    if (!ok) {
        /* an error inside an included file names that file */
        const char *in = config_error_file(&cfg);
        char inc[8192];
        snprintf(inc, sizeof inc, "%s/%s", scene->dir, in ? in : "");
        const char *text = config_error_text(&cfg);
        const char *hint = strcmp(text, "syntax error") ? "" :
                           " (a missing ';', '=' or quote, or an unclosed '{', '(' or '[', on this line or the one before)";
        peel_error_set(err, in && strcmp(in, path) ? inc : path, config_error_line(&cfg), "%s%s", text, hint);
        config_destroy(&cfg);
        return -1;
    }
    int rc = -1;
    config_setting_t *root = config_root_setting(&cfg);
    static const char *top_keys[] = {"name", "units", "defaults", "surfaces"};
    if (check_known(&c, root, top_keys, 4, "the scene"))
        goto done;
    c.unit = peel_unit_metres();
    config_setting_t *us = config_setting_get_member(root, "units");
    if (us) {
        const char *un = config_setting_get_string(us);
        if (!un || !peel_unit_of(un, &c.unit)) {
            fail(&c, us, "'units' must be \"m\", \"cm\", \"mm\" or \"in\"");
            goto done;
        }
    }
    scene->unit = c.unit;
    const char *nm;
    config_setting_t *ns = config_setting_get_member(root, "name");
    if (ns) {
        if (!(nm = config_setting_get_string(ns)) || !valid_name(nm)) {
            fail(&c, ns, "scene 'name' must be an identifier string");
            goto done;
        }
        snprintf(scene->name, sizeof scene->name, "%s", nm);
    } else if (!valid_name(scene->name)) {
        fail(&c, NULL, "the file name '%s' is not an identifier; give the scene a 'name'", scene->name);
        goto done;
    }
    if (opt->prefix) {
        /* --prefix: the outputs' and identifiers' name */
        if (!valid_name(opt->prefix)) {
            char shown[128];
            peel_printable(opt->prefix, shown, sizeof shown);
            peel_error_set(err, NULL, 0, "--prefix '%s' must be an identifier (a letter, then letters, digits or _; at most 40)", shown);
            goto done;
        }
        snprintf(scene->name, sizeof scene->name, "%s", opt->prefix);
    }
    for (int i = 0; i < opt->n_sets; i++)
        if (apply_set(&c, &cfg, opt->sets[i]))
            goto done;
    config_setting_t *defaults = config_setting_get_member(root, "defaults");
    if (defaults && !config_setting_is_group(defaults)) {
        fail(&c, defaults, "'defaults' must be a group");
        goto done;
    }
    if (defaults && config_setting_get_member(defaults, "name")) {
        fail(&c, config_setting_get_member(defaults, "name"), "'name' cannot be a default: each surface has its own");
        goto done;
    }
    if (defaults && check_surface_keys(&c, defaults, ""))
        goto done;
    config_setting_t *list = config_setting_get_member(root, "surfaces");
    if (!list || !config_setting_is_aggregate(list) || config_setting_length(list) == 0) {
        fail(&c, list, "the scene needs 'surfaces', a list of one or more groups");
        goto done;
    }
    int n = config_setting_length(list);
    if (n > 10000) {
        fail(&c, list, "at most 10000 surfaces");
        goto done;
    }
    scene->surfaces = calloc((size_t)n, sizeof *scene->surfaces);
    if (!scene->surfaces) {
        fail(&c, list, "out of memory");
        goto done;
    }
    for (int i = 0; i < n; i++) {
        config_setting_t *g = config_setting_get_elem(list, (unsigned)i);
        if (!config_setting_is_group(g)) {
            fail(&c, g, "each surface must be a group { ... }");
            goto done;
        }
        if (check_surface_keys(&c, g, ""))
            goto done;
        /* counted before it is read, so a half-read surface is freed too */
        scene->n_surfaces = i + 1;
        if (read_surface(&c, g, defaults, i, opt, &scene->surfaces[i]))
            goto done;
        for (int j = 0; j < i; j++)
            if (!strcmp(scene->surfaces[j].name, scene->surfaces[i].name)) {
                fail(&c, g, "two surfaces are named '%s'", scene->surfaces[i].name);
                goto done;
            }
    }
    if (opt->load_textures && load_textures(&c, scene, list, opt))
        goto done;
    for (int i = 0; i < n; i++)
        warn_scales(scene, &scene->surfaces[i]);
    for (int i = 0; i < n; i++)
        if (check_strengths(&c, &scene->surfaces[i], opt->load_textures))
            goto done;
    rc = 0;
done:
    config_destroy(&cfg);
    if (rc)
        peel_scene_clear(scene);
    return rc;
}

void peel_scene_clear(PeelScene *scene)
{
    for (int i = 0; i < scene->n_surfaces; i++) {
        PeelSurfaceDef *s = &scene->surfaces[i];
        if (s->chart) {
            peel_chart_free(s->chart);
            free(s->chart);
            s->chart = NULL;
        }
        PeelFieldDef *fl[MAX_FIELDS];
        int nfl = def_fields(s, fl);
        for (int k = 0; k < nfl; k++)
            peel_field_release(fl[k]);
    }
    free(scene->surfaces);
    scene->surfaces = NULL;
    scene->n_surfaces = 0;
}

/* A float in libconfig syntax: always with a point, so lists stay of one type. */
static const char *fnum(char *buf, double v)
{
    snprintf(buf, 32, "%.9g", v);
    if (!strpbrk(buf, ".eEn"))
        strcat(buf, ".0");
    return buf;
}

/* A field; a texture's scale 0 ("the whole surface") as the surface's
 * size, which reads back the same. */
static void print_field(FILE *out, const char *ind, const char *name, const PeelFieldDef *f,
                        const PeelSurfaceDef *s, int length)
{
    char a[32], b[32], c[32], d[32], e[32];
    const PeelUnit *u = &s->unit;
    fprintf(out, "%s%s = { value = %s; dir = [%s, %s, %s, %s];", ind, name,
            fnum(a, length ? peel_unit_from_metres(u, f->value) : f->value),
            fnum(b, f->dir[0]), fnum(c, f->dir[1]), fnum(d, f->dir[2]), fnum(e, f->dir[3]));
    if (f->texture.file) {
        const PeelTextureDef *t = &f->texture;
        fprintf(out, "\n%s  texture = { file = \"", ind);
        for (const char *p = t->file; *p; p++) {
            /* in libconfig's string syntax */
            if (*p == '"' || *p == '\\')
                fputc('\\', out);
            fputc(*p, out);
        }
        fprintf(out, "\"; channel = %d; min = %s; max = %s;", t->channel, fnum(a, t->min), fnum(b, t->max));
        fprintf(out, " scale = [%s, %s]; offset = [%s, %s]; repeat = %s; };",
                fnum(a, peel_unit_from_metres(u, t->scale[0] > 0 ? t->scale[0] : s->width)),
                fnum(b, peel_unit_from_metres(u, t->scale[1] > 0 ? t->scale[1] : s->height)),
                fnum(c, peel_unit_from_metres(u, t->offset[0])), fnum(d, peel_unit_from_metres(u, t->offset[1])),
                t->repeat ? "true" : "false");
    }
    if (f->noise.enabled) {
        const PeelNoiseDef *n = &f->noise;
        fprintf(out, "\n%s  noise = { scale = %s; octaves = %d; amplitude = %s; seed = %llu; };", ind,
                fnum(a, peel_unit_from_metres(u, n->scale)), n->octaves, fnum(b, n->amplitude), (unsigned long long)n->seed);
    }
    fprintf(out, " };\n");
}

void peel_scene_print(const PeelScene *scene, FILE *out)
{
    fprintf(out, "name = \"%s\";\n", scene->name);
    if (scene->unit.metres != 1)
        fprintf(out, "units = \"%s\";\n", scene->unit.name);
    fprintf(out, "surfaces = (\n");
    for (int i = 0; i < scene->n_surfaces; i++) {
        const PeelSurfaceDef *s = &scene->surfaces[i];
        fprintf(out, "  {\n    name = \"%s\";\n", s->name);
        if (s->shape == PEEL_SHAPE_CYLINDER) {
            char a[32], b[32], a0[32], a1[32];
            fprintf(out, "    shape = { type = \"cylinder\"; radius = %s; height = %s;",
                    fnum(a, peel_unit_from_metres(&s->unit, s->radius)),
                    fnum(b, peel_unit_from_metres(&s->unit, s->chart ? s->arc_height : s->height)));
            if (s->chart)
                fprintf(out, " angle = [%s, %s];", fnum(a0, s->angle[0]), fnum(a1, s->angle[1]));
            fprintf(out, " };\n");
        } else if (s->shape == PEEL_SHAPE_MESH) {
            char shown[sizeof s->mesh_file * 4];
            peel_printable(s->mesh_file, shown, sizeof shown);
            fprintf(out, "    shape = { type = \"mesh\"; file = \"%s\"; };\n", shown);
        } else if (s->shape == PEEL_SHAPE_BOX) {
            char a[32], b[32], d[32];
            fprintf(out, "    shape = { type = \"box\"; size = [%s, %s, %s]; };\n", fnum(a, peel_unit_from_metres(&s->unit, s->box[0])),
                    fnum(b, peel_unit_from_metres(&s->unit, s->box[1])), fnum(d, peel_unit_from_metres(&s->unit, s->box[2])));
        } else if (s->shape == PEEL_SHAPE_SPHERE) {
            char a[32], lo[32], hi[32];
            if (s->latitude[0] > -90 || s->latitude[1] < 90)
                fprintf(out, "    shape = { type = \"sphere\"; radius = %s; latitude = [%s, %s]; };\n",
                        fnum(a, peel_unit_from_metres(&s->unit, s->radius)), fnum(lo, s->latitude[0]), fnum(hi, s->latitude[1]));
            else
                fprintf(out, "    shape = { type = \"sphere\"; radius = %s; };\n", fnum(a, peel_unit_from_metres(&s->unit, s->radius)));
        }
        char group[64] = "";
        for (size_t k = 0; k < N_KEYS; k++) {
            const Key *key = &keys[k];
            if (!strcmp(key->path, "cells"))
                continue;
            /* a cylinder's size is its shape's */
            if (s->shape != PEEL_SHAPE_PLANE && (!strcmp(key->path, "width") || !strcmp(key->path, "height")))
                continue;
            if (key->off == offsetof(PeelSurfaceDef, paint.strength_crack) && !s->paint.has_strength_crack)
                continue;
            const char *dot = strchr(key->path, '.');
            size_t gl = dot ? (size_t)(dot - key->path) : 0;
            if (strlen(group) != gl || strncmp(group, key->path, gl)) {
                if (group[0])
                    fprintf(out, "    };\n");
                snprintf(group, sizeof group, "%.*s", (int)gl, key->path);
                if (gl)
                    fprintf(out, "    %s = {\n", group);
            }
            const char *leaf = dot ? dot + 1 : key->path;
            const char *ind = gl ? "      " : "    ";
            const char *base = (const char *)s + key->off;
            if (key->kind == K_FIELD)
                print_field(out, ind, leaf, (const PeelFieldDef *)base, s, key->length);
            else if (key->kind == K_INT && key->off == offsetof(PeelSurfaceDef, seed))
                fprintf(out, "%s%s = %lld;\n", ind, leaf, s->seed);
            else if (key->kind == K_INT)
                fprintf(out, "%s%s = %d;\n", ind, leaf, *(const int *)base);
            else if (key->kind == K_BOOL)
                fprintf(out, "%s%s = %s;\n", ind, leaf, *(const int *)base ? "true" : "false");
            else {
                char nb[32];
                double v = *(const double *)base;
                fprintf(out, "%s%s = %s;\n", ind, leaf, fnum(nb, key->length ? peel_unit_from_metres(&s->unit, v) : v));
            }
        }
        if (group[0])
            fprintf(out, "    };\n");
        /* the layers below, each in full (the top one is the paint above) */
        if (s->layers > 1) {
            fprintf(out, "    layers = (\n      { },\n");
            for (int l = 0; l + 1 < s->layers; l++) {
                PeelPaintDef *p = (PeelPaintDef *)&s->below[l];
                fprintf(out, "      {\n");
                for (size_t k = 0; k < N_KEYS; k++) {
                    const Key *key = &keys[k];
                    if (!is_paint_key(key) || (key->off == offsetof(PeelSurfaceDef, paint.strength_crack) && !p->has_strength_crack))
                        continue;
                    if (key->kind == K_FIELD)
                        print_field(out, "        ", key->path + 6, paint_member(p, key), s, key->length);
                    else {
                        char nb[32];
                        double v = *(const double *)paint_member(p, key);
                        fprintf(out, "        %s = %s;\n", key->path + 6,
                                fnum(nb, key->length ? peel_unit_from_metres(&s->unit, v) : v));
                    }
                }
                fprintf(out, "      }%s\n", l + 2 < s->layers ? "," : "");
            }
            fprintf(out, "    );\n");
        }
        fprintf(out, "  }%s\n", i + 1 < scene->n_surfaces ? "," : "");
    }
    fprintf(out, ");\n");
}
