/* One libconfig setting read as the schema wants it: numbers in range,
 * lengths in the scene's units, lists, known keys with a "did you mean",
 * and the messages that name where the setting came from. */
#include "scene/setting.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/alloc.h"

int peel_setting_line(const config_setting_t *s)
{
    return s ? (int)config_setting_source_line(s) : 0;
}

int peel_setting_at(const config_setting_t *s)
{
    if (!s)
        return PEEL_AT_FILE;
    int line = peel_setting_line(s);
    return line > 0 ? line : PEEL_AT_SET;
}

static int vfail(PeelError *err, const char *file, int at, const char *fmt, va_list ap)
{
    char what[700];
    vsnprintf(what, sizeof what, fmt, ap);
    if (at == PEEL_AT_SET)
        peel_error_set(err, NULL, 0, "--set: %s", what);
    else
        peel_error_set(err, file, at, "%s", what);
    return -1;
}

int peel_scene_fail(PeelError *err, const char *file, int at, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfail(err, file, at, fmt, ap);
    va_end(ap);
    return -1;
}

const char *peel_setting_file(PeelReader *c, const config_setting_t *s)
{
    const char *in = peel_setting_source(c, s);
    return in ? in : c->file;
}

const char *peel_setting_source(PeelReader *c, const config_setting_t *s)
{
    const char *in = s ? config_setting_source_file(s) : NULL;
    PeelScene *sc = c->scene;
    if (!in || !sc)
        return NULL;
    char path[8192];
    snprintf(path, sizeof path, "%s%s%s", in[0] == '/' || !c->dir ? "" : c->dir, in[0] == '/' || !c->dir ? "" : "/", in);
    for (int i = 0; i < sc->n_sources; i++)
        if (!strcmp(sc->sources[i], path))
            return sc->sources[i];
    char **more = realloc(sc->sources, sizeof *more * (size_t)(sc->n_sources + 1));
    if (!more)
        return NULL;
    sc->sources = more;
    if (!(more[sc->n_sources] = strdup(path)))
        return NULL;
    return more[sc->n_sources++];
}

int peel_reader_fail(PeelReader *c, const config_setting_t *s, const char *fmt, ...)
{
    PeelError one = {{0}};
    va_list ap;
    va_start(ap, fmt);
    vfail(&one, peel_setting_file(c, s), peel_setting_at(s), fmt, ap);
    va_end(ap);
    peel_reader_add(c, one.msg);
    return -1;
}

/* room kept at the end of err->msg for peel_reader_finish's line */
enum { COUNT_ROOM = 64 };

/* msg is a whole line of the errors told so far */
static int told(const char *all, const char *msg)
{
    size_t n = strlen(msg);
    for (const char *p = all; (p = strstr(p, msg)); p++)
        if ((p == all || p[-1] == '\n') && (p[n] == '\n' || !p[n]))
            return 1;
    return 0;
}

void peel_reader_add(PeelReader *c, const char *msg)
{
    /* one error found again (a --set over every surface, a list of bad
     * surfaces on one line) is told once */
    if (c->err && c->shown && told(c->err->msg, msg))
        return;
    c->errors++;
    if (!c->err || c->shown >= PEEL_SCENE_MAX_ERRORS)
        return;
    char *m = c->err->msg;
    if (!c->shown) { /* the first, whole as a single error always was */
        snprintf(m, sizeof c->err->msg, "%s", msg);
        c->shown = 1;
        return;
    }
    size_t len = strlen(m), add = strlen(msg);
    if (len + 1 + add + COUNT_ROOM >= sizeof c->err->msg)
        return; /* counted, not told */
    m[len] = '\n';
    memcpy(m + len + 1, msg, add + 1);
    c->shown++;
}

void peel_reader_finish(PeelReader *c)
{
    if (!c->err || c->errors <= c->shown)
        return;
    size_t len = strlen(c->err->msg);
    snprintf(c->err->msg + len, sizeof c->err->msg - len, "\n%d errors in all: the first %d are above", c->errors,
             c->shown);
}

/* A setting's key as --set and --print-scene name it: its path within the
 * surface or the defaults group (paint.stress.value), or from the top for
 * the scene's own keys (name). The FILE:LINE before it says which. */
void peel_setting_path(const config_setting_t *s, char *buf, size_t n)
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

static int get_number(PeelReader *c, const config_setting_t *s, double *out)
{
    int t = config_setting_type(s);
    char p[256];
    peel_setting_path(s, p, sizeof p);
    if (t == CONFIG_TYPE_INT || t == CONFIG_TYPE_INT64)
        *out = (double)config_setting_get_int64(s);
    else if (t == CONFIG_TYPE_FLOAT)
        *out = config_setting_get_float(s);
    else
        return peel_reader_fail(c, s, "'%s' must be a number", p);
    if (!peel_is_valid(*out))
        return peel_reader_fail(c, s, "'%s' must be finite", p);
    return 0;
}

/* A number within [min, max]; unbounded: max only stands for "no upper
 * bound" and the message says "at least". */
static int ranged(PeelReader *c, const config_setting_t *s, double min, double max, int unbounded, double *out)
{
    if (get_number(c, s, out))
        return -1;
    if (*out < min || *out > max) {
        char p[256];
        peel_setting_path(s, p, sizeof p);
        if (unbounded)
            return peel_reader_fail(c, s, "'%s' = %.10g is out of range: it must be at least %.10g", p, *out, min);
        return peel_reader_fail(c, s, "'%s' = %.10g is out of range [%.10g, %.10g]", p, *out, min, max);
    }
    return 0;
}

/* 1e9 stands for "no upper bound" in the schema */
int peel_setting_get_ranged(PeelReader *c, const config_setting_t *s, double min, double max, double *out)
{
    return ranged(c, s, min, max, max >= 1e9, out);
}

/* A length: read in the scene's units (its range too), kept in metres. */
int peel_setting_get_length(PeelReader *c, const config_setting_t *s, double min_m, double max_m, double *out)
{
    double v;
    if (ranged(c, s, peel_unit_from_metres(&c->unit, min_m), peel_unit_from_metres(&c->unit, max_m), max_m >= 1e9, &v))
        return -1;
    *out = peel_unit_to_metres(&c->unit, v);
    return 0;
}

/* A list of n numbers in [min, max], or of n lengths. */
int peel_setting_get_vec(PeelReader *c, const config_setting_t *s, int n, double min, double max, int length,
                         double *out)
{
    char p[256];
    peel_setting_path(s, p, sizeof p);
    if (!config_setting_is_aggregate(s) || config_setting_length(s) != n)
        return peel_reader_fail(c, s, "'%s' must be a list of %d numbers", p, n);
    for (int i = 0; i < n; i++) {
        const config_setting_t *e = config_setting_get_elem(s, (unsigned)i);
        if (length ? peel_setting_get_length(c, e, min, max, &out[i]) : peel_setting_get_ranged(c, e, min, max, &out[i]))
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
void peel_setting_suggest(const char *word, const char *const *names, int n, char *buf, size_t size)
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

int peel_setting_check_known(PeelReader *c, const config_setting_t *g, const char **names, int n, const char *what)
{
    int bad = 0;
    for (int i = 0; i < config_setting_length(g); i++) {
        const config_setting_t *e = config_setting_get_elem(g, (unsigned)i);
        const char *nm = config_setting_name(e);
        int ok = 0;
        for (int k = 0; k < n && !ok; k++)
            ok = strcmp(nm, names[k]) == 0;
        if (!ok) { /* told, and the next one checked */
            char hint[128];
            peel_setting_suggest(nm, names, n, hint, sizeof hint);
            bad = peel_reader_fail(c, e, "unknown key '%s' in %s%s", nm, what, hint);
        }
    }
    return bad;
}
