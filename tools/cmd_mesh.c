/* advgl mesh VERB: the modelling toolkit of course chapter 3 on real model files. Every verb
 * reads any supported format and writes any supported format, chosen by the extension. */
#include "cli.h"

#include <advgl/atomic_file.h>
#include <advgl/mesh.h>
#include <advgl/mesh_io.h>
#include <advgl/mesh_orient.h>
#include <advgl/mesh_repair.h>
#include <advgl/normals.h>
#include <advgl/strips.h>
#include <advgl/tessellate_gl.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Options any verb may take; each verb reads the ones it knows. */
typedef struct mesh_options {
    const char* input;
    const char* output;
    const char* indices; /* strip: raw little-endian uint32 stream */
    const char* weight;  /* normals */
    const char* base;    /* sphere */
    const char* method;  /* orient */
    const char* split;   /* triangulate */
    double crease, tolerance;
    int freq;
    bool restart, degenerate, stats, positions_only, ascii;
} mesh_options;

typedef struct mesh_verb {
    const char* name;
    bool needs_input;
    bool needs_output;
    int (*run)(const mesh_options* o);
} mesh_verb;

static int load(const mesh_options* o, adv_mesh* m)
{
    adv_result r = adv_mesh_load(m, o->input, NULL);
    if (r != ADV_OK)
        return cli_runtime_error(&cmd_mesh, "cannot read %s: %s (see the message above)", o->input,
                                 adv_result_string(r));
    return 0;
}

/* Save m to o->output, print "wrote PATH: V vertices, F faces" and free m. */
static int save(const mesh_options* o, adv_mesh* m)
{
    adv_result r = adv_mesh_save(o->output, m, &(adv_mesh_save_desc){ .ascii = o->ascii });
    size_t v = m->vertex_count, f = m->face_count;
    adv_mesh_deinit(m);
    if (r != ADV_OK)
        return cli_runtime_error(&cmd_mesh, "cannot write %s: %s; nothing written", o->output,
                                 adv_result_string(r));
    printf("wrote %s: %zu vertices, %zu faces\n", o->output, v, f);
    return 0;
}

static int failed(const char* what, adv_result r)
{
    return cli_runtime_error(&cmd_mesh, "%s failed: %s", what, adv_result_string(r));
}

/* ---- info ------------------------------------------------------------------------------- */

static void print_face_sizes(const adv_mesh* m)
{
    size_t tri = 0, quad = 0, more = 0;
    for (size_t f = 0; f < m->face_count; f++) {
        uint32_t n = adv_mesh_face_size(m, f);
        tri += n == 3, quad += n == 4, more += n > 4;
    }
    printf("faces: %zu (%zu triangles, %zu quads, %zu larger polygons)\n", m->face_count, tri, quad,
           more);
}

static int run_info(const mesh_options* o)
{
    adv_mesh m = { 0 };
    int code = load(o, &m);
    if (code)
        return code;
    adv_mesh_check_report rep = { 0 };
    adv_result r =
        adv_mesh_check(&m, &(adv_mesh_check_desc){ .tolerance = (float)o->tolerance }, &rep);
    if (r != ADV_OK) {
        adv_mesh_deinit(&m);
        return failed("check", r);
    }
    float lo[3], hi[3];
    adv_mesh_bounds(&m, lo, hi);
    printf("file: %s\n", o->input);
    printf("vertices: %zu\n", m.vertex_count);
    print_face_sizes(&m);
    printf("triangles: %zu\n", adv_mesh_triangle_count(&m));
    printf("attributes:%s%s%s\n", m.normals ? " normals" : "", m.texcoords ? " texcoords" : "",
           m.colors ? " colors" : (m.normals || m.texcoords ? "" : " none"));
    printf("bounds: %g %g %g to %g %g %g (size %g)\n", (double)lo[0], (double)lo[1], (double)lo[2],
           (double)hi[0], (double)hi[1], (double)hi[2], (double)adv_mesh_size(&m));
    printf("components: %zu (%zu closed)\n", rep.component_count, rep.closed_component_count);
    printf("closed: %s\n",
           rep.component_count && rep.closed_component_count == rep.component_count ? "yes" : "no");
    printf("edges: %zu\n", rep.edge_count);
    printf("boundary edges: %zu\n", rep.boundary_edge_count);
    printf("non-manifold edges: %zu (%zu of them misoriented)\n", rep.nonmanifold_edge_count,
           rep.misoriented_edge_count);
    printf("degenerate faces: %zu\n", rep.degenerate_face_count);
    printf("t-junctions: %zu\n", rep.tjunction_count);
    printf("unclosed seam edges: %zu\n", rep.seam_edge_count);
    adv_mesh_deinit(&m);
    return 0;
}

/* ---- transforms ------------------------------------------------------------------------- */

static int run_weld(const mesh_options* o)
{
    adv_mesh src = { 0 }, dst = { 0 };
    int code = load(o, &src);
    if (code)
        return code;
    adv_mesh_weld_report rep = { 0 };
    adv_result r = adv_mesh_weld(&dst, &src,
                                 &(adv_mesh_weld_desc){ .tolerance = (float)o->tolerance,
                                                        .positions_only = o->positions_only },
                                 &rep);
    adv_mesh_deinit(&src);
    if (r != ADV_OK)
        return failed("weld", r);
    printf("merged %zu vertices; dropped %zu faces\n", rep.vertices_merged, rep.faces_dropped);
    return save(o, &dst);
}

static int run_fix_tjunctions(const mesh_options* o)
{
    adv_mesh src = { 0 }, dst = { 0 };
    int code = load(o, &src);
    if (code)
        return code;
    adv_mesh_tjunction_report rep = { 0 };
    adv_result r = adv_mesh_fix_tjunctions(
        &dst, &src, &(adv_mesh_tjunction_desc){ .tolerance = (float)o->tolerance }, &rep);
    adv_mesh_deinit(&src);
    if (r != ADV_OK)
        return failed("fix-tjunctions", r);
    printf("fixed %zu t-junctions on %zu edges\n", rep.tjunctions_fixed, rep.edges_split);
    return save(o, &dst);
}

static int run_orient(const mesh_options* o)
{
    adv_orient_method method = ADV_ORIENT_ROBUST;
    if (o->method && strcmp(o->method, "course") == 0)
        method = ADV_ORIENT_COURSE;
    else if (o->method && strcmp(o->method, "robust") != 0)
        return cli_usage_error(&cmd_mesh, "--method '%s': expected robust or course", o->method);
    adv_mesh m = { 0 };
    int code = load(o, &m);
    if (code)
        return code;
    adv_mesh_orient_report rep = { 0 };
    adv_result r = adv_mesh_orient(&m, &(adv_mesh_orient_desc){ .method = method }, &rep);
    if (r != ADV_OK) {
        adv_mesh_deinit(&m);
        return failed("orient", r);
    }
    printf("components: %zu; faces flipped: %zu; non-orientable: %zu; ambiguous: %zu; "
           "course and robust methods disagree on %zu\n",
           rep.component_count, rep.faces_flipped, rep.nonorientable_components,
           rep.ambiguous_components, rep.disagreements);
    return save(o, &m);
}

static int parse_split(const mesh_options* o, adv_quad_split* split)
{
    *split = ADV_QUAD_SPLIT_ANGLE;
    if (!o->split || strcmp(o->split, "angle") == 0)
        return 0;
    if (strcmp(o->split, "area") == 0)
        return *split = ADV_QUAD_SPLIT_AREA, 0;
    return cli_usage_error(&cmd_mesh, "--split '%s': expected angle or area", o->split);
}

static int run_triangulate(const mesh_options* o)
{
    adv_quad_split split;
    int code = parse_split(o, &split);
    adv_mesh src = { 0 }, dst = { 0 };
    if (code || (code = load(o, &src)))
        return code;
    adv_result r = adv_mesh_triangulate(&dst, &src, &(adv_triangulate_desc){ .quad_split = split });
    adv_mesh_deinit(&src);
    if (r != ADV_OK)
        return failed("triangulate", r);
    return save(o, &dst);
}

static int run_normals(const mesh_options* o)
{
    adv_normal_weight weight = ADV_NORMAL_WEIGHT_NONE;
    if (o->weight && strcmp(o->weight, "angle") == 0)
        weight = ADV_NORMAL_WEIGHT_ANGLE;
    else if (o->weight && strcmp(o->weight, "area") == 0)
        weight = ADV_NORMAL_WEIGHT_AREA;
    else if (o->weight && strcmp(o->weight, "none") != 0)
        return cli_usage_error(&cmd_mesh, "--weight '%s': expected none, angle or area", o->weight);
    adv_mesh src = { 0 }, dst = { 0 };
    int code = load(o, &src);
    if (code)
        return code;
    adv_result r = adv_mesh_normals(
        &dst, &src, &(adv_normals_desc){ .crease_degrees = (float)o->crease, .weight = weight });
    adv_mesh_deinit(&src);
    if (r != ADV_OK)
        return failed("normals", r);
    return save(o, &dst);
}

/* ---- strips ----------------------------------------------------------------------------- */

/* Write n indices as raw little-endian uint32, atomically. */
static adv_result write_indices(const char* path, const uint32_t* idx, size_t n)
{
    adv_atomic_file f;
    adv_result r = adv_atomic_file_open(&f, path);
    for (size_t i = 0; r == ADV_OK && i < n; i++) {
        unsigned char b[4] = { (unsigned char)idx[i], (unsigned char)(idx[i] >> 8),
                               (unsigned char)(idx[i] >> 16), (unsigned char)(idx[i] >> 24) };
        fwrite(b, 1, 4, f.fp);
    }
    return r == ADV_OK ? adv_atomic_file_commit(&f) : r;
}

/* The mesh as triangles: polygons are triangulated first (the strips index its vertices). */
static adv_result as_triangles(adv_mesh* m)
{
    if (adv_mesh_triangle_count(m) == m->face_count)
        return ADV_OK;
    adv_mesh t = { 0 };
    adv_result r = adv_mesh_triangulate(&t, m, NULL);
    adv_mesh_deinit(m);
    *m = t;
    return r;
}

static int run_strip(const mesh_options* o)
{
    if (o->restart && o->degenerate)
        return cli_usage_error(&cmd_mesh, "--restart and --degenerate exclude each other");
    adv_mesh m = { 0 };
    int code = load(o, &m);
    if (code)
        return code;
    adv_result r = as_triangles(&m);
    adv_strips_desc desc = { .join = o->degenerate ? ADV_STRIPS_JOIN_DEGENERATE
                                                   : ADV_STRIPS_JOIN_RESTART };
    size_t cap = adv_strips_bound(m.face_count, &desc), n = 0;
    uint32_t* idx = r == ADV_OK ? malloc((cap ? cap : 1) * sizeof *idx) : NULL;
    adv_strips_stats st = { 0 };
    if (r == ADV_OK)
        r = idx ? adv_strips_build(idx, cap, &m, &desc, &n, &st) : ADV_ERR_OUT_OF_MEMORY;
    if (r == ADV_OK && o->indices && (r = write_indices(o->indices, idx, n)) != ADV_OK)
        cli_runtime_error(&cmd_mesh, "cannot write %s", o->indices);
    free(idx);
    if (r != ADV_OK) {
        adv_mesh_deinit(&m);
        return failed("strip", r);
    }
    if (o->stats)
        printf("triangles=%zu indices=%zu strips=%zu singletons=%zu indices_per_triangle=%.4f\n",
               st.triangles, st.indices, st.strips, st.singletons, st.indices_per_triangle);
    if (o->output)
        return save(o, &m);
    adv_mesh_deinit(&m);
    return 0;
}

/* ---- sphere ----------------------------------------------------------------------------- */

static int run_sphere(const mesh_options* o)
{
    adv_sphere_base base;
    if (!o->base || strcmp(o->base, "icosa") == 0)
        base = ADV_SPHERE_ICOSAHEDRON;
    else if (strcmp(o->base, "octa") == 0)
        base = ADV_SPHERE_OCTAHEDRON;
    else if (strcmp(o->base, "latlong") == 0)
        base = ADV_SPHERE_LATLONG;
    else
        return cli_usage_error(&cmd_mesh, "--base '%s': expected octa, icosa or latlong", o->base);
    adv_mesh m = { 0 };
    adv_result r = adv_sphere_subdivided_mesh(
        &m, &(adv_sphere_subdivided_desc){ .base = base,
                                           .frequency = (uint32_t)(o->freq > 0 ? o->freq : 4) });
    if (r != ADV_OK)
        return failed("sphere", r);
    adv_area_stats a = adv_mesh_triangle_area_stats(&m);
    printf("triangles=%zu area_min=%.6g area_max=%.6g area_ratio=%.4f\n", a.triangles, a.min, a.max,
           a.ratio);
    return save(o, &m);
}

/* ---- dispatch --------------------------------------------------------------------------- */

static const mesh_verb verbs[] = {
    { "info", true, false, run_info },
    { "weld", true, true, run_weld },
    { "fix-tjunctions", true, true, run_fix_tjunctions },
    { "orient", true, true, run_orient },
    { "triangulate", true, true, run_triangulate },
    { "normals", true, true, run_normals },
    { "strip", true, false, run_strip },
    { "sphere", false, true, run_sphere },
};

/* Parse argv[2..] into o; returns 0 or EXIT_USAGE. */
static int parse(int argc, char** argv, mesh_options* o)
{
    for (int i = 2; i < argc; i++) {
        int m;
        if ((m = cli_opt_string(&cmd_mesh, argc, argv, &i, "-o", &o->output)) ||
            (m = cli_opt_string(&cmd_mesh, argc, argv, &i, "--out", &o->output)) ||
            (m = cli_opt_string(&cmd_mesh, argc, argv, &i, "--indices", &o->indices)) ||
            (m = cli_opt_string(&cmd_mesh, argc, argv, &i, "--weight", &o->weight)) ||
            (m = cli_opt_string(&cmd_mesh, argc, argv, &i, "--base", &o->base)) ||
            (m = cli_opt_string(&cmd_mesh, argc, argv, &i, "--method", &o->method)) ||
            (m = cli_opt_string(&cmd_mesh, argc, argv, &i, "--split", &o->split)) ||
            (m = cli_opt_double(&cmd_mesh, argc, argv, &i, "--crease", 0.001, 180, &o->crease)) ||
            (m = cli_opt_double(&cmd_mesh, argc, argv, &i, "--tolerance", 0, 1, &o->tolerance)) ||
            (m = cli_opt_int(&cmd_mesh, argc, argv, &i, "--freq", 1, 4096, &o->freq))) {
            if (m < 0)
                return EXIT_USAGE;
        } else if (strcmp(argv[i], "--restart") == 0) {
            o->restart = true;
        } else if (strcmp(argv[i], "--degenerate") == 0) {
            o->degenerate = true;
        } else if (strcmp(argv[i], "--stats") == 0) {
            o->stats = true;
        } else if (strcmp(argv[i], "--positions-only") == 0) {
            o->positions_only = true;
        } else if (strcmp(argv[i], "--ascii") == 0) {
            o->ascii = true;
        } else if (argv[i][0] == '-' && argv[i][1]) {
            return cli_usage_error(&cmd_mesh, "unknown option '%s'", argv[i]);
        } else if (!o->input) {
            o->input = argv[i];
        } else {
            return cli_usage_error(&cmd_mesh, "unexpected argument '%s'", argv[i]);
        }
    }
    return 0;
}

static int mesh_main(int argc, char** argv)
{
    if (argc < 2)
        return cli_usage_error(&cmd_mesh, "which verb?");
    const mesh_verb* v = NULL;
    for (size_t i = 0; i < sizeof verbs / sizeof verbs[0]; i++)
        if (strcmp(argv[1], verbs[i].name) == 0)
            v = &verbs[i];
    if (!v)
        return cli_usage_error(&cmd_mesh, "unknown verb '%s'", argv[1]);
    mesh_options o = { 0 };
    int code = parse(argc, argv, &o);
    if (code)
        return code;
    if (v->needs_input && !o.input)
        return cli_usage_error(&cmd_mesh, "%s needs an input FILE", v->name);
    if (!v->needs_input && o.input)
        return cli_usage_error(&cmd_mesh, "%s takes no input file ('%s')", v->name, o.input);
    if (v->needs_output && !o.output)
        return cli_usage_error(&cmd_mesh, "%s needs -o OUT", v->name);
    return v->run(&o);
}

const cli_command cmd_mesh = {
    .name = "mesh",
    .summary = "model files: info, weld, T-junctions, orient, triangulate, normals, strips",
    .usage = "usage: advgl mesh info FILE [--tolerance F]\n"
             "       advgl mesh weld FILE -o OUT [--tolerance F] [--positions-only]\n"
             "       advgl mesh fix-tjunctions FILE -o OUT [--tolerance F]\n"
             "       advgl mesh orient FILE -o OUT [--method robust|course]\n"
             "       advgl mesh triangulate FILE -o OUT [--split angle|area]\n"
             "       advgl mesh normals FILE -o OUT [--crease DEG] [--weight none|angle|area]\n"
             "       advgl mesh strip FILE [--restart|--degenerate] [--stats] [-o OUT]\n"
             "                              [--indices OUT.u32]\n"
             "       advgl mesh sphere --base octa|icosa|latlong --freq N -o OUT\n\n"
             "The modelling tools of course chapter 3. FILE and OUT may be OBJ, PLY, STL, OFF,\n"
             "glTF (.gltf, .glb) -- chosen by the extension; --ascii writes text PLY or STL.\n"
             "Faces keep their polygons except where a verb makes triangles (and STL, which\n"
             "holds only triangles). Outputs are written whole or not at all.\n"
             "  info            counts, bounds, components, closed or not, and the problems\n"
             "                  found: boundary, non-manifold and misoriented edges, degenerate\n"
             "                  faces, T-junctions, unclosed seams\n"
             "  weld            merge coincident vertices; --tolerance is a fraction of the\n"
             "                  model's size (default 1e-6)\n"
             "  fix-tjunctions  split edges at T-vertices and re-triangulate the faces on them\n"
             "  orient          consistent winding per component, then outward\n"
             "  triangulate     quads by the larger normal angle (Figure 2) or closest areas;\n"
             "                  larger and concave polygons through GLU's tessellator\n"
             "  normals         smooth normals split at creases sharper than --crease (45)\n"
             "  strip           greedy strips (3.4.1); --stats prints 'triangles=T indices=I\n"
             "                  strips=S singletons=N indices_per_triangle=X'; --indices writes\n"
             "                  the stream as little-endian uint32 (restart 0xFFFFFFFF); -o the\n"
             "                  mesh whose vertices it indexes\n"
             "  sphere          a subdivided sphere (each edge into N); prints the area ratio\n",
    .main = mesh_main,
};
