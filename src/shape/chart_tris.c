/* The triangles that make a chart's surface (chart_impl.h): a face that
 * names one vertex twice, or the three vertices of an earlier face again,
 * adds nothing to the surface but work (every lookup would meet each copy
 * where the one triangle is), so it is left out. */
#include "shape/chart.h"

#include <stdlib.h>

#include "shape/chart_impl.h"
#include "core/alloc.h"

/* A triangle's vertices in increasing order, and its place in the list. */
typedef struct {
    int v[3], t;
} SortedTri;

static int by_vertices_then_place(const void *a, const void *b)
{
    const SortedTri *x = a, *y = b;
    for (int k = 0; k < 3; k++)
        if (x->v[k] != y->v[k])
            return x->v[k] < y->v[k] ? -1 : 1;
    return (x->t > y->t) - (x->t < y->t);
}

static void sort3(int v[3])
{
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2 - i; j++)
            if (v[j] > v[j + 1]) {
                int x = v[j];
                v[j] = v[j + 1], v[j + 1] = x;
            }
}

int peel_chart_unique_triangles(int nt, const int *tri, int *keep)
{
    SortedTri *s = malloc(sizeof *s * (size_t)(nt > 0 ? nt : 1));
    unsigned char *drop = calloc((size_t)(nt > 0 ? nt : 1), 1);
    if (!s || !drop) {
        free(s);
        free(drop);
        return -1;
    }
    for (int t = 0; t < nt; t++) {
        for (int k = 0; k < 3; k++)
            s[t].v[k] = tri[3 * (size_t)t + k];
        s[t].t = t;
        sort3(s[t].v);
    }
    /* sorted, the copies of a triangle follow its first place */
    qsort(s, (size_t)nt, sizeof *s, by_vertices_then_place);
    for (int i = 0; i < nt; i++) {
        const int *v = s[i].v;
        int twice = v[0] == v[1] || v[1] == v[2];
        int again = i > 0 && v[0] == s[i - 1].v[0] && v[1] == s[i - 1].v[1] && v[2] == s[i - 1].v[2];
        drop[s[i].t] = (unsigned char)(twice || again);
    }
    int n = 0;
    for (int t = 0; t < nt; t++)
        if (!drop[t]) {
            for (int k = 0; k < 3; k++)
                keep[3 * (size_t)n + k] = tri[3 * (size_t)t + k];
            n++;
        }
    free(s);
    free(drop);
    return n;
}
