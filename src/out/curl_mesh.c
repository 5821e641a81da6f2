/* The curl strips' mesh pieces (curl_mesh.h): room, faces, the rim, and
 * the draft's copy of a strip. */

#include "out/curl_mesh.h"

#include <stdlib.h>
#include <string.h>
#include "core/alloc.h"
#include "core/base.h"

/* The rim's normal: the sheet's underside's plus this much of the outward
 * one. At 45 degrees the band lies in the sheet's shade yet every face
 * keeps its vertices' normals on its outward side where a mesh surface
 * bends it (at 0.25 and 0.4 the vase's OBJ had 69-77 faces wound against
 * their vn: e2e exports_obj_winding) */
#define RIM_OUT 1.0

int peel_curl_reserve(PeelMesh *m, int nv, int nf)
{
    if (m->nv + nv > m->capv) {
        int cv = m->capv, cn = m->capv, cu = m->capv, need = m->nv + nv;
        if (peel_array_reserve(&m->v, &cv, need, 3 * sizeof(double)) ||
            peel_array_reserve(&m->n, &cn, need, 3 * sizeof(double)) ||
            peel_array_reserve(&m->uv, &cu, need, 2 * sizeof(double)))
            return -1;
        m->capv = cv;
    }
    return peel_array_reserve(&m->f, &m->capf, m->nf + nf, 3 * sizeof(int));
}

void peel_curl_face(PeelMesh *m, int tri[3], const double up[3], int add_normals)
{
    double e1[3], e2[3], fn[3];
    peel_v3_sub(&m->v[3 * (size_t)tri[1]], &m->v[3 * (size_t)tri[0]], e1);
    peel_v3_sub(&m->v[3 * (size_t)tri[2]], &m->v[3 * (size_t)tri[0]], e2);
    /* (u, v, height) is a left-handed frame: e2 x e1 is the normal that
     * the right-handed 3D e1 x e2 maps to */
    peel_v3_cross(e2, e1, fn);
    double area2 = sqrt(fn[0] * fn[0] + fn[1] * fn[1] + fn[2] * fn[2]);
    if (area2 < 1e-14)
        return;
    if (fn[0] * up[0] + fn[1] * up[1] + fn[2] * up[2] < 0) {
        int tmp = tri[1];
        tri[1] = tri[2];
        tri[2] = tmp;
        fn[0] = -fn[0];
        fn[1] = -fn[1];
        fn[2] = -fn[2];
    }
    /* written the other way round: POV-Ray takes a triangle whose three
     * normals agree as flat, with the normal (P3 - P1) x (P2 - P1), and
     * that must be the painted side, or interior_texture shows on top */
    int *f = &m->f[3 * (size_t)m->nf++];
    static const int order[3] = {0, 2, 1};
    for (int q = 0; q < 3; q++) {
        f[q] = tri[order[q]];
        if (!add_normals)
            continue;
        double *nn = &m->n[3 * (size_t)tri[q]];
        nn[0] += fn[0];
        nn[1] += fn[1];
        nn[2] += fn[2];
    }
}

int peel_curl_rim(PeelMesh *m, int base, int nr, int nc, double thickness)
{
    if (nc < 2 || peel_curl_reserve(m, 2 * nr, 2 * (nr - 1)))
        return -1;
    int rim = m->nv;
    for (int r = 0; r < nr; r++) {
        const double *top = &m->v[3 * (size_t)(base + r * nc + nc - 1)];
        const double *prev = &m->v[3 * (size_t)(base + r * nc + nc - 2)];
        const double *tn = &m->n[3 * (size_t)(base + r * nc + nc - 1)];
        double out[3];
        peel_v3_sub(top, prev, out);
        double l = sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
        for (int k = 0; k < 3; k++)
            out[k] = l > 1e-20 ? out[k] / l : tn[k];
        for (int q = 0; q < 2; q++) {
            double *v = &m->v[3 * (size_t)(rim + 2 * r + q)], *n = &m->n[3 * (size_t)(rim + 2 * r + q)];
            /* shaded half as the sheet's underside (RIM_OUT: its normal and
             * the outward one): the band lies in the sheet's own
             * shade, over the opening or the shadow it leaves. Facing out,
             * a low sun lit it as a line brighter than the faces beside it
             * and thinner than a pixel, drawn in dashes where the
             * anti-aliasing's samples missed it (a pale paint's white
             * dashed line along every lift) */
            double nl = 0;
            for (int k = 0; k < 3; k++) {
                v[k] = top[k] - (q ? thickness * tn[k] : 0);
                n[k] = RIM_OUT * out[k] - tn[k];
                nl += n[k] * n[k];
            }
            nl = sqrt(nl);
            for (int k = 0; k < 3; k++)
                n[k] = nl > 1e-12 ? n[k] / nl : out[k];
            /* below the surface it stays on it */
            if (v[2] < 0)
                v[2] = 0;
            m->uv[2 * (size_t)(rim + 2 * r + q)] = m->uv[2 * (size_t)(base + r * nc + nc - 1)];
            m->uv[2 * (size_t)(rim + 2 * r + q) + 1] = m->uv[2 * (size_t)(base + r * nc + nc - 1) + 1];
        }
    }
    m->nv += 2 * nr;
    for (int r = 0; r + 1 < nr; r++) {
        int a = rim + 2 * r, b = a + 1, c = a + 2, d = a + 3;
        int tri[2][3] = {{a, c, d}, {a, d, b}};
        for (int t = 0; t < 2; t++) {
            double e1[3], e2[3], fn[3];
            peel_v3_sub(&m->v[3 * (size_t)tri[t][1]], &m->v[3 * (size_t)tri[t][0]], e1);
            peel_v3_sub(&m->v[3 * (size_t)tri[t][2]], &m->v[3 * (size_t)tri[t][0]], e2);
            peel_v3_cross(e2, e1, fn);
            if (sqrt(fn[0] * fn[0] + fn[1] * fn[1] + fn[2] * fn[2]) < 1e-14)
                continue;
            /* as the strip's faces: POV-Ray's (P3 - P1) x (P2 - P1) on the
             * side its vertices' normals take (their sum) */
            double dot = 0;
            for (int k = 0; k < 3; k++)
                dot += fn[k] * (m->n[3 * (size_t)tri[t][0] + k] + m->n[3 * (size_t)tri[t][1] + k] +
                                m->n[3 * (size_t)tri[t][2] + k]);
            int flip = dot < 0;
            int *f = &m->f[3 * (size_t)m->nf++];
            f[0] = tri[t][0];
            f[1] = flip ? tri[t][1] : tri[t][2];
            f[2] = flip ? tri[t][2] : tri[t][1];
        }
    }
    return 0;
}

int peel_curl_draft(PeelMesh *d, const PeelMesh *m, int base, const int *kr, int dr, int nc, double thickness)
{
    int *kc = malloc(sizeof *kc * (size_t)nc), dc = 0;
    if (!kc)
        return -1;
    for (int j = 0; j < nc; j += 2)
        kc[dc++] = j;
    if (kc[dc - 1] != nc - 1)
        kc[dc++] = nc - 1;
    int rc = peel_curl_reserve(d, dr * dc, 2 * (dr - 1) * (dc - 1));
    int b = d->nv;
    for (int r = 0; !rc && r < dr; r++)
        for (int j = 0; j < dc; j++) {
            size_t from = (size_t)base + (size_t)kr[r] * nc + kc[j], to = (size_t)b + (size_t)r * dc + j;
            memcpy(&d->v[3 * to], &m->v[3 * from], 3 * sizeof *d->v);
            memcpy(&d->n[3 * to], &m->n[3 * from], 3 * sizeof *d->n);
            memcpy(&d->uv[2 * to], &m->uv[2 * from], 2 * sizeof *d->uv);
        }
    if (!rc)
        d->nv += dr * dc;
    for (int r = 0; !rc && r + 1 < dr; r++)
        for (int j = 0; j + 1 < dc; j++) {
            int a = b + r * dc + j, q = a + dc, c = q + 1, e = a + 1;
            int tri[2][3] = {{a, q, c}, {a, c, e}};
            for (int t = 0; t < 2; t++) {
                double up[3] = {0, 0, 0};
                for (int k = 0; k < 3; k++)
                    for (int x = 0; x < 3; x++)
                        up[x] += d->n[3 * (size_t)tri[t][k] + x];
                peel_curl_face(d, tri[t], up, 0);
            }
        }
    free(kc);
    if (rc)
        return -1;
    return thickness > 0 ? peel_curl_rim(d, b, dr, dc, thickness) : 0;
}
