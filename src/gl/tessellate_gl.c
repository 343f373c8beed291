/* advgl_gl: adv_mesh_triangulate, polygons through GLU's tessellator (see advgl/tessellate.h).
 * GLU's header needs GL's; no GL context is needed or touched. */
#include <advgl/normals.h>
#include <advgl/tessellate_gl.h>

#include <epoxy/gl.h>
#include <GL/glu.h>

#include <math.h>
#include <string.h>

/* Ids handed to GLU as vertex data must stay put until gluTessEndPolygon; the combine
 * callback's new ids live in blocks that never move. */
enum { ID_BLOCK = 256 };
typedef struct id_block {
    struct id_block* next;
    uint32_t used;
    uint32_t ids[ID_BLOCK];
} id_block;

typedef struct tess_state {
    const adv_mesh* src;
    const adv_allocator* a;
    bool reject_crossings;
    size_t face;
    uint32_t* tris; /* output triangle indices */
    size_t tri_len, tri_cap;
    float* pos; /* vertices made by combine, after the source's */
    float* nrm;
    float* uv;
    float* col;
    size_t new_count, new_cap;
    id_block* blocks;
    GLenum error;
    bool crossed, out_of_memory;
} tess_state;

static bool grow(const adv_allocator* a, void** p, size_t len, size_t new_cap, size_t elem)
{
    size_t bytes;
    if (!adv_size_mul(&bytes, new_cap, elem))
        return false;
    void* q = adv_alloc(a, bytes);
    if (!q)
        return false;
    if (*p)
        memcpy(q, *p, len * elem);
    adv_free(a, *p);
    *p = q;
    return true;
}

static bool push_index(tess_state* t, uint32_t v)
{
    if (t->tri_len == t->tri_cap) {
        size_t cap = t->tri_cap ? 2 * t->tri_cap : 96;
        if (!grow(t->a, (void**)&t->tris, t->tri_len, cap, sizeof(uint32_t))) {
            t->out_of_memory = true;
            return false;
        }
        t->tri_cap = cap;
    }
    t->tris[t->tri_len++] = v;
    return true;
}

/* One attribute array of width w: the source's for ids below its vertex count, else ours. */
static const float* attr(const tess_state* t, const float* src_arr, const float* new_arr,
                         uint32_t id, int w)
{
    size_t v = t->src->vertex_count;
    return id < v ? src_arr + (size_t)w * id : new_arr + (size_t)w * (id - v);
}

static uint32_t* new_id_slot(tess_state* t)
{
    if (!t->blocks || t->blocks->used == ID_BLOCK) {
        id_block* b = adv_alloc(t->a, sizeof *b);
        if (!b)
            return NULL;
        b->next = t->blocks;
        b->used = 0;
        t->blocks = b;
    }
    return &t->blocks->ids[t->blocks->used++];
}

static bool add_vertex_storage(tess_state* t)
{
    if (t->new_count < t->new_cap)
        return true;
    size_t cap = t->new_cap ? 2 * t->new_cap : 16, n = t->new_count;
    const adv_mesh* s = t->src;
    bool ok = grow(t->a, (void**)&t->pos, 3 * n, 3 * cap, sizeof(float));
    ok = ok && (!s->normals || grow(t->a, (void**)&t->nrm, 3 * n, 3 * cap, sizeof(float)));
    ok = ok && (!s->texcoords || grow(t->a, (void**)&t->uv, 2 * n, 2 * cap, sizeof(float)));
    ok = ok && (!s->colors || grow(t->a, (void**)&t->col, 4 * n, 4 * cap, sizeof(float)));
    if (ok)
        t->new_cap = cap;
    return ok;
}

static void GLAPIENTRY on_begin(GLenum type, void* user)
{
    /* With an edge-flag callback GLU emits independent triangles only. */
    ADV_ASSERT(type == GL_TRIANGLES);
    (void)user;
}

static void GLAPIENTRY on_edge_flag(GLboolean flag, void* user)
{
    (void)flag;
    (void)user;
}

static void GLAPIENTRY on_vertex(void* vertex, void* user)
{
    tess_state* t = user;
    push_index(t, *(const uint32_t*)vertex);
}

static void GLAPIENTRY on_end(void* user) { (void)user; }

static void GLAPIENTRY on_error(GLenum error, void* user)
{
    tess_state* t = user;
    if (!t->error)
        t->error = error;
}

/* A vertex where edges cross (or where vertices coincide): coincident ones are merged onto
 * an existing vertex; a crossing gets a new vertex with interpolated attributes. */
static void GLAPIENTRY on_combine(GLdouble coords[3], void* data[4], GLfloat weight[4], void** out,
                                  void* user)
{
    tess_state* t = user;
    const adv_mesh* s = t->src;
    float p[3] = { (float)coords[0], (float)coords[1], (float)coords[2] };
    *out = NULL;
    for (int i = 0; i < 4; i++) {
        if (!data[i] || !(weight[i] > 0.0f))
            continue;
        const float* q = attr(t, s->positions, t->pos, *(const uint32_t*)data[i], 3);
        if (q[0] == p[0] && q[1] == p[1] && q[2] == p[2]) {
            *out = data[i];
            return;
        }
    }
    t->crossed = true;
    uint32_t* slot = new_id_slot(t);
    if (!slot || !add_vertex_storage(t)) {
        t->out_of_memory = true;
        return; /* GLU then reports GLU_TESS_NEED_COMBINE_CALLBACK */
    }
    size_t k = t->new_count++;
    *slot = (uint32_t)(s->vertex_count + k);
    memcpy(t->pos + 3 * k, p, sizeof p);
    float n[3] = { 0, 0, 0 }, uv[2] = { 0, 0 }, col[4] = { 0, 0, 0, 0 };
    for (int i = 0; i < 4; i++) {
        if (!data[i])
            continue;
        uint32_t id = *(const uint32_t*)data[i];
        float w = weight[i];
        for (int c = 0; c < 3 && s->normals; c++)
            n[c] += w * attr(t, s->normals, t->nrm, id, 3)[c];
        for (int c = 0; c < 2 && s->texcoords; c++)
            uv[c] += w * attr(t, s->texcoords, t->uv, id, 2)[c];
        for (int c = 0; c < 4 && s->colors; c++)
            col[c] += w * attr(t, s->colors, t->col, id, 4)[c];
    }
    if (s->normals) {
        float len = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for (int c = 0; c < 3; c++)
            t->nrm[3 * k + c] = len > 0.0f ? n[c] / len : 0.0f;
    }
    if (s->texcoords)
        memcpy(t->uv + 2 * k, uv, sizeof uv);
    if (s->colors)
        memcpy(t->col + 4 * k, col, sizeof col);
    adv_logf(ADV_LOG_DEBUG,
             "adv_mesh_triangulate: face %zu intersects itself at (%g, %g, %g): "
             "new vertex %u",
             t->face, (double)p[0], (double)p[1], (double)p[2], *slot);
    *out = slot;
}

static GLUtesselator* tess_create(const adv_triangulate_desc* d)
{
    GLUtesselator* tess = gluNewTess();
    if (!tess)
        return NULL;
    gluTessCallback(tess, GLU_TESS_BEGIN_DATA, (_GLUfuncptr)on_begin);
    gluTessCallback(tess, GLU_TESS_EDGE_FLAG_DATA, (_GLUfuncptr)on_edge_flag);
    gluTessCallback(tess, GLU_TESS_VERTEX_DATA, (_GLUfuncptr)on_vertex);
    gluTessCallback(tess, GLU_TESS_END_DATA, (_GLUfuncptr)on_end);
    gluTessCallback(tess, GLU_TESS_ERROR_DATA, (_GLUfuncptr)on_error);
    gluTessCallback(tess, GLU_TESS_COMBINE_DATA, (_GLUfuncptr)on_combine);
    gluTessProperty(tess, GLU_TESS_WINDING_RULE,
                    d->winding == ADV_WINDING_NONZERO ? GLU_TESS_WINDING_NONZERO
                                                      : GLU_TESS_WINDING_ODD);
    gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);
    return tess;
}

/* The edge p -> q (k: its start in tri) across which a zero-area triangle lies flat: its
 * longest edge, with the third vertex strictly inside it. -1 when tri has area. */
static int flat_edge(const tess_state* t, const uint32_t tri[3])
{
    const float* v[3];
    for (int i = 0; i < 3; i++)
        v[i] = attr(t, t->src->positions, t->pos, tri[i], 3);
    double len2[3], e[3][3];
    for (int i = 0; i < 3; i++) {
        for (int c = 0; c < 3; c++)
            e[i][c] = (double)v[(i + 1) % 3][c] - v[i][c];
        len2[i] = e[i][0] * e[i][0] + e[i][1] * e[i][1] + e[i][2] * e[i][2];
    }
    int k = len2[0] >= len2[1] && len2[0] >= len2[2] ? 0 : len2[1] >= len2[2] ? 1 : 2;
    const double* a = e[k];
    const double* b = e[(k + 2) % 3]; /* third vertex -> p, reversed below */
    double x[3] = { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                    a[0] * b[1] - a[1] * b[0] };
    double area2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    double eps = 1e-12 * len2[k];
    if (!(len2[k] > 0.0) || area2 > 1e-12 * len2[k] * len2[k])
        return -1;
    /* The third vertex must not sit on an end (then it is a repeated position). */
    if (len2[(k + 1) % 3] <= eps || len2[(k + 2) % 3] <= eps)
        return -1;
    return k;
}

/* GLU's sweep may emit zero-area triangles where a vertex lies on the line between two
 * others (an L's reflex corner on its diagonal). Each is removed by splitting its neighbour
 * across the long edge at the middle vertex: the same count and orientation, the area
 * unchanged, and the middle vertex on no triangle's edge interior (no T-junction). */
static void fix_flat_triangles(tess_state* t, size_t begin)
{
    size_t budget = 2 * (t->tri_len - begin) / 3 + 1;
    bool changed = true;
    while (changed && budget--) {
        changed = false;
        for (size_t i = begin; i < t->tri_len && !changed; i += 3) {
            uint32_t* a = t->tris + i;
            int k = flat_edge(t, a);
            if (k < 0)
                continue;
            uint32_t p = a[k], q = a[(k + 1) % 3], c = a[(k + 2) % 3];
            for (size_t j = begin; j < t->tri_len && !changed; j += 3) {
                uint32_t* b = t->tris + j;
                for (int e = 0; e < 3 && j != i && !changed; e++) {
                    if (b[e] != q || b[(e + 1) % 3] != p)
                        continue;
                    uint32_t d = b[(e + 2) % 3]; /* (q p d) -> (q c d), (c p d) */
                    b[0] = q, b[1] = c, b[2] = d;
                    a[0] = c, a[1] = p, a[2] = d;
                    changed = true;
                }
            }
        }
    }
}

/* One polygon through GLU. coords and ids have room for its vertices. */
static adv_result tessellate_face(tess_state* t, GLUtesselator* tess, const uint32_t* q, uint32_t n,
                                  GLdouble* coords, uint32_t* ids)
{
    const adv_mesh* s = t->src;
    float normal[3];
    adv_normal_newell(normal, s->positions, q, n); /* (0,0,0) lets GLU find one */
    gluTessNormal(tess, normal[0], normal[1], normal[2]);
    t->error = 0;
    t->crossed = false;
    size_t begin = t->tri_len;
    gluTessBeginPolygon(tess, t);
    gluTessBeginContour(tess);
    for (uint32_t k = 0; k < n; k++) {
        for (int c = 0; c < 3; c++)
            coords[3 * k + c] = s->positions[3 * (size_t)q[k] + c];
        ids[k] = q[k];
        gluTessVertex(tess, coords + 3 * k, ids + k);
    }
    gluTessEndContour(tess);
    gluTessEndPolygon(tess);
    if (t->out_of_memory)
        return ADV_ERR_OUT_OF_MEMORY;
    if (t->error) {
        adv_logf(ADV_LOG_ERROR, "adv_mesh_triangulate: face %zu (%u vertices): GLU: %s", t->face,
                 (unsigned)n, (const char*)gluErrorString(t->error));
        return ADV_ERR_FORMAT;
    }
    if (t->crossed && t->reject_crossings) {
        adv_logf(ADV_LOG_ERROR,
                 "adv_mesh_triangulate: face %zu (%u vertices) intersects "
                 "itself",
                 t->face, (unsigned)n);
        return ADV_ERR_FORMAT;
    }
    fix_flat_triangles(t, begin);
    return ADV_OK;
}

/* Triangles, convex quads by the desc's criterion, strictly convex polygons as fans; false
 * for the rest (darts, bow-ties, collinear or repeated vertices, concave polygons). */
static bool split_simple(tess_state* t, const uint32_t* q, uint32_t n, adv_quad_split method)
{
    const float* p = t->src->positions;
    if (n > 3 && !adv_polygon_is_convex(p, q, n))
        return false;
    if (n == 4) {
        adv_quad_diagonal diag =
            adv_quad_choose_diagonal(p + 3 * (size_t)q[0], p + 3 * (size_t)q[1],
                                     p + 3 * (size_t)q[2], p + 3 * (size_t)q[3], method);
        uint32_t o = diag == ADV_QUAD_DIAGONAL_13 ? 1u : 0u;
        uint32_t tri[6] = { q[o], q[o + 1], q[(o + 2) & 3], q[o], q[(o + 2) & 3], q[(o + 3) & 3] };
        for (int i = 0; i < 6; i++)
            push_index(t, tri[i]);
        return true;
    }
    for (uint32_t k = 1; k + 1 < n; k++) {
        push_index(t, q[0]);
        push_index(t, q[k]);
        push_index(t, q[k + 1]);
    }
    return true;
}

static adv_result build_output(adv_mesh* dst, const tess_state* t)
{
    const adv_mesh* s = t->src;
    size_t v = s->vertex_count, k = t->new_count;
    adv_result r =
        adv_mesh_init(dst, v + k, adv_mesh_attribs_of(s), t->tri_len / 3, t->tri_len, t->a);
    if (r != ADV_OK)
        return r;
    adv_mesh_set_uniform_faces(dst, 3);
    if (t->tri_len)
        memcpy(dst->indices, t->tris, t->tri_len * sizeof(uint32_t));
    struct {
        float* d;
        const float* s;
        const float* n;
        int w;
    } arrays[] = {
        { dst->positions, s->positions, t->pos, 3 },
        { dst->normals, s->normals, t->nrm, 3 },
        { dst->texcoords, s->texcoords, t->uv, 2 },
        { dst->colors, s->colors, t->col, 4 },
    };
    for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++) {
        if (!arrays[i].d)
            continue;
        memcpy(arrays[i].d, arrays[i].s, v * (size_t)arrays[i].w * sizeof(float));
        if (k)
            memcpy(arrays[i].d + v * arrays[i].w, arrays[i].n,
                   k * (size_t)arrays[i].w * sizeof(float));
    }
    return ADV_OK;
}

adv_result adv_mesh_triangulate(adv_mesh* dst, const adv_mesh* src,
                                const adv_triangulate_desc* desc)
{
    ADV_ASSERT(dst && src && dst != src);
    adv_triangulate_desc d = desc ? *desc : (adv_triangulate_desc){ 0 };
    *dst = (adv_mesh){ .allocator = d.allocator };
    adv_result r = adv_mesh_validate(src, "adv_mesh_triangulate");
    if (r != ADV_OK)
        return r;

    tess_state t = { .src = src,
                     .a = d.allocator,
                     .reject_crossings = d.reject_self_intersections };
    uint32_t max_n = 3;
    for (size_t f = 0; f < src->face_count; f++) {
        uint32_t n = adv_mesh_face_size(src, f);
        max_n = n > max_n ? n : max_n;
    }
    GLdouble* coords = adv_calloc(d.allocator, (size_t)max_n * 3, sizeof(GLdouble));
    uint32_t* ids = adv_calloc(d.allocator, max_n, sizeof(uint32_t));
    GLUtesselator* tess = NULL;
    r = coords && ids ? ADV_OK : ADV_ERR_OUT_OF_MEMORY;
    for (size_t f = 0; f < src->face_count && r == ADV_OK; f++) {
        const uint32_t* q = adv_mesh_face(src, f);
        uint32_t n = adv_mesh_face_size(src, f);
        t.face = f;
        if (split_simple(&t, q, n, d.quad_split))
            continue;
        if (!tess && !(tess = tess_create(&d))) {
            adv_logf(ADV_LOG_ERROR, "adv_mesh_triangulate: gluNewTess failed");
            r = ADV_ERR_OUT_OF_MEMORY;
            break;
        }
        r = tessellate_face(&t, tess, q, n, coords, ids);
    }
    if (r == ADV_OK && t.out_of_memory)
        r = ADV_ERR_OUT_OF_MEMORY;
    if (r == ADV_OK)
        r = build_output(dst, &t);

    if (tess)
        gluDeleteTess(tess);
    adv_free(d.allocator, coords);
    adv_free(d.allocator, ids);
    adv_free(d.allocator, t.tris);
    adv_free(d.allocator, t.pos);
    adv_free(d.allocator, t.nrm);
    adv_free(d.allocator, t.uv);
    adv_free(d.allocator, t.col);
    while (t.blocks) {
        id_block* next = t.blocks->next;
        adv_free(d.allocator, t.blocks);
        t.blocks = next;
    }
    if (r == ADV_ERR_OUT_OF_MEMORY)
        adv_logf(ADV_LOG_ERROR, "adv_mesh_triangulate: out of memory");
    if (r != ADV_OK)
        *dst = (adv_mesh){ 0 };
    return r;
}
