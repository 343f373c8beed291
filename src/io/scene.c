/* advgl_io: scene files (see advgl/scene.h and docs/scene-format.md). scene_json.c checks
 * the JSON into an adv_scene; this file reads the file, builds every primitive's world-space
 * mesh (a solid of advgl/solids.h, or a mesh file made triangles with normals), and settles
 * the camera and light, whose defaults depend on the scene's bounds. */
#include "scene_internal.h"

#include "io/text_lexer.h"        /* adv__read_file */
#include "geom/solids_internal.h" /* adv__mesh_closed */

#include <advgl/mesh_io.h>
#include <advgl/mesh_orient.h>
#include <advgl/normals.h>
#include <advgl/solids.h>
#include <advgl/tessellate.h>

#include <cglm/cglm.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#define MESH_MAX_FILE_SIZE ((uint64_t)1 << 30) /* adv_mesh_load's default */
#define MARGIN             1.05                /* framing: 5% around the bounding sphere */

static const float default_background[4] = { 0.1f, 0.1f, 0.12f, 1.0f };

void adv_scene_deinit(adv_scene* s)
{
    if (!s)
        return;
    const adv_allocator* a = s->allocator;
    for (size_t i = 0; s->primitives && i < s->primitive_count; i++) {
        adv_free(a, s->primitives[i].name);
        adv_free(a, s->primitives[i].mesh_path);
        adv_mesh_deinit(&s->primitives[i].mesh);
    }
    adv_free(a, s->primitives);
    adv_free(a, (void*)s->names);
    adv_free(a, s->csg);
    adv_free(a, s->path);
    *s = (adv_scene){ 0 };
}

long adv_scene_find(const adv_scene* s, const char* name)
{
    ADV_ASSERT(s && name);
    for (size_t i = 0; i < s->primitive_count; i++)
        if (strcmp(s->primitives[i].name, name) == 0)
            return (long)i;
    return -1;
}

const char* const* adv_scene_names(const adv_scene* s)
{
    ADV_ASSERT(s);
    return s->names;
}

/* ---- camera ----------------------------------------------------------------------------- */

static void bounds_sphere(const adv_box3* b, double centre[3], double* radius)
{
    double r2 = 0.0;
    for (int i = 0; i < 3; i++) {
        centre[i] = adv_box3_is_empty(b) ? 0.0 : 0.5 * ((double)b->min[i] + b->max[i]);
        double h = adv_box3_is_empty(b) ? 0.0 : 0.5 * ((double)b->max[i] - b->min[i]);
        r2 += h * h;
    }
    *radius = r2 > 0.0 ? sqrt(r2) : 1.0;
}

/* near and far around the bounding sphere seen from the camera, near at least far / 1000
 * (an eye inside the scene still gets a usable depth range). */
static void enclose(const adv_box3* b, adv_scene_camera* cam)
{
    double c[3], r, fwd[3], len = 0.0, d = 0.0;
    bounds_sphere(b, c, &r);
    for (int i = 0; i < 3; i++) {
        fwd[i] = (double)cam->center[i] - cam->eye[i];
        len += fwd[i] * fwd[i];
    }
    len = sqrt(len);
    for (int i = 0; i < 3; i++)
        d += (c[i] - cam->eye[i]) * (len > 0.0 ? fwd[i] / len : 0.0);
    double margin = 1.01 * r;
    double far_z = d + margin > 0.0 ? d + margin : margin;
    double near_z = d - margin > far_z * 1e-3 ? d - margin : far_z * 1e-3;
    cam->near_z = (float)near_z;
    cam->far_z = (float)far_z;
}

void adv_scene_default_camera(const adv_scene* s, adv_scene_camera* out)
{
    ADV_ASSERT(s && out);
    double c[3], r;
    bounds_sphere(&s->bounds, c, &r);
    /* From (1, 0.8, 1.3) (right, above, in front), far enough that the bounding sphere fits
     * the 40 degree view with a margin. */
    const double dir[3] = { 1.0, 0.8, 1.3 };
    double len = sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
    double dist = MARGIN * r / sin(glm_rad(20.0f));
    *out = (adv_scene_camera){ .up = { 0.0f, 1.0f, 0.0f },
                               .projection = ADV_SCENE_PERSPECTIVE,
                               .fovy = 40.0f,
                               .height = (float)(2.0 * MARGIN * r) };
    for (int i = 0; i < 3; i++) {
        out->center[i] = (float)c[i];
        out->eye[i] = (float)(c[i] + dir[i] / len * dist);
    }
    enclose(&s->bounds, out);
}

void adv_scene_camera_matrices(const adv_scene_camera* c, float aspect, float view[16],
                               float proj[16])
{
    ADV_ASSERT(c && view && proj && aspect > 0.0f);
    vec3 eye, center, up;
    glm_vec3_copy((float*)c->eye, eye);
    glm_vec3_copy((float*)c->center, center);
    glm_vec3_copy((float*)c->up, up);
    mat4 v, p;
    glm_lookat(eye, center, up, v);
    if (c->projection == ADV_SCENE_ORTHOGRAPHIC) {
        float h = 0.5f * c->height, w = h * aspect;
        glm_ortho(-w, w, -h, h, c->near_z, c->far_z, p);
    } else {
        glm_perspective(glm_rad(c->fovy), aspect, c->near_z, c->far_z, p);
    }
    memcpy(view, v, sizeof v);
    memcpy(proj, p, sizeof p);
}

/* The file's camera keys over the default ones; near and far not given enclose the scene as
 * seen from the file's eye. */
static adv_result settle_camera(const adv__scene_ctx* c, adv_scene* s, unsigned given)
{
    adv_scene_camera file = s->camera, cam;
    adv_scene_default_camera(s, &cam);
    if (!s->has_camera) {
        s->camera = cam;
        return ADV_OK;
    }
    cam.projection = file.projection;
    if (given & ADV__CAM_EYE)
        glm_vec3_copy(file.eye, cam.eye);
    if (given & ADV__CAM_CENTER)
        glm_vec3_copy(file.center, cam.center);
    if (given & ADV__CAM_UP)
        glm_vec3_copy(file.up, cam.up);
    if (given & ADV__CAM_FOVY)
        cam.fovy = file.fovy;
    if (given & ADV__CAM_HEIGHT)
        cam.height = file.height;
    enclose(&s->bounds, &cam);
    if (given & ADV__CAM_NEAR)
        cam.near_z = file.near_z;
    if (given & ADV__CAM_FAR)
        cam.far_z = file.far_z;
    s->camera = cam;

    double fwd[3], side[3];
    for (int i = 0; i < 3; i++)
        fwd[i] = (double)cam.center[i] - cam.eye[i];
    if (fwd[0] == 0.0 && fwd[1] == 0.0 && fwd[2] == 0.0)
        return adv__scene_fail(c, ADV_ERR_FORMAT, "camera", "eye and center are the same point");
    side[0] = fwd[1] * cam.up[2] - fwd[2] * cam.up[1];
    side[1] = fwd[2] * cam.up[0] - fwd[0] * cam.up[2];
    side[2] = fwd[0] * cam.up[1] - fwd[1] * cam.up[0];
    if (side[0] == 0.0 && side[1] == 0.0 && side[2] == 0.0)
        return adv__scene_fail(c, ADV_ERR_FORMAT, "camera.up",
                               "(%g, %g, %g) is zero or parallel to the view direction",
                               (double)cam.up[0], (double)cam.up[1], (double)cam.up[2]);
    if (!(cam.near_z < cam.far_z))
        return adv__scene_fail(c, ADV_ERR_FORMAT, "camera", "near (%g) must be less than far (%g)",
                               (double)cam.near_z, (double)cam.far_z);
    return ADV_OK;
}

/* A directional light from the camera's upper left, a little behind it. */
static void default_light(adv_scene* s)
{
    vec3 fwd, right, up, l;
    glm_vec3_sub(s->camera.center, s->camera.eye, fwd);
    glm_vec3_normalize(fwd);
    glm_vec3_cross(fwd, s->camera.up, right);
    glm_vec3_normalize(right);
    glm_vec3_cross(right, fwd, up);
    for (int i = 0; i < 3; i++)
        l[i] = -right[i] + up[i] - fwd[i];
    glm_vec3_normalize(l);
    glm_vec3_copy(l, s->light);
    s->light[3] = 0.0f;
    s->lights[0] = adv__scene_light_default();
    for (int i = 0; i < 3; i++)
        s->lights[0].ambient[i] = ADV__SCENE_AMBIENT;
    memcpy(s->lights[0].position, s->light, sizeof s->light);
    s->light_count = 1;
}

/* ---- primitives ------------------------------------------------------------------------- */

static adv_result build_solid(const adv_scene_primitive* p, adv_mesh* out, const adv_allocator* a)
{
    switch (p->shape) {
    case ADV_SCENE_BOX: return adv_solid_box(out, a);
    case ADV_SCENE_SPHERE: return adv_solid_sphere(out, p->slices, p->stacks, a);
    case ADV_SCENE_CYLINDER: return adv_solid_cylinder(out, p->slices, a);
    case ADV_SCENE_CONE: return adv_solid_cone(out, p->slices, a);
    case ADV_SCENE_TORUS: return adv_solid_torus(out, p->major, p->minor, p->slices, p->stacks, a);
    case ADV_SCENE_MESH: break;
    }
    ADV_ASSERT(!"not a solid");
    return ADV_ERR_INVALID_ARGUMENT;
}

/* The mesh file read here and parsed from memory, so that the loader's one message carries
 * the label "NAME: primitives[3].mesh: part.stl". A .gltf may name buffer files beside it,
 * which only a load from the path finds: its messages name the file alone. */
static adv_result load_mesh(const adv__scene_ctx* c, const adv_scene_primitive* p,
                            const char* label, adv_mesh* out)
{
    adv_mesh_load_desc d = { .allocator = c->allocator };
    if (adv_mesh_format_from_path(p->mesh_path) == ADV_MESH_FORMAT_GLTF)
        return adv_mesh_load(out, p->mesh_path, &d);
    char* data;
    size_t size;
    adv_result r =
        adv__read_file(p->mesh_path, label, MESH_MAX_FILE_SIZE, c->allocator, &data, &size);
    if (r == ADV_OK)
        r = adv_mesh_load_memory(out, data, size, label, &d);
    adv_free(c->allocator, data);
    return r;
}

/* Triangles (quads split, convex polygons fanned) with normals (smooth, 45 degree creases)
 * where the file has none. */
static adv_result prepare_mesh(const adv__scene_ctx* c, const char* label, adv_mesh* m)
{
    bool triangles = true;
    for (size_t f = 0; f < m->face_count; f++) {
        uint32_t n = adv_mesh_face_size(m, f);
        triangles = triangles && n == 3;
        if (n > 4 && !adv_polygon_is_convex(m->positions, adv_mesh_face(m, f), n)) {
            adv_logf(ADV_LOG_ERROR,
                     "%s: face %zu (%u vertices) is not convex; a scene takes "
                     "triangles, quads and convex polygons",
                     label, f, (unsigned)n);
            return ADV_ERR_FORMAT;
        }
    }
    adv_mesh t;
    if (!triangles) {
        adv_result r =
            adv_mesh_split_quads(&t, m, &(adv_triangulate_desc){ .allocator = c->allocator });
        if (r != ADV_OK)
            return r;
        adv_mesh_deinit(m);
        *m = t;
    }
    /* Files may be inside out (whole or in part): CSG and capping tell the outside by the
     * winding. Flipped faces make the file's normals wrong too: they are recomputed. */
    adv_mesh_orient_report report = { 0 };
    adv_result orient =
        adv_mesh_orient(m, &(adv_mesh_orient_desc){ .allocator = c->allocator }, &report);
    if (orient != ADV_OK)
        return orient;
    if (report.faces_flipped > 0 && m->normals) {
        adv_free(m->allocator, m->normals);
        m->normals = NULL;
    }
    if (!m->normals) {
        adv_result r = adv_mesh_normals(&t, m, &(adv_normals_desc){ .allocator = c->allocator });
        if (r != ADV_OK)
            return r;
        adv_mesh_deinit(m);
        *m = t;
    }
    return ADV_OK;
}

static double det3(const float* m)
{
    return (double)m[0] * ((double)m[5] * m[10] - (double)m[6] * m[9]) -
           (double)m[4] * ((double)m[1] * m[10] - (double)m[2] * m[9]) +
           (double)m[8] * ((double)m[1] * m[6] - (double)m[2] * m[5]);
}

/* Whether the object-space box [lo, hi] stays within float range under m (every point
 * inside is a convex combination of the corners, so the corners decide). */
static bool corners_fit(const float* m, const float lo[3], const float hi[3])
{
    for (int k = 0; k < 8; k++) {
        double p[3] = { k & 1 ? hi[0] : lo[0], k & 2 ? hi[1] : lo[1], k & 4 ? hi[2] : lo[2] };
        for (int i = 0; i < 3; i++) {
            double o = m[i] * p[0] + m[4 + i] * p[1] + m[8 + i] * p[2] + m[12 + i];
            if (!(fabs(o) <= 1e38))
                return false;
        }
    }
    return true;
}

/* The object-space mesh to world space, with its bounds and closedness. */
static adv_result place(const adv__scene_ctx* c, const char* path, adv_scene_primitive* p)
{
    float lo[3], hi[3];
    adv_mesh_bounds(&p->mesh, lo, hi);
    bool finite = true;
    for (int i = 0; i < 16; i++)
        finite = finite && isfinite(p->transform[i]);
    char tpath[96]; /* path is a JSON path of at most 63 characters (the callers' buffers) */
    snprintf(tpath, sizeof tpath, "%.63s.transform", path);
    if (!finite || det3(p->transform) == 0.0 || !isfinite(det3(p->transform)))
        return adv__scene_fail(c, ADV_ERR_FORMAT, tpath,
                               "the composed matrix is singular or not finite");
    if (!corners_fit(p->transform, lo, hi))
        return adv__scene_fail(c, ADV_ERR_FORMAT, tpath,
                               "the transformed shape exceeds the range of a float");
    adv_result r = adv_mesh_transform(&p->mesh, p->transform);
    if (r != ADV_OK)
        return r;
    adv_mesh_bounds(&p->mesh, p->bounds.min, p->bounds.max);
    return adv__mesh_closed(&p->mesh, &p->closed);
}

static adv_result build_primitive(const adv__scene_ctx* c, adv_scene_primitive* p, size_t i)
{
    char path[64];
    snprintf(path, sizeof path, "primitives[%zu]", i);
    adv_result r;
    if (p->shape == ADV_SCENE_MESH) {
        const char* rel = p->mesh_path + strlen(c->base_dir) + 1;
        size_t n = strlen(c->name) + strlen(path) + strlen(rel) + 16;
        char* label = adv_alloc(c->allocator, n);
        if (!label)
            return adv__scene_fail(c, ADV_ERR_OUT_OF_MEMORY, path, "out of memory");
        snprintf(label, n, "%s: %s.mesh: %s", c->name, path, rel);
        r = load_mesh(c, p, label, &p->mesh);
        if (r == ADV_OK)
            r = prepare_mesh(c, label, &p->mesh);
        adv_free(c->allocator, label);
    } else {
        r = build_solid(p, &p->mesh, c->allocator);
    }
    return r == ADV_OK ? place(c, path, p) : r;
}

static adv_result build(const adv__scene_ctx* c, adv_scene* s, const adv__scene_given* given)
{
    s->bounds = adv_box3_empty();
    for (size_t i = 0; i < s->primitive_count; i++) {
        adv_result r = build_primitive(c, &s->primitives[i], i);
        if (r != ADV_OK)
            return r;
        s->bounds = adv_box3_union(&s->bounds, &s->primitives[i].bounds);
    }
    adv_result r = settle_camera(c, s, given->camera);
    if (r == ADV_OK && !given->light)
        default_light(s);
    return r;
}

/* ---- entry points ----------------------------------------------------------------------- */

/* jansson's message may quote the input: keep it printable. */
static void printable(char* s)
{
    for (; *s; s++)
        if ((unsigned char)*s < 0x20 || (unsigned char)*s >= 0x7f)
            *s = '?';
}

static adv_result parse(const char* json, size_t size, const adv__scene_ctx* c, adv_scene* s)
{
    if (size > ADV__SCENE_MAX_FILE_SIZE)
        return adv__scene_fail(c, ADV_ERR_LIMIT, "",
                               "%zu bytes exceed the limit of %zu for a "
                               "scene file",
                               size, ADV__SCENE_MAX_FILE_SIZE);
    json_error_t e;
    json_t* root = json_loadb(json, size, JSON_REJECT_DUPLICATES, &e);
    if (!root) {
        printable(e.text);
        adv_result r = json_error_code(&e) == json_error_out_of_memory ? ADV_ERR_OUT_OF_MEMORY
                                                                       : ADV_ERR_FORMAT;
        return adv__scene_fail(c, r, "", "line %d column %d: JSON syntax: %s", e.line, e.column,
                               e.text);
    }
    s->path = adv__scene_strndup(c->allocator, c->name, strlen(c->name));
    memcpy(s->background, default_background, sizeof default_background);
    adv__scene_given given = { 0 };
    adv_result r = s->path ? adv__scene_read_json(c, root, s, &given)
                           : adv__scene_fail(c, ADV_ERR_OUT_OF_MEMORY, "", "out of memory");
    json_decref(root);
    return r == ADV_OK ? build(c, s, &given) : r;
}

adv_result adv_scene_parse(adv_scene* out, const char* json, size_t size, const char* name,
                           const char* base_dir, const adv_allocator* allocator)
{
    ADV_ASSERT(out && (json || size == 0));
    *out = (adv_scene){ .allocator = allocator };
    adv__scene_ctx c = { name ? name : "scene", base_dir ? base_dir : ".", allocator };
    adv_result r = parse(json ? json : "", size, &c, out);
    if (r != ADV_OK)
        adv_scene_deinit(out);
    return r;
}

/* The directory part of path ("." when it has none), allocated. */
static char* dir_of(const char* path, const adv_allocator* a)
{
    const char* slash = strrchr(path, '/');
    if (!slash)
        return adv__scene_strndup(a, ".", 1);
    return adv__scene_strndup(a, path, slash == path ? 1 : (size_t)(slash - path));
}

adv_result adv_scene_load(adv_scene* out, const char* path, const adv_allocator* allocator)
{
    ADV_ASSERT(path && out);
    *out = (adv_scene){ .allocator = allocator };
    adv__scene_ctx c = { path, ".", allocator };
    struct stat st;
    if (stat(path, &st) == 0 && S_ISREG(st.st_mode) &&
        (uint64_t)st.st_size > ADV__SCENE_MAX_FILE_SIZE)
        return adv__scene_fail(&c, ADV_ERR_LIMIT, "",
                               "%llu bytes exceed the limit of %zu for "
                               "a scene file",
                               (unsigned long long)st.st_size, ADV__SCENE_MAX_FILE_SIZE);
    char* data;
    size_t size;
    adv_result r = adv__read_file(path, path, ADV__SCENE_MAX_FILE_SIZE, allocator, &data, &size);
    if (r != ADV_OK)
        return r;
    char* dir = dir_of(path, allocator);
    if (!dir) {
        adv_free(allocator, data);
        return adv__scene_fail(&c, ADV_ERR_OUT_OF_MEMORY, "", "out of memory");
    }
    r = adv_scene_parse(out, data, size, path, dir, allocator);
    adv_free(allocator, dir);
    adv_free(allocator, data);
    return r;
}
