/* --set [SURFACE:]KEY=VALUE: changes the parsed tree before it is read, so
 * that the same validation applies to a value from the command line. */
#include "scene/set.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene/schema.h"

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
static const PeelKey *field_of_path(const char *key)
{
    for (size_t k = 0; k < PEEL_SCHEMA_KEYS; k++) {
        size_t n = strlen(peel_schema[k].path);
        if (peel_schema[k].kind == PEEL_KEY_FIELD && !strncmp(key, peel_schema[k].path, n) && (!key[n] || key[n] == '.'))
            return &peel_schema[k];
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
static int own_field(config_setting_t *g, config_setting_t *defaults, const PeelKey *field)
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
static int set_under(PeelReader *c, config_setting_t *parent, const char *key, const char *val, const char *field_key,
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
static int set_layer(PeelReader *c, config_setting_t *g, config_setting_t *defaults, const char *nm, const char *key,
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
    const PeelKey *field = field_of_path(fp);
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

int peel_scene_apply_set(PeelReader *c, config_t *cfg, const char *arg)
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
    const PeelKey *field = field_of_path(key);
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
