/* A scene file read into surface defs through libconfig, following the
 * schema table: every key checked for its type and range, the defaults
 * group under each surface, the derived values resolved. What needs the
 * grid's knowledge (memory, strengths where the grid holds them) is the
 * model stage's (model/limits.h). */
#include "scene/scene.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "io/infile.h"
#include "scene/file_check.h"
#include "scene/schema.h"
#include "scene/set.h"
#include "scene/shape.h"
#include "shape/chart.h"
#include "core/alloc.h"

static const char *field_keys[] = {"value", "dir", "texture", "noise", "exposure"};
static const char *texture_keys[] = {"file", "channel", "min", "max", "scale", "offset", "repeat"};
static const char *noise_keys[] = {"scale", "octaves", "amplitude", "seed"};

/* A number of key k's range, a length in the scene's units for a length. */
static int read_number(PeelReader *c, const config_setting_t *s, const PeelKey *k, double *out)
{
    return k->length ? peel_setting_get_length(c, s, k->min, k->max, out) : peel_setting_get_ranged(c, s, k->min, k->max, out);
}

static int read_texture(PeelReader *c, const config_setting_t *g, PeelTextureDef *t)
{
    if (!config_setting_is_group(g))
        return peel_reader_fail(c, g, "'texture' must be a group { file = \"...\"; ... }");
    if (peel_setting_check_known(c, g, texture_keys, 7, "a texture"))
        return -1;
    const config_setting_t *s;
    const char *file = NULL;
    if (!(s = config_setting_get_member(g, "file")) || !(file = config_setting_get_string(s)))
        return peel_reader_fail(c, s ? s : g, "a texture needs 'file', a string");
    if (!file[0] || strlen(file) > 1000)
        return peel_reader_fail(c, s, "texture 'file' must be a non-empty path");
    t->line = peel_setting_line(s);
    t->line_file = peel_setting_source(c, s);
    t->file = strdup(file);
    if (!t->file)
        return peel_reader_fail(c, g, "out of memory");
    double v;
    if ((s = config_setting_get_member(g, "channel"))) {
        if (peel_setting_get_ranged(c, s, -1, 63, &v))
            return -1;
        t->channel = (int)v;
    }
    if ((s = config_setting_get_member(g, "min")) && peel_setting_get_ranged(c, s, -1e9, 1e9, &t->min))
        return -1;
    if ((s = config_setting_get_member(g, "max")) && peel_setting_get_ranged(c, s, -1e9, 1e9, &t->max))
        return -1;
    /* 0: the whole surface; lengths, in the scene's units */
    if ((s = config_setting_get_member(g, "scale")) && peel_setting_get_vec(c, s, 2, 0, 1e9, 1, t->scale))
        return -1;
    if ((s = config_setting_get_member(g, "offset")) && peel_setting_get_vec(c, s, 2, -1e9, 1e9, 1, t->offset))
        return -1;
    if ((s = config_setting_get_member(g, "repeat"))) {
        if (config_setting_type(s) != CONFIG_TYPE_BOOL)
            return peel_reader_fail(c, s, "'repeat' must be true or false");
        t->repeat = config_setting_get_bool(s);
    }
    return 0;
}

static int read_noise(PeelReader *c, const config_setting_t *g, PeelNoiseDef *n)
{
    if (!config_setting_is_group(g))
        return peel_reader_fail(c, g, "'noise' must be a group { scale = ...; ... }");
    if (peel_setting_check_known(c, g, noise_keys, 4, "a noise"))
        return -1;
    const config_setting_t *s;
    double v;
    n->enabled = 1;
    if ((s = config_setting_get_member(g, "scale")) && peel_setting_get_length(c, s, 1e-9, 1e9, &n->scale))
        return -1;
    if ((s = config_setting_get_member(g, "octaves"))) {
        if (peel_setting_get_ranged(c, s, 1, 16, &v))
            return -1;
        n->octaves = (int)v;
    }
    if ((s = config_setting_get_member(g, "amplitude")) && peel_setting_get_ranged(c, s, 0, 100, &n->amplitude))
        return -1;
    if ((s = config_setting_get_member(g, "seed"))) {
        if (peel_setting_get_ranged(c, s, 0, 4294967295.0, &v))
            return -1;
        n->seed = (uint64_t)v;
    }
    return 0;
}

/* A field is a number, or a group { value; dir; texture; noise }. */
static int read_field(PeelReader *c, const config_setting_t *s, const PeelKey *k, PeelFieldDef *f)
{
    *f = peel_field_def_constant(k->def);
    f->exposure = k->exposure;
    if (!config_setting_is_group(s))
        return read_number(c, s, k, &f->value);
    /* a response to exposure (the grid's fields only: not the map's own,
     * which would be to itself, nor brittleness, read after the grid) */
    int responds = !peel_key_is_exposure(k) && k->off != offsetof(PeelSurfaceDef, paint.brittleness);
    if (peel_setting_check_known(c, s, field_keys, responds ? 5 : 4, k->path))
        return -1;
    const config_setting_t *e;
    if ((e = config_setting_get_member(s, "value")) && read_number(c, e, k, &f->value))
        return -1;
    if ((e = config_setting_get_member(s, "dir")) &&
        peel_setting_get_vec(c, e, PEEL_DIRS, 1e-6, 1e6, 0, f->dir))
        return -1;
    if ((e = config_setting_get_member(s, "texture")) && read_texture(c, e, &f->texture))
        return -1;
    if ((e = config_setting_get_member(s, "noise")) && read_noise(c, e, &f->noise))
        return -1;
    /* F to this power: 0.5 a square root, -1 over F */
    if ((e = config_setting_get_member(s, "exposure")) && peel_setting_get_ranged(c, e, -10, 10, &f->exposure))
        return -1;
    return 0;
}

/* Every key of a surface (or the defaults group) must be in the schema:
 * each one that is not is told, and the rest checked. */
static int check_surface_keys(PeelReader *c, const config_setting_t *g, const char *prefix)
{
    int bad = 0;
    for (int i = 0; i < config_setting_length(g); i++) {
        const config_setting_t *e = config_setting_get_elem(g, (unsigned)i);
        char p[256];
        snprintf(p, sizeof p, "%s%s%s", prefix, prefix[0] ? "." : "", config_setting_name(e));
        if (!prefix[0] && (strcmp(p, "name") == 0 || strcmp(p, "shape") == 0 || strcmp(p, "layers") == 0))
            continue; /* read_shape's, read_layers' */
        int found = 0, is_prefix = 0;
        size_t pl = strlen(p);
        for (size_t k = 0; k < PEEL_SCHEMA_KEYS; k++) {
            if (strcmp(peel_schema[k].path, p) == 0)
                found = 1;
            else if (strncmp(peel_schema[k].path, p, pl) == 0 && peel_schema[k].path[pl] == '.')
                is_prefix = 1;
        }
        if (found)
            continue;
        if (is_prefix && config_setting_is_group(e)) {
            if (check_surface_keys(c, e, p))
                bad = -1;
            continue;
        }
        if (is_prefix) {
            bad = peel_reader_fail(c, e, "'%s' must be a group", p);
            continue;
        }
        /* the nearest key of the schema, or group of it, for a hint */
        const char *names[PEEL_SCHEMA_KEYS * 2 + 1];
        char groups[PEEL_SCHEMA_KEYS][32];
        int nn = 0;
        for (size_t k = 0; k < PEEL_SCHEMA_KEYS; k++) {
            names[nn++] = peel_schema[k].path;
            const char *dot = strchr(peel_schema[k].path, '.');
            snprintf(groups[k], sizeof groups[k], "%.*s", dot ? (int)(dot - peel_schema[k].path) : 0, peel_schema[k].path);
            if (groups[k][0])
                names[nn++] = groups[k];
        }
        if (!prefix[0])
            names[nn++] = "name";
        char hint[128];
        peel_setting_suggest(p, names, nn, hint, sizeof hint);
        bad = peel_reader_fail(c, e, "unknown key '%s'%s", p, hint);
    }
    return bad;
}

/* One entry of `layers`: the keys it names over p (the surface's paint). */
static int read_layer(PeelReader *c, const config_setting_t *e, int k, PeelPaintDef *p)
{
    char where[64];
    snprintf(where, sizeof where, "layer %d of 'layers'", k);
    if (!config_setting_is_group(e))
        return peel_reader_fail(c, e, "%s must be a group of paint keys ({ stress = ...; adhesion = ...; })", where);
    const char *names[PEEL_SCHEMA_KEYS];
    int nn = 0;
    for (size_t i = 0; i < PEEL_SCHEMA_KEYS; i++)
        if (peel_key_is_paint(&peel_schema[i]))
            names[nn++] = peel_schema[i].path + 6;
    if (peel_setting_check_known(c, e, names, nn, where))
        return -1;
    for (size_t i = 0; i < PEEL_SCHEMA_KEYS; i++) {
        const PeelKey *key = &peel_schema[i];
        const config_setting_t *v = peel_key_is_paint(key) ? config_setting_get_member(e, key->path + 6) : NULL;
        if (!v)
            continue;
        if (key->kind == PEEL_KEY_FIELD) {
            PeelFieldDef *f = peel_key_paint_member(p, key);
            peel_field_release(f); /* the surface's, copied: this layer names its own */
            if (read_field(c, v, key, f))
                return -1;
            if (f == &p->strength_crack) {
                p->has_strength_crack = 1;
                p->strength_crack_line = peel_setting_line(v);
                p->strength_crack_file = peel_setting_source(c, v);
            }
        } else {
            double x;
            if (read_number(c, v, key, &x))
                return -1;
            *(double *)peel_key_paint_member(p, key) = x;
        }
    }
    return 0;
}

/* `layers = ( {...}, {...} )`, top first: each entry the
 * paint group's keys over the surface's paint (and the defaults'). */
static int read_layers(PeelReader *c, const config_setting_t *g, const config_setting_t *defaults, PeelSurfaceDef *s)
{
    s->layers = 1;
    const config_setting_t *ls = config_setting_get_member(g, "layers");
    if (!ls && defaults)
        ls = config_setting_get_member(defaults, "layers");
    if (!ls)
        return 0;
    int n = config_setting_is_list(ls) ? config_setting_length(ls) : -1;
    if (n < 1 || n > PEEL_MAX_LAYERS)
        return peel_reader_fail(c, ls, "'layers' must be a list ( { ... }, ... ) of 1 to %d paint layers, top first", PEEL_MAX_LAYERS);
    /* the layers below start from the surface's paint, their own texture
     * names copied (each field frees its own) */
    for (int k = 1; k < n; k++) {
        PeelPaintDef *p = &s->below[k - 1];
        *p = s->paint;
        for (size_t i = 0; i < PEEL_SCHEMA_KEYS; i++) {
            PeelFieldDef *f = peel_schema[i].kind == PEEL_KEY_FIELD && peel_key_is_paint(&peel_schema[i]) ? peel_key_paint_member(p, &peel_schema[i]) : NULL;
            if (f && f->texture.file && !(f->texture.file = strdup(f->texture.file))) {
                for (size_t j = 0; j < i; j++)
                    if (peel_schema[j].kind == PEEL_KEY_FIELD && peel_key_is_paint(&peel_schema[j]))
                        peel_field_release(peel_key_paint_member(p, &peel_schema[j]));
                return peel_reader_fail(c, ls, "out of memory");
            }
        }
        s->layers = k + 1; /* freed with the surface from here */
    }
    for (int k = 0; k < n; k++)
        if (read_layer(c, config_setting_get_elem(ls, (unsigned)k), k + 1, k ? &s->below[k - 1] : &s->paint))
            return -1;
    return 0;
}

/* The wear dial (docs/reference.md, "Defaults"): below one half it is the age (0: fresh
 * paint, 0.25: half the scene's run, a few narrow cracks); above, the
 * scene's whole run with weaker adhesion and more cracks, up to 0.8 x the
 * adhesion and 2.5 x max_cracks (or crack_density) at 1 (heavy peeling). Folded into those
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
        s->sim.crack_density *= 1 + 1.5 * t;
    }
}

/* Surface group g (the index-th) over the defaults group: its name, every
 * key of the schema, its shape and layers, the derived values resolved. */
static int read_surface(PeelReader *c, config_setting_t *g, config_setting_t *defaults, int index,
                        const PeelSceneOptions *opt, PeelSurfaceDef *s)
{
    memset(s, 0, sizeof *s);
    s->unit = c->unit;
    /* a bad name or key is told and the next key read: none depends on
     * another (the shape and layers do, so they wait for all of them) */
    int bad = 0;
    const char *nm = NULL;
    const config_setting_t *ns = config_setting_get_member(g, "name");
    snprintf(s->name, sizeof s->name, "s%d", index + 1);
    if (ns) {
        if (!(nm = config_setting_get_string(ns)))
            bad = peel_reader_fail(c, ns, "surface 'name' must be a string");
        else if (!peel_name_is_valid(nm))
            bad = peel_reader_fail(c, ns, "surface name '%s' must be an identifier (a letter, then letters, digits or _; at most 40)", nm);
        else
            snprintf(s->name, sizeof s->name, "%s", nm);
    }
    for (size_t k = 0; k < PEEL_SCHEMA_KEYS; k++) {
        const PeelKey *key = &peel_schema[k];
        const config_setting_t *e = config_setting_lookup(g, key->path);
        if (!e && defaults)
            e = config_setting_lookup(defaults, key->path);
        if (key->kind == PEEL_KEY_FIELD) {
            PeelFieldDef *f = peel_key_member(s, key);
            if (!e) {
                *f = peel_key_default_field(key);
                continue;
            }
            if (read_field(c, e, key, f)) {
                bad = -1;
                continue;
            }
            if (f == &s->paint.strength_crack) {
                s->paint.has_strength_crack = 1;
                s->paint.strength_crack_line = peel_setting_line(e);
                s->paint.strength_crack_file = peel_setting_source(c, e);
            }
            continue;
        }
        if (key->kind == PEEL_KEY_VEC3) {
            double d[3] = {key->vec[0], key->vec[1], key->vec[2]};
            if (e && peel_setting_get_vec(c, e, 3, key->min, key->max, 0, d))
                return -1;
            if (peel_key_set_direction(s, key, d))
                return peel_reader_fail(c, e, "'%s' must be a direction [x, y, z], not of length 0", key->path);
            continue;
        }
        double v = key->def;
        if (e && key->kind == PEEL_KEY_BOOL) {
            if (config_setting_type(e) != CONFIG_TYPE_BOOL) {
                bad = peel_reader_fail(c, e, "'%s' must be true or false", key->path);
                continue;
            }
            v = config_setting_get_bool(e);
        } else if (e && read_number(c, e, key, &v)) {
            bad = -1;
            continue;
        }
        if (key->kind == PEEL_KEY_INT && v != floor(v)) {
            bad = peel_reader_fail(c, e, "'%s' must be a whole number", key->path);
            continue;
        }
        peel_key_set_number(s, key, v);
    }
    if (bad || peel_scene_read_shape(c, g, defaults, s) || read_layers(c, g, defaults, s))
        return -1;
    apply_coverage(s);
    if (peel_surface_def_resolve(s))
        return peel_reader_fail(c, g, "surface '%s' needs cell_size > 0 or cells > 0", s->name);
    if (opt->has_seed)
        s->seed = (long long)((uint64_t)s->seed + (uint64_t)opt->seed) & 0xffffffffLL;
    /* where the model's limits (model/limits.h) point their messages */
    const config_setting_t *ws = config_setting_get_member(g, "width"), *ts = config_setting_get_member(g, "tile");
    s->at.group = peel_setting_at(g);
    s->at.width = peel_setting_at(ws ? ws : g);
    s->at.tile = peel_setting_at(ts ? ts : g);
    s->at_file.group = peel_setting_source(c, g);
    s->at_file.width = peel_setting_source(c, ws ? ws : g);
    s->at_file.tile = peel_setting_source(c, ts ? ts : g);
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

/* A closed mesh whose paint side (its vn, or its faces' winding) was its
 * inside: painted outside (chart.h, turned), said once. */
static void warn_turned(PeelScene *scene, const PeelSurfaceDef *s)
{
    if (!s->chart || !s->chart->turned || scene->n_warnings >= 8)
        return;
    char shown[200];
    peel_printable(s->mesh_file, shown, sizeof shown);
    snprintf(scene->warnings[scene->n_warnings++], sizeof scene->warnings[0],
             "surface '%s': '%s' is closed and faces inwards (its vn, or its faces clockwise seen from outside): "
             "its outside is painted (docs/reference.md, \"Mesh\")",
             s->name, shown);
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
                 "its cells are that much longer one way on the object (docs/reference.md, \"Shapes\")",
                 s->name, shown, 100 * s->chart->anisotropic, PEEL_STRETCHED);
    }
    /* on a chart, D_r is shortest on it where it is most stretched */
    double dr = s->paint.relax_dist.value / (s->chart ? s->chart->scale_max : 1);
    if (dr < s->cell_size)
        snprintf(what, sizeof what, "paint.relax_dist (%g %s%s)", peel_unit_from_metres(u, s->paint.relax_dist.value), u->name,
                 s->chart ? ", over the chart's largest scale" : "");
    for (size_t k = 0; k < PEEL_SCHEMA_KEYS && !what[0]; k++) {
        const PeelFieldDef *f = (const PeelFieldDef *)((const char *)s + peel_schema[k].off);
        if (peel_schema[k].kind == PEEL_KEY_FIELD && f->noise.enabled && f->noise.scale < s->cell_size)
            snprintf(what, sizeof what, "%s.noise.scale (%g %s)", peel_schema[k].path, peel_unit_from_metres(u, f->noise.scale), u->name);
    }
    if (!what[0] || scene->n_warnings >= 8)
        return;
    snprintf(scene->warnings[scene->n_warnings++], sizeof scene->warnings[0],
             "surface '%s': %s is smaller than a cell (%g %s): the grid cannot resolve it%s", s->name, what,
             peel_unit_from_metres(u, s->cell_size), u->name,
             u->metres == 1 ? " (are the lengths in another unit than metres? see 'units')" : "");
}

/* The scene on standard input (peel -), read whole (at most
 * PEEL_SCENE_MAX_BYTES) into *buf, as a stream over it; NULL with a
 * message. */
static FILE *open_stdin(char **buf, PeelError *err)
{
    size_t cap = 0, len = 0, got;
    *buf = NULL;
    do {
        if (len + 65536 > cap) {
            char *b = realloc(*buf, cap = len + 65536 + cap / 2);
            if (!b) {
                peel_error_set(err, "stdin", 0, "out of memory reading the scene");
                return NULL;
            }
            *buf = b;
        }
        got = fread(*buf + len, 1, cap - len, stdin);
        len += got;
    } while (got > 0 && len <= (size_t)PEEL_SCENE_MAX_BYTES);
    const char *what = ferror(stdin) ? strerror(errno) : (len > (size_t)PEEL_SCENE_MAX_BYTES ? "larger than 64 MB: not a scene file" : NULL);
    FILE *f = what ? NULL : fmemopen(*buf, len, "r");
    if (!f)
        peel_error_set(err, "stdin", 0, "cannot read the scene: %s", what ? what : strerror(errno));
    return f;
}

/* The scene file (path, or "-" for standard input: then named stdin, its
 * paths from the current folder) after the checks of file_check.h, parsed
 * into cfg (to be destroyed by the caller); scene's path, folder and name
 * from its path. */
static int open_scene(const char *path, PeelScene *scene, config_t *cfg, PeelError *err)
{
    char why[200], *buf = NULL;
    int from_stdin = !strcmp(path, "-");
    FILE *f = from_stdin ? open_stdin(&buf, err) : peel_infile_open(path, "a scene file", PEEL_SCENE_MAX_BYTES, why, sizeof why);
    if (!f) {
        if (!from_stdin)
            peel_error_set(err, path, 0, "%s%s", errno ? "cannot open scene: " : "", why);
        free(buf);
        return -1;
    }
    set_dir_and_name(scene, from_stdin ? "stdin" : path);
    path = scene->path;
    if (peel_scene_check_integers(path, f, err) || peel_scene_check_includes(f, path, scene->dir, 0, err)) {
        fclose(f);
        free(buf);
        return -1;
    }
    config_init(cfg);
    /* includes are found beside the scene, as textures are */
    config_set_include_dir(cfg, scene->dir);
    int ok = config_read(cfg, f);
    fclose(f);
    free(buf);
    if (ok)
        return 0;
    /* an error inside an included file names that file */
    const char *in = config_error_file(cfg);
    char inc[8192];
    snprintf(inc, sizeof inc, "%s/%s", scene->dir, in ? in : "");
    const char *text = config_error_text(cfg);
    const char *hint = strcmp(text, "syntax error") ? "" :
                       " (a missing ';', '=' or quote, or an unclosed '{', '(' or '[', on this line or the one before)";
    peel_error_set(err, in && strcmp(in, path) ? inc : path, config_error_line(cfg), "%s%s", text, hint);
    config_destroy(cfg);
    return -1;
}

/* The scene's own keys: its units (into c and scene) and name (or
 * --prefix's). An unknown key or a bad name is told and the rest read (-1
 * at the end); a bad unit or --prefix stops the reading (-2): every length
 * depends on the one, every name on the other. */
static int read_top(PeelReader *c, const config_setting_t *root, const PeelSceneOptions *opt, PeelScene *scene)
{
    static const char *top_keys[] = {"name", "units", "defaults", "surfaces"};
    int bad = peel_setting_check_known(c, root, top_keys, 4, "the scene");
    /* the unit copied from peel_unit_of's table, padding and all, so that
     * equal defs are equal bytes */
    const config_setting_t *us = config_setting_get_member(root, "units");
    const char *un = us ? config_setting_get_string(us) : "m";
    if (!un || !peel_unit_of(un, &c->unit))
        return peel_reader_fail(c, us, "'units' must be \"m\", \"cm\", \"mm\" or \"in\""), -2;
    scene->unit = c->unit;
    const char *nm;
    const config_setting_t *ns = config_setting_get_member(root, "name");
    if (ns) {
        if (!(nm = config_setting_get_string(ns)) || !peel_name_is_valid(nm))
            bad = peel_reader_fail(c, ns, "scene 'name' must be an identifier string");
        else
            snprintf(scene->name, sizeof scene->name, "%s", nm);
    } else if (!peel_name_is_valid(scene->name)) {
        bad = peel_reader_fail(c, NULL, "the file name '%s' is not an identifier; give the scene a 'name'", scene->name);
    }
    if (opt->prefix) {
        /* --prefix: the outputs' and identifiers' name */
        if (!peel_name_is_valid(opt->prefix)) {
            char shown[128];
            PeelError one = {{0}};
            peel_printable(opt->prefix, shown, sizeof shown);
            peel_error_set(&one, NULL, 0, "--prefix '%s' must be an identifier (a letter, then letters, digits or _; at most 40)", shown);
            peel_reader_add(c, one.msg);
            return -2;
        }
        snprintf(scene->name, sizeof scene->name, "%s", opt->prefix);
    }
    return bad;
}

/* The defaults group and every surface of the list, each over the
 * defaults, no two of one name. A surface's errors are told and the next
 * surface read (-1 at the end); what every surface depends on (the
 * defaults group, the list) stops the reading. */
static int read_surfaces(PeelReader *c, config_t *cfg, const PeelSceneOptions *opt, PeelScene *scene)
{
    config_setting_t *root = config_root_setting(cfg);
    config_setting_t *defaults = config_setting_get_member(root, "defaults");
    int bad = 0;
    if (defaults && !config_setting_is_group(defaults))
        return peel_reader_fail(c, defaults, "'defaults' must be a group");
    if (defaults && config_setting_get_member(defaults, "name"))
        bad = peel_reader_fail(c, config_setting_get_member(defaults, "name"), "'name' cannot be a default: each surface has its own");
    if (defaults && check_surface_keys(c, defaults, ""))
        bad = -1;
    config_setting_t *list = config_setting_get_member(root, "surfaces");
    if (!list || !config_setting_is_aggregate(list) || config_setting_length(list) == 0)
        return peel_reader_fail(c, list, "the scene needs 'surfaces', a list of one or more groups");
    int n = config_setting_length(list);
    if (n > 10000)
        return peel_reader_fail(c, list, "at most 10000 surfaces");
    scene->surfaces_at = peel_setting_at(list);
    scene->surfaces_file = peel_setting_source(c, list);
    scene->surfaces = calloc((size_t)n, sizeof *scene->surfaces);
    if (!scene->surfaces)
        return peel_reader_fail(c, list, "out of memory");
    for (int i = 0; i < n; i++) {
        config_setting_t *g = config_setting_get_elem(list, (unsigned)i);
        /* counted before it is read, so a half-read surface is freed too */
        scene->n_surfaces = i + 1;
        if (!config_setting_is_group(g)) {
            bad = peel_reader_fail(c, g, "each surface must be a group { ... }");
            continue;
        }
        if (check_surface_keys(c, g, ""))
            bad = -1; /* (and its known keys read all the same) */
        if (read_surface(c, g, defaults, i, opt, &scene->surfaces[i])) {
            bad = -1;
            continue;
        }
        for (int j = 0; j < i; j++)
            if (!strcmp(scene->surfaces[j].name, scene->surfaces[i].name)) {
                bad = peel_reader_fail(c, g, "two surfaces are named '%s'", scene->surfaces[i].name);
                break;
            }
    }
    return bad;
}

int peel_scene_parse(const char *path, const PeelSceneOptions *opt, PeelScene *scene, PeelError *err)
{
    memset(scene, 0, sizeof *scene);
    config_t cfg;
    if (open_scene(path, scene, &cfg, err))
        return -1;
    PeelReader c = {.file = scene->path, .err = err, .dir = scene->dir, .scene = scene, .max_mb = opt->max_memory_mb};
    /* the unit: read_top's */
    int stop = read_top(&c, config_root_setting(&cfg), opt, scene) == -2;
    /* a --set that fails stops the reading (the scene it would read is not
     * the one asked for); its message is one, told after the scene's own */
    for (int i = 0; i < opt->n_sets && !stop; i++) {
        PeelError one = {{0}};
        PeelReader sc = c;
        sc.err = &one;
        sc.errors = sc.shown = 0;
        if (peel_scene_apply_set(&sc, &cfg, opt->sets[i])) {
            peel_reader_add(&c, one.msg);
            stop = 1;
        }
    }
    if (!stop)
        read_surfaces(&c, &cfg, opt, scene);
    config_destroy(&cfg);
    if (c.errors) {
        peel_reader_finish(&c);
        peel_scene_clear(scene);
        return -1;
    }
    for (int i = 0; i < scene->n_surfaces; i++) {
        warn_scales(scene, &scene->surfaces[i]);
        warn_turned(scene, &scene->surfaces[i]);
    }
    return 0;
}

void peel_scene_clear(PeelScene *scene)
{
    for (int i = 0; i < scene->n_surfaces; i++) {
        PeelSurfaceDef *s = &scene->surfaces[i];
        if (s->chart && !s->chart_borrowed) {
            peel_chart_free(s->chart);
            free(s->chart);
        }
        s->chart = NULL;
        PeelFieldDef *fl[PEEL_MAX_FIELDS];
        int nfl = peel_surface_def_fields(s, fl);
        for (int k = 0; k < nfl; k++)
            peel_field_release(fl[k]);
    }
    free(scene->surfaces);
    scene->surfaces = NULL;
    scene->n_surfaces = 0;
    for (int i = 0; i < scene->n_sources; i++)
        free(scene->sources[i]);
    free(scene->sources);
    scene->sources = NULL;
    scene->n_sources = 0;
}
