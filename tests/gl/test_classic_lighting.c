/* The classic pipeline's lighting against the OpenGL 1.2 equation (section 2.13.1), evaluated
 * here in double precision: every term on its own and all together, per vertex and per
 * fragment, on a sphere with one vertex per pixel (so Gouraud shading is compared exactly
 * where it is defined), and per fragment at every pixel of a coarse plane. */
#include "classic_test.h"

/* ---- the reference: a scene in the terms of the GL 1.2 specification -------------------- */

typedef struct ref_light {
    bool on;
    double ambient[4], diffuse[4], specular[4];
    double position[4]; /* object coordinates of the light-setting modelview */
    double spot_direction[3];
    double spot_exponent, spot_cutoff; /* degrees; 180: no spotlight */
    double kc, kl, kq;
} ref_light;

typedef struct ref_material {
    double ambient[4], diffuse[4], specular[4], emission[4], shininess;
} ref_material;

typedef enum ref_color_material {
    REF_CM_OFF,
    REF_CM_AMBIENT_AND_DIFFUSE,
    REF_CM_AMBIENT,
    REF_CM_DIFFUSE,
    REF_CM_SPECULAR,
    REF_CM_EMISSION
} ref_color_material;

typedef struct ref_scene {
    const char* name;
    ref_light lights[3];
    ref_material front, back;
    double model_ambient[3];
    bool local_viewer, two_side, separate_specular;
    ref_color_material color_material;
    bool flip; /* draw the sphere's back faces (normals away from the viewer) */
} ref_scene;

/* The modelviews: lights are set under `view`; the sphere is drawn under `object`. */
static dmat4 light_view(void)
{
    return dm_mul(dm_rotate(20.0, 0, 1, 0), dm_translate(0.1, -0.2, 0.3));
}

static dmat4 object_view(void)
{
    dmat4 m = dm_mul(dm_translate(0.05, -0.03, -0.2), dm_rotate(35.0, 1, 1, 0.3));
    return dm_mul(m, dm_scale(1.3, 0.8, 1.1)); /* non-uniform: normals need the inverse transpose */
}

typedef struct ref_result {
    double rgba[4];
    bool ambiguous; /* a discontinuity (spot cone edge, the n.L = 0 specular step) is too close */
} ref_result;

/* max(x, 0)^e with 0^0 = 1, as C's pow. */
static double ref_pow(double x, double e) { return pow(x > 0.0 ? x : 0.0, e); }

/* Light the eye-space point p, unit normal n (as the mesh gives it), vertex colour col,
 * on a face that is front-facing or not. */
static ref_result ref_light_point(const ref_scene* s, const double p[3], const double n_in[3],
                                  const double col[4], bool front_facing)
{
    ref_result out = { { 0 }, false };
    double n[3] = { n_in[0], n_in[1], n_in[2] };
    ref_material m = s->front;
    if (!front_facing && s->two_side) {
        m = s->back;
        for (int k = 0; k < 3; k++)
            n[k] = -n[k];
    }
    switch (s->color_material) {
    case REF_CM_AMBIENT_AND_DIFFUSE:
        memcpy(m.ambient, col, sizeof m.ambient);
        memcpy(m.diffuse, col, sizeof m.diffuse);
        break;
    case REF_CM_AMBIENT: memcpy(m.ambient, col, sizeof m.ambient); break;
    case REF_CM_DIFFUSE: memcpy(m.diffuse, col, sizeof m.diffuse); break;
    case REF_CM_SPECULAR: memcpy(m.specular, col, sizeof m.specular); break;
    case REF_CM_EMISSION: memcpy(m.emission, col, sizeof m.emission); break;
    case REF_CM_OFF: break;
    }
    double primary[3], secondary[3] = { 0, 0, 0 };
    for (int k = 0; k < 3; k++)
        primary[k] = m.emission[k] + m.ambient[k] * s->model_ambient[k];
    dmat4 view = light_view();
    for (int i = 0; i < 3; i++) {
        const ref_light* l = &s->lights[i];
        if (!l->on)
            continue;
        double lp[4];
        dm_apply(&view, l->position, lp);
        /* VP: from the vertex to the light; attenuation only for a positional light. */
        double vp[3], att = 1.0;
        if (lp[3] != 0.0) {
            for (int k = 0; k < 3; k++)
                vp[k] = lp[k] / lp[3] - p[k];
            double d = sqrt(dot3(vp, vp));
            att = 1.0 / (l->kc + l->kl * d + l->kq * d * d);
        } else {
            memcpy(vp, lp, sizeof vp);
        }
        normalize3(vp);
        double spot = 1.0;
        if (l->spot_cutoff != 180.0) {
            double sd4[4] = { l->spot_direction[0], l->spot_direction[1], l->spot_direction[2], 0 };
            double sd[4];
            dm_apply(&view, sd4, sd);
            normalize3(sd);
            double c = -dot3(vp, sd); /* the light-to-vertex direction . spot direction */
            double cos_cut = cos(l->spot_cutoff * PI / 180.0);
            if (fabs(c - cos_cut) < 2e-4)
                out.ambiguous = true;
            spot = c >= cos_cut ? ref_pow(c, l->spot_exponent) : 0.0;
        }
        double n_dot_vp = dot3(n, vp);
        double h[3];
        for (int k = 0; k < 3; k++) {
            double eye_dir = 0.0;
            if (s->local_viewer) {
                double len = sqrt(dot3(p, p));
                eye_dir = -p[k] / len;
            } else {
                eye_dir = k == 2 ? 1.0 : 0.0;
            }
            h[k] = vp[k] + eye_dir;
        }
        normalize3(h);
        double f = n_dot_vp > 0.0 ? 1.0 : 0.0;
        double spec_power = f * ref_pow(dot3(n, h), m.shininess);
        if (fabs(n_dot_vp) < 1e-4 && ref_pow(dot3(n, h), m.shininess) > 1e-3)
            out.ambiguous = true;
        for (int k = 0; k < 3; k++) {
            double a = m.ambient[k] * l->ambient[k];
            double d = (n_dot_vp > 0.0 ? n_dot_vp : 0.0) * m.diffuse[k] * l->diffuse[k];
            double sp = spec_power * m.specular[k] * l->specular[k];
            primary[k] += att * spot * (a + d);
            if (s->separate_specular)
                secondary[k] += att * spot * sp;
            else
                primary[k] += att * spot * sp;
        }
    }
    for (int k = 0; k < 3; k++)
        out.rgba[k] = clampd(clampd(primary[k], 0, 1) + clampd(secondary[k], 0, 1), 0, 1);
    out.rgba[3] = clampd(m.diffuse[3], 0, 1);
    return out;
}

/* ---- the same scene as adv_classic_state ---------------------------------------------------- */

static void to_float4(float out[4], const double in[4]) { dm_float4(out, in); }

static adv_material to_material(const ref_material* m)
{
    adv_material out;
    to_float4(out.ambient, m->ambient);
    to_float4(out.diffuse, m->diffuse);
    to_float4(out.specular, m->specular);
    to_float4(out.emission, m->emission);
    out.shininess = (float)m->shininess;
    return out;
}

static void scene_state(const ref_scene* s, adv_lighting_eval eval, adv_classic_state* st)
{
    adv_classic_state_default(st);
    dmat4 proj = grid_projection(), obj = object_view(), view = light_view();
    dm_to_mat4(&proj, st->projection);
    dm_to_mat4(&obj, st->modelview);
    mat4 view_f;
    dm_to_mat4(&view, view_f);
    st->lighting = true;
    st->eval = eval;
    st->local_viewer = s->local_viewer;
    st->two_side = s->two_side;
    st->separate_specular = s->separate_specular;
    for (int k = 0; k < 3; k++)
        st->light_model_ambient[k] = (float)s->model_ambient[k];
    st->front = to_material(&s->front);
    st->back = to_material(&s->back);
    if (s->color_material != REF_CM_OFF) {
        static const adv_color_material_mode modes[] = {
            [REF_CM_AMBIENT_AND_DIFFUSE] = ADV_COLOR_MATERIAL_AMBIENT_AND_DIFFUSE,
            [REF_CM_AMBIENT] = ADV_COLOR_MATERIAL_AMBIENT,
            [REF_CM_DIFFUSE] = ADV_COLOR_MATERIAL_DIFFUSE,
            [REF_CM_SPECULAR] = ADV_COLOR_MATERIAL_SPECULAR,
            [REF_CM_EMISSION] = ADV_COLOR_MATERIAL_EMISSION,
        };
        st->color_material = true;
        st->color_material_mode = modes[s->color_material];
    }
    for (int i = 0; i < 3; i++) {
        const ref_light* l = &s->lights[i];
        adv_classic_light* g = &st->lights[i];
        g->enabled = l->on;
        to_float4(g->ambient, l->ambient);
        to_float4(g->diffuse, l->diffuse);
        to_float4(g->specular, l->specular);
        float pos[4], dir[3] = { (float)l->spot_direction[0], (float)l->spot_direction[1],
                                 (float)l->spot_direction[2] };
        to_float4(pos, l->position);
        adv_classic_set_light_position(st, i, pos, view_f);
        adv_classic_set_spot_direction(st, i, dir, view_f);
        g->spot_exponent = (float)l->spot_exponent;
        g->spot_cutoff = (float)l->spot_cutoff;
        g->constant_attenuation = (float)l->kc;
        g->linear_attenuation = (float)l->kl;
        g->quadratic_attenuation = (float)l->kq;
    }
}

/* ---- scenes --------------------------------------------------------------------------------- */

/* One light of colour 0 everywhere, at (0,0,1,0); defaults otherwise. */
static ref_light dark_light(void)
{
    return (ref_light){ .on = true,
                        .ambient = { 0, 0, 0, 1 },
                        .diffuse = { 0, 0, 0, 1 },
                        .specular = { 0, 0, 0, 1 },
                        .position = { 0, 0, 1, 0 },
                        .spot_direction = { 0, 0, -1 },
                        .spot_cutoff = 180,
                        .kc = 1 };
}

static ref_material black_material(void)
{
    return (ref_material){ .ambient = { 0, 0, 0, 1 },
                           .diffuse = { 0, 0, 0, 1 },
                           .specular = { 0, 0, 0, 1 },
                           .emission = { 0, 0, 0, 1 } };
}

static ref_scene base_scene(const char* name)
{
    ref_scene s = { .name = name };
    s.front = black_material();
    s.back = black_material();
    return s;
}

static void set3(double dst[], double a, double b, double c)
{
    dst[0] = a;
    dst[1] = b;
    dst[2] = c;
}

/* A light in front of the sphere (light-view coordinates), for the attenuation cases. */
static ref_light point_light(void)
{
    ref_light l = dark_light();
    set3(l.position, 0.6, 0.9, -2.2);
    l.position[3] = 1.0;
    set3(l.diffuse, 0.9, 0.8, 1.0);
    set3(l.ambient, 0.2, 0.3, 0.1);
    return l;
}

enum { SCENE_COUNT = 24 };

static int build_scenes(ref_scene* out)
{
    int n = 0;
    ref_scene s;

    s = base_scene("emission");
    set3(s.front.emission, 0.3, 0.5, 0.7);
    out[n++] = s;

    s = base_scene("global ambient");
    set3(s.model_ambient, 0.4, 0.3, 0.9);
    set3(s.front.ambient, 0.9, 0.6, 0.5);
    out[n++] = s;

    s = base_scene("light ambient");
    s.lights[0] = dark_light();
    set3(s.lights[0].ambient, 0.3, 0.6, 0.5);
    set3(s.front.ambient, 0.8, 0.9, 0.7);
    out[n++] = s;

    s = base_scene("diffuse directional");
    s.lights[0] = dark_light();
    set3(s.lights[0].position, 1.0, 1.2, 2.0);
    set3(s.lights[0].diffuse, 0.9, 0.8, 0.7);
    set3(s.front.diffuse, 0.8, 0.9, 1.0);
    out[n++] = s;

    s = base_scene("diffuse positional");
    s.lights[0] = dark_light();
    set3(s.lights[0].position, -1.0, 0.8, -2.5);
    s.lights[0].position[3] = 1.0;
    set3(s.lights[0].diffuse, 1.0, 0.7, 0.5);
    set3(s.front.diffuse, 0.9, 0.9, 0.9);
    out[n++] = s;

    s = base_scene("specular, infinite viewer");
    s.lights[0] = dark_light();
    set3(s.lights[0].position, 0.7, 0.5, 1.0);
    set3(s.lights[0].specular, 1.0, 0.9, 0.8);
    set3(s.front.specular, 0.9, 0.9, 0.9);
    s.front.shininess = 24;
    out[n++] = s;

    s = out[n - 1];
    s.name = "specular, local viewer";
    s.local_viewer = true;
    out[n++] = s;

    s = base_scene("specular, positional light, local viewer");
    s.lights[0] = dark_light();
    set3(s.lights[0].position, 0.4, 0.6, -2.0);
    s.lights[0].position[3] = 1.0;
    set3(s.lights[0].specular, 1.0, 1.0, 1.0);
    set3(s.front.specular, 0.8, 0.7, 0.9);
    s.front.shininess = 60;
    s.local_viewer = true;
    out[n++] = s;

    s = base_scene("specular, shininess 0");
    s.lights[0] = dark_light();
    set3(s.lights[0].position, 0.5, 0.3, 1.0);
    set3(s.lights[0].specular, 0.5, 0.4, 0.3);
    set3(s.front.specular, 1.0, 1.0, 1.0);
    out[n++] = s;

    s = base_scene("constant attenuation");
    s.lights[0] = point_light();
    s.lights[0].kc = 2.5;
    set3(s.front.diffuse, 1.0, 1.0, 1.0);
    set3(s.front.ambient, 1.0, 1.0, 1.0);
    out[n++] = s;

    s = out[n - 1];
    s.name = "linear attenuation";
    s.lights[0].kc = 0.0;
    s.lights[0].kl = 0.45;
    out[n++] = s;

    s = out[n - 1];
    s.name = "quadratic attenuation";
    s.lights[0].kl = 0.0;
    s.lights[0].kq = 0.25;
    out[n++] = s;

    s = base_scene("spotlight cutoff");
    s.lights[0] = dark_light();
    set3(s.lights[0].position, 0.0, 0.0, -1.5);
    s.lights[0].position[3] = 1.0;
    set3(s.lights[0].spot_direction, 0.1, 0.05, -1.0);
    s.lights[0].spot_cutoff = 12.0;
    set3(s.lights[0].diffuse, 1.0, 0.9, 0.8);
    set3(s.lights[0].ambient, 0.2, 0.2, 0.2);
    set3(s.front.diffuse, 1.0, 1.0, 1.0);
    set3(s.front.ambient, 1.0, 1.0, 1.0);
    out[n++] = s;

    s = out[n - 1];
    s.name = "spotlight exponent";
    s.lights[0].spot_cutoff = 40.0;
    s.lights[0].spot_exponent = 12.0;
    out[n++] = s;

    s = base_scene("two-sided, back faces");
    s.flip = true;
    s.two_side = true;
    s.lights[0] = dark_light();
    set3(s.lights[0].position, 0.6, 0.8, 1.0);
    set3(s.lights[0].diffuse, 0.9, 0.9, 0.9);
    set3(s.lights[0].specular, 1.0, 1.0, 1.0);
    set3(s.model_ambient, 0.2, 0.2, 0.2);
    set3(s.front.diffuse, 1.0, 0.0, 0.0);
    set3(s.front.ambient, 1.0, 0.0, 0.0);
    set3(s.back.diffuse, 0.1, 0.8, 0.4);
    set3(s.back.ambient, 0.3, 0.3, 0.9);
    set3(s.back.specular, 0.6, 0.6, 0.6);
    s.back.diffuse[3] = 0.75;
    s.back.shininess = 16;
    out[n++] = s;

    s = out[n - 1];
    s.name = "one-sided, back faces";
    s.two_side = false;
    out[n++] = s;

    static const ref_color_material modes[] = { REF_CM_AMBIENT_AND_DIFFUSE, REF_CM_AMBIENT,
                                                REF_CM_DIFFUSE, REF_CM_SPECULAR, REF_CM_EMISSION };
    static const char* const mode_names[] = { "colour material ambient and diffuse",
                                              "colour material ambient", "colour material diffuse",
                                              "colour material specular",
                                              "colour material emission" };
    for (int i = 0; i < 5; i++) {
        s = base_scene(mode_names[i]);
        s.color_material = modes[i];
        s.lights[0] = dark_light();
        set3(s.lights[0].position, -0.5, 0.7, 1.0);
        set3(s.lights[0].ambient, 0.3, 0.3, 0.3);
        set3(s.lights[0].diffuse, 0.7, 0.7, 0.7);
        set3(s.lights[0].specular, 0.8, 0.8, 0.8);
        set3(s.front.ambient, 0.1, 0.2, 0.1);
        set3(s.front.diffuse, 0.2, 0.1, 0.3);
        set3(s.front.specular, 0.3, 0.3, 0.3);
        set3(s.front.emission, 0.05, 0.1, 0.0);
        s.front.shininess = 10;
        out[n++] = s;
    }

    s = base_scene("separate specular (untextured)");
    s.separate_specular = true;
    s.lights[0] = dark_light();
    set3(s.lights[0].position, 0.3, 0.4, 1.0);
    set3(s.lights[0].diffuse, 0.6, 0.5, 0.4);
    set3(s.lights[0].specular, 1.0, 1.0, 1.0);
    set3(s.front.diffuse, 1.0, 1.0, 1.0);
    set3(s.front.specular, 0.7, 0.7, 0.7);
    s.front.shininess = 30;
    out[n++] = s;

    s = base_scene("all together");
    s.local_viewer = true;
    s.color_material = REF_CM_DIFFUSE;
    set3(s.model_ambient, 0.1, 0.15, 0.2);
    set3(s.front.emission, 0.05, 0.02, 0.0);
    set3(s.front.ambient, 0.3, 0.3, 0.4);
    set3(s.front.specular, 0.6, 0.6, 0.5);
    s.front.shininess = 18;
    s.lights[0] = dark_light();
    set3(s.lights[0].position, 1.0, 0.5, 0.8);
    set3(s.lights[0].diffuse, 0.5, 0.5, 0.6);
    set3(s.lights[0].specular, 0.7, 0.7, 0.7);
    s.lights[1] = point_light();
    s.lights[1].kc = 0.5;
    s.lights[1].kl = 0.2;
    s.lights[1].kq = 0.1;
    set3(s.lights[1].specular, 0.5, 0.6, 0.4);
    s.lights[2] = out[12].lights[0]; /* the spotlight */
    s.lights[2].spot_cutoff = 30.0;
    s.lights[2].spot_exponent = 4.0;
    set3(s.lights[2].specular, 0.4, 0.4, 0.4);
    out[n++] = s;
    ADV_ASSERT(n <= SCENE_COUNT);
    return n;
}

/* ---- comparison ------------------------------------------------------------------------------ */

/* Render scene s on the pixel-grid sphere with eval and compare every drawn pixel (each one
 * a vertex) to the reference. Returns the number of pixels compared. */
static int check_scene(const ref_scene* s, adv_lighting_eval eval, double tolerance)
{
    dmat4 obj = object_view();
    grid_sphere* g = calloc(1, sizeof *g);
    assert_non_null(g);
    grid_sphere_build(g, &obj, s->flip);
    adv_classic_state st;
    scene_state(s, eval, &st);
    adv_gl_mesh_desc mesh = grid_sphere_mesh(g, s->color_material != REF_CM_OFF);
    adv_image img = { 0 };
    classic_render(&classic, &st, &mesh, GRID, GRID, ADV_COLOR_RGBA8, &img);
    adv_image expected = { 0 };
    assert_int_equal(adv_image_init(&expected, GRID, GRID, 4, ADV_PIXEL_F32, NULL), ADV_OK);
    int compared = 0, ambiguous = 0, worst_x = -1, worst_y = -1;
    double worst = 0.0;
    for (int j = 0; j < GRID; j++)
        for (int i = 0; i < GRID; i++) {
            bool drawn = px(&img, i, j, 3) > 0.0 || px(&img, i, j, 0) > 0.0 ||
                         px(&img, i, j, 1) > 0.0 || px(&img, i, j, 2) > 0.0;
            if (!drawn)
                continue;
            if (g->index[i][j] < 0)
                fail_msg("%s: pixel (%d, %d) drawn without a vertex", s->name, i, j);
            double col[4];
            grid_color(g->eye[i][j], col);
            ref_result want = ref_light_point(s, g->eye[i][j], g->normal[i][j], col, !s->flip);
            for (int k = 0; k < 4; k++)
                adv_image_set(&expected, (uint32_t)i, GRID - 1u - (uint32_t)j, (uint32_t)k,
                              (float)want.rgba[k]);
            if (want.ambiguous) {
                ambiguous++;
                continue;
            }
            compared++;
            for (int k = 0; k < 4; k++) {
                double d = fabs(px(&img, i, j, k) - want.rgba[k]);
                if (d > worst) {
                    worst = d;
                    worst_x = i;
                    worst_y = j;
                }
            }
        }
    if (worst > tolerance) {
        char name[128];
        snprintf(name, sizeof name, "classic-lighting-%s-%s", s->name,
                 eval == ADV_LIGHTING_PER_VERTEX ? "vertex" : "fragment");
        for (char* c = name; *c; c++)
            if (*c == ' ' || *c == ',' || *c == '(' || *c == ')')
                *c = '_';
        adv_test_save_failure(name, &img, &expected, tolerance);
        fail_msg("%s (%s): pixel (%d, %d) differs by %.4f (> %.4f)", s->name,
                 eval == ADV_LIGHTING_PER_VERTEX ? "per vertex" : "per fragment", worst_x, worst_y,
                 worst, tolerance);
    }
    /* Nearly every vertex is drawn, and the discontinuities excuse few pixels. */
    assert_true(compared + ambiguous > (int)(0.9 * (double)g->vertex_count));
    assert_true(ambiguous < compared / 20 + 1);
    adv_image_deinit(&expected);
    adv_image_deinit(&img);
    grid_sphere_free(g);
    free(g);
    return compared;
}

static void test_each_term_per_vertex(void** state)
{
    (void)state;
    ref_scene scenes[SCENE_COUNT];
    int n = build_scenes(scenes);
    for (int i = 0; i < n; i++)
        assert_true(check_scene(&scenes[i], ADV_LIGHTING_PER_VERTEX, 2.0 / 255.0) > 1000);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "lighting per vertex");
}

static void test_each_term_per_fragment(void** state)
{
    (void)state;
    ref_scene scenes[SCENE_COUNT];
    int n = build_scenes(scenes);
    for (int i = 0; i < n; i++)
        assert_true(check_scene(&scenes[i], ADV_LIGHTING_PER_FRAGMENT, 2.0 / 255.0) > 1000);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "lighting per fragment");
}

/* The terms really are separate: each scene's image differs from the dark one. */
static void test_scenes_are_not_trivial(void** state)
{
    (void)state;
    ref_scene scenes[SCENE_COUNT];
    int n = build_scenes(scenes);
    dmat4 obj = object_view();
    grid_sphere* g = calloc(1, sizeof *g);
    assert_non_null(g);
    grid_sphere_build(g, &obj, false);
    for (int s = 0; s < n; s++) {
        double lo = 1.0, hi = 0.0;
        for (int j = 0; j < GRID; j++)
            for (int i = 0; i < GRID; i++) {
                if (g->index[i][j] < 0)
                    continue;
                double col[4];
                grid_color(g->eye[i][j], col);
                ref_result r =
                    ref_light_point(&scenes[s], g->eye[i][j], g->normal[i][j], col, true);
                double sum = r.rgba[0] + r.rgba[1] + r.rgba[2];
                lo = sum < lo ? sum : lo;
                hi = sum > hi ? sum : hi;
            }
        if (!(hi > 0.1))
            fail_msg("scene %s is black", scenes[s].name);
    }
    grid_sphere_free(g);
    free(g);
}

/* ---- per fragment on a coarse plane: exact at every pixel; per vertex is not --------------- */

enum { PLANE = 64 };

/* A square of 4 vertices, eye z = -2 under a perspective frustum, lit by a close positional
 * light with a tight highlight (local viewer), which Gouraud shading misses. */
static void plane_state(adv_classic_state* st, adv_lighting_eval eval, dmat4* proj)
{
    adv_classic_state_default(st);
    *proj = dm_frustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    dm_to_mat4(proj, st->projection);
    st->lighting = true;
    st->eval = eval;
    st->local_viewer = true;
    st->light_model_ambient[0] = st->light_model_ambient[1] = st->light_model_ambient[2] = 0;
    adv_classic_light* l = &st->lights[0];
    l->enabled = true;
    mat4 id;
    glm_mat4_identity(id);
    adv_classic_set_light_position(st, 0, (float[4]){ 0.15f, -0.1f, -1.6f, 1.0f }, id);
    l->quadratic_attenuation = 0.5f;
    st->front.diffuse[0] = 0.6f;
    st->front.diffuse[1] = 0.5f;
    st->front.diffuse[2] = 0.4f;
    st->front.specular[0] = st->front.specular[1] = st->front.specular[2] = 0.9f;
    st->front.shininess = 40.0f;
}

/* The reference at pixel (i, j): the ray through its centre meets the plane z = -2. */
static void plane_reference(const dmat4* proj, int i, int j, double out[3])
{
    dmat4 inv = dm_inverse(*proj);
    double ndc[4] = { (i + 0.5) / (PLANE / 2.0) - 1.0, (j + 0.5) / (PLANE / 2.0) - 1.0, -1, 1 };
    double e[4];
    dm_apply(&inv, ndc, e);
    double t = -2.0 / (e[2] / e[3]);
    double p[3] = { e[0] / e[3] * t, e[1] / e[3] * t, -2.0 };
    double n[3] = { 0, 0, 1 };
    double l[3] = { 0.15 - p[0], -0.1 - p[1], -1.6 - p[2] };
    double d = sqrt(dot3(l, l));
    normalize3(l);
    double v[3] = { -p[0], -p[1], -p[2] };
    normalize3(v);
    double h[3] = { l[0] + v[0], l[1] + v[1], l[2] + v[2] };
    normalize3(h);
    double att = 1.0 / (1.0 + 0.5 * d * d);
    double nl = dot3(n, l);
    const double kd[3] = { 0.6, 0.5, 0.4 };
    /* No ambient: the light model's is 0 and light 0's is black. */
    for (int k = 0; k < 3; k++) {
        double spec = nl > 0 ? pow(fmax(dot3(n, h), 0.0), 40.0) * 0.9 : 0.0;
        double c = att * (fmax(nl, 0.0) * kd[k] + spec);
        out[k] = clampd(c, 0, 1);
    }
}

static void render_plane(adv_lighting_eval eval, adv_image* img, dmat4* proj)
{
    const float pos[] = { -1, -1, -2, 1, -1, -2, -1, 1, -2, 1, 1, -2 };
    const float nrm[] = { 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1 };
    adv_classic_state st;
    plane_state(&st, eval, proj);
    classic_render(&classic, &st,
                   &(adv_gl_mesh_desc){ .positions = pos,
                                        .normals = nrm,
                                        .vertex_count = 4,
                                        .primitive = ADV_PRIM_TRIANGLE_STRIP },
                   PLANE, PLANE, ADV_COLOR_RGBA8, img);
}

static void test_per_fragment_on_a_coarse_plane(void** state)
{
    (void)state;
    adv_image frag = { 0 }, vert = { 0 }, expected = { 0 };
    dmat4 proj;
    render_plane(ADV_LIGHTING_PER_FRAGMENT, &frag, &proj);
    render_plane(ADV_LIGHTING_PER_VERTEX, &vert, &proj);
    assert_int_equal(adv_image_init(&expected, PLANE, PLANE, 4, ADV_PIXEL_F32, NULL), ADV_OK);
    double peak = 0.0, vertex_miss = 0.0;
    for (int j = 0; j < PLANE; j++)
        for (int i = 0; i < PLANE; i++) {
            double want[3];
            plane_reference(&proj, i, j, want);
            for (int k = 0; k < 3; k++) {
                adv_image_set(&expected, (uint32_t)i, PLANE - 1u - (uint32_t)j, (uint32_t)k,
                              (float)want[k]);
                peak = want[k] > peak ? want[k] : peak;
                double dv = fabs(px(&vert, i, j, k) - want[k]);
                vertex_miss = dv > vertex_miss ? dv : vertex_miss;
            }
            /* alpha: the diffuse material's */
            adv_image_set(&expected, (uint32_t)i, PLANE - 1u - (uint32_t)j, 3, 1.0f);
        }
    adv_test_assert_images_close("classic-lighting-plane-per-fragment", &frag, &expected,
                                 2.0 / 255.0);
    assert_true(peak > 0.9);         /* the highlight is there */
    assert_true(vertex_miss > 0.25); /* and Gouraud shading misses it */
    adv_image_deinit(&frag);
    adv_image_deinit(&vert);
    adv_image_deinit(&expected);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "plane");
}

/* ---- separate specular with a texture: specular is added after modulation ------------------ */

static void test_separate_specular_after_texturing(void** state)
{
    (void)state;
    /* A 1x1 texture of (0.5, 0.25, 0.75, 1) modulating a lit white sphere. */
    const float texel[4] = { 0.5f, 0.25f, 0.75f, 1.0f };
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 1, 1, 0, GL_RGBA, GL_FLOAT, texel);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);

    ref_scene s = base_scene("textured");
    s.lights[0] = dark_light();
    set3(s.lights[0].position, 0.3, 0.4, 1.0);
    set3(s.lights[0].diffuse, 0.8, 0.8, 0.8);
    set3(s.lights[0].specular, 1.0, 1.0, 1.0);
    set3(s.front.diffuse, 1.0, 1.0, 1.0);
    set3(s.front.specular, 0.9, 0.9, 0.9);
    s.front.shininess = 12;
    dmat4 obj = object_view();
    grid_sphere* g = calloc(1, sizeof *g);
    assert_non_null(g);
    grid_sphere_build(g, &obj, false);
    for (int separate = 0; separate < 2; separate++)
        for (int eval = 0; eval < 2; eval++) {
            s.separate_specular = separate;
            adv_classic_state st;
            scene_state(&s, (adv_lighting_eval)eval, &st);
            st.texture_target = ADV_TEXTURE_2D;
            st.texture = tex;
            st.texenv = ADV_TEXENV_MODULATE;
            adv_gl_mesh_desc mesh = grid_sphere_mesh(g, false);
            adv_image img = { 0 };
            classic_render(&classic, &st, &mesh, GRID, GRID, ADV_COLOR_RGBA8, &img);
            /* Reference: diffuse D and specular S from the plain equation (S with
             * separate_specular, D without). */
            ref_scene diffuse_only = s, specular_only = s;
            diffuse_only.separate_specular = false;
            set3(diffuse_only.lights[0].specular, 0, 0, 0);
            set3(specular_only.lights[0].diffuse, 0, 0, 0);
            specular_only.separate_specular = false;
            double worst = 0.0;
            int compared = 0;
            for (int j = 0; j < GRID; j++)
                for (int i = 0; i < GRID; i++) {
                    if (g->index[i][j] < 0 || px(&img, i, j, 3) == 0.0)
                        continue;
                    double col[4] = { 1, 1, 1, 1 };
                    ref_result d =
                        ref_light_point(&diffuse_only, g->eye[i][j], g->normal[i][j], col, true);
                    ref_result sp =
                        ref_light_point(&specular_only, g->eye[i][j], g->normal[i][j], col, true);
                    if (d.ambiguous || sp.ambiguous)
                        continue;
                    compared++;
                    for (int k = 0; k < 3; k++) {
                        double want = separate ? clampd(d.rgba[k] * texel[k] + sp.rgba[k], 0, 1)
                                               : clampd(d.rgba[k] + sp.rgba[k], 0, 1) * texel[k];
                        double diff = fabs(px(&img, i, j, k) - want);
                        worst = diff > worst ? diff : worst;
                    }
                }
            assert_true(compared > 1000);
            if (worst > 2.0 / 255.0)
                fail_msg("separate specular %d, eval %d: off by %.4f", separate, eval, worst);
            adv_image_deinit(&img);
        }
    grid_sphere_free(g);
    free(g);
    glDeleteTextures(1, &tex);
    adv_test_assert_no_gl_errors(adv_test_ctx(), "separate specular");
}

/* ---- flat shading with lighting: the last vertex's lit colour ------------------------------ */

static void test_flat_lit_takes_last_vertex(void** state)
{
    (void)state;
    /* One triangle whose three normals differ; flat: all pixels the lit colour of vertex 2. */
    const float pos[] = { -0.9f, -0.9f, -2, 0.9f, -0.9f, -2, 0.0f, 0.9f, -2 };
    const double nrm_d[3][3] = { { -0.6, 0.0, 0.8 }, { 0.6, 0.0, 0.8 }, { 0.0, 0.28, 0.96 } };
    float nrm[9];
    for (int i = 0; i < 9; i++)
        nrm[i] = (float)nrm_d[i / 3][i % 3];
    ref_scene s = base_scene("flat");
    s.lights[0] = dark_light();
    set3(s.lights[0].position, 0.8, 0.1, 1.0);
    set3(s.lights[0].diffuse, 1.0, 1.0, 1.0);
    set3(s.front.diffuse, 0.9, 0.6, 0.3);
    for (int eval = 0; eval < 2; eval++) {
        adv_classic_state st;
        scene_state(&s, (adv_lighting_eval)eval, &st);
        glm_mat4_identity(st.modelview);
        glm_ortho(-1, 1, -1, 1, 1, 10, st.projection);
        st.flat = true;
        adv_image img = { 0 };
        classic_render(&classic, &st,
                       &(adv_gl_mesh_desc){ .positions = pos, .normals = nrm, .vertex_count = 3 },
                       32, 32, ADV_COLOR_RGBA8, &img);
        double p[3] = { 0.0, 0.9, -2.0 }, col[4] = { 1, 1, 1, 1 };
        ref_result want = ref_light_point(&s, p, nrm_d[2], col, true);
        int drawn = 0;
        for (int j = 0; j < 32; j++)
            for (int i = 0; i < 32; i++) {
                if (px(&img, i, j, 3) == 0.0)
                    continue;
                drawn++;
                for (int k = 0; k < 3; k++)
                    assert_true(fabs(px(&img, i, j, k) - want.rgba[k]) <= 2.0 / 255.0);
            }
        assert_true(drawn > 200);
        adv_image_deinit(&img);
    }
    adv_test_assert_no_gl_errors(adv_test_ctx(), "flat lit");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scenes_are_not_trivial),
        cmocka_unit_test(test_each_term_per_vertex),
        cmocka_unit_test(test_each_term_per_fragment),
        cmocka_unit_test(test_per_fragment_on_a_coarse_plane),
        cmocka_unit_test(test_separate_specular_after_texturing),
        cmocka_unit_test(test_flat_lit_takes_last_vertex),
    };
    return cmocka_run_group_tests(tests, classic_setup, classic_teardown);
}
