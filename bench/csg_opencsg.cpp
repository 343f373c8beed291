// bench/csg_opencsg.cpp -- OpenCSG as bench_csg's peer (interface and contract:
// bench/csg_opencsg.h). C++ because OpenCSG's API is; bench code only, never the library.
//
// GL comes from <GL/gl.h> with prototypes (libGL: GLVND's dispatch, which serves an EGL
// context as well as a GLX one), not from epoxy: the C side of the bench uses epoxy, and
// the two headers cannot meet in one file. GLEW has no headers installed (only its runtime,
// which libopencsg needs), so glewInit is declared here.
//
// Built with ADV_BENCH_NO_OPENCSG (OpenCSG or GLEW's runtime not found at configure time),
// no peer can be created, and the bench runs advgl alone (at the end of this file).
#include "csg_opencsg.h"

#ifndef ADV_BENCH_NO_OPENCSG
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <opencsg.h>

#include <algorithm>
#include <memory>
#include <new>
#include <string>
#include <vector>

extern "C" unsigned int glewInit(void);            // GLEW 2.2: GLenum, 0 = GLEW_OK
static const unsigned int GLEW_NO_GLX_DISPLAY = 4; // GLEW_ERROR_NO_GLX_DISPLAY

namespace {

// One primitive's mesh in GL: interleaved position + normal, fanned triangle indices.
struct gl_mesh {
    GLuint vbo = 0, ibo = 0;
    GLsizei index_count = 0;
    bool has_normals = false;
};

struct prim_info {
    gl_mesh mesh;
    uint32_t convexity = 1;
    float color[4] = { 0.8f, 0.8f, 0.8f, 1.0f };
    adv_box3 bounds = {};
};

// Draw m's triangles: positions always, normals when asked (OpenCSG's own passes want
// positions only). Client state and buffer bindings are restored: OpenCSG draws its
// screen quads from client-memory vertex arrays, which a bound GL_ARRAY_BUFFER would break.
void draw_mesh(const gl_mesh& m, bool normals)
{
    const GLsizei stride = 6 * sizeof(float);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, stride, nullptr);
    if (normals && m.has_normals) {
        glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
    } else {
        glDisableClientState(GL_NORMAL_ARRAY);
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ibo);
    glDrawElements(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glPopClientAttrib();
}

// A product term for OpenCSG: the primitive's mesh, intersected or subtracted.
class MeshPrimitive : public OpenCSG::Primitive {
  public:
    MeshPrimitive(const prim_info& info, uint32_t index, bool subtract)
        : OpenCSG::Primitive(subtract ? OpenCSG::Subtraction : OpenCSG::Intersection,
                             info.convexity),
          info_(info), index_(index)
    {}
    void render() override { draw_mesh(info_.mesh, false); }
    uint32_t index() const { return index_; }
    const prim_info& info() const { return info_; }

  private:
    const prim_info& info_;
    uint32_t index_;
};

// out = a * b, column-major 4x4.
void mat4_mul(float out[16], const float a[16], const float b[16])
{
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) {
            float s = 0.0f;
            for (int k = 0; k < 4; k++)
                s += a[k * 4 + r] * b[c * 4 + k];
            out[c * 4 + r] = s;
        }
}

// The world box b in normalized device coordinates under mvp, clamped to [-1, 1]^3; the
// whole cube when a corner is at or behind the eye plane (no finite projection).
void ndc_bounds(const float mvp[16], const adv_box3& b, float lo[3], float hi[3])
{
    for (int i = 0; i < 3; i++)
        lo[i] = 1.0f, hi[i] = -1.0f;
    for (int corner = 0; corner < 8; corner++) {
        const float p[3] = { corner & 1 ? b.max[0] : b.min[0], corner & 2 ? b.max[1] : b.min[1],
                             corner & 4 ? b.max[2] : b.min[2] };
        float clip[4];
        for (int r = 0; r < 4; r++)
            clip[r] = mvp[r] * p[0] + mvp[4 + r] * p[1] + mvp[8 + r] * p[2] + mvp[12 + r];
        if (clip[3] <= 1e-6f) {
            for (int i = 0; i < 3; i++)
                lo[i] = -1.0f, hi[i] = 1.0f;
            return;
        }
        for (int i = 0; i < 3; i++) {
            float v = std::min(1.0f, std::max(-1.0f, clip[i] / clip[3]));
            lo[i] = std::min(lo[i], v);
            hi[i] = std::max(hi[i], v);
        }
    }
}

const char* egl_error_name(EGLint e)
{
    switch (e) {
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error";
    }
}

} // namespace

struct ocsg_peer {
    EGLDisplay dpy = EGL_NO_DISPLAY;
    EGLContext ctx = EGL_NO_CONTEXT;
    bool owns_display = false; // the peer initialised dpy, so it terminates it
    int width = 0, height = 0;
    GLuint fbo = 0, color_rb = 0, depth_rb = 0;
    std::string version, renderer;
    std::vector<std::unique_ptr<prim_info>> prims;
    std::vector<std::unique_ptr<MeshPrimitive>> terms;      // every product's terms
    std::vector<std::vector<OpenCSG::Primitive*>> products; // views into terms
};

namespace {

// Mesa's surfaceless display, initialised; whether it was already (by advgl's context).
EGLDisplay open_display(bool* initialised_here)
{
    EGLDisplay dpy =
        eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (dpy == EGL_NO_DISPLAY) {
        adv_logf(ADV_LOG_ERROR, "OpenCSG peer: no Mesa surfaceless EGL display: %s",
                 egl_error_name(eglGetError()));
        return EGL_NO_DISPLAY;
    }
    // eglInitialize is not reference counted: note whether someone else holds it.
    *initialised_here = eglQueryString(dpy, EGL_VERSION) == nullptr;
    (void)eglGetError(); // the query's EGL_NOT_INITIALIZED
    EGLint major = 0, minor = 0;
    if (!eglInitialize(dpy, &major, &minor)) {
        adv_logf(ADV_LOG_ERROR, "OpenCSG peer: eglInitialize: %s", egl_error_name(eglGetError()));
        return EGL_NO_DISPLAY;
    }
    return dpy;
}

// A compatibility-profile context (OpenCSG needs the legacy state), current, surfaceless.
adv_result create_context(ocsg_peer* p)
{
    p->dpy = open_display(&p->owns_display);
    if (p->dpy == EGL_NO_DISPLAY)
        return ADV_ERR_NO_CONTEXT;
    const EGLint config_attribs[] = { EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE };
    EGLConfig config = nullptr;
    EGLint n = 0;
    if (!eglBindAPI(EGL_OPENGL_API) || !eglChooseConfig(p->dpy, config_attribs, &config, 1, &n)) {
        adv_logf(ADV_LOG_ERROR, "OpenCSG peer: no EGL config for OpenGL: %s",
                 egl_error_name(eglGetError()));
        return ADV_ERR_NO_CONTEXT;
    }
    const EGLint attribs[] = { EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE };
    p->ctx = eglCreateContext(p->dpy, n > 0 ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
    if (p->ctx == EGL_NO_CONTEXT) {
        adv_logf(ADV_LOG_ERROR, "OpenCSG peer: no compatibility-profile context: %s",
                 egl_error_name(eglGetError()));
        return ADV_ERR_NO_CONTEXT;
    }
    if (!eglMakeCurrent(p->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, p->ctx)) {
        adv_logf(ADV_LOG_ERROR, "OpenCSG peer: eglMakeCurrent: %s", egl_error_name(eglGetError()));
        return ADV_ERR_NO_CONTEXT;
    }
    p->version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    p->renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return ADV_OK;
}

// GLEW's function pointers and extension flags, which OpenCSG reads. glewInit loads GL, then
// fails at GLX (no X display) with everything OpenCSG needs already loaded.
adv_result init_glew()
{
    unsigned int r = glewInit();
    if (r != 0 && r != GLEW_NO_GLX_DISPLAY) {
        adv_logf(ADV_LOG_ERROR, "OpenCSG peer: glewInit failed (GLEW error %u)", r);
        return ADV_ERR_UNSUPPORTED;
    }
    return ADV_OK;
}

adv_result create_fbo(ocsg_peer* p)
{
    glGenFramebuffers(1, &p->fbo);
    glGenRenderbuffers(1, &p->color_rb);
    glGenRenderbuffers(1, &p->depth_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, p->color_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, p->width, p->height);
    glBindRenderbuffer(GL_RENDERBUFFER, p->depth_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, p->width, p->height);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, p->fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, p->color_rb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              p->depth_rb);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        adv_logf(ADV_LOG_ERROR, "OpenCSG peer: %dx%d FBO incomplete (0x%04x)", p->width, p->height,
                 (unsigned)status);
        return ADV_ERR_GL;
    }
    return ADV_OK;
}

void delete_mesh(gl_mesh& m)
{
    glDeleteBuffers(1, &m.vbo);
    glDeleteBuffers(1, &m.ibo);
    m = gl_mesh();
}

void clear_primitives(ocsg_peer* p)
{
    p->products.clear();
    p->terms.clear();
    for (auto& prim : p->prims)
        delete_mesh(prim->mesh);
    p->prims.clear();
}

// m's faces fanned into triangles, with interleaved position + normal vertices.
adv_result upload_mesh(const adv_mesh* m, size_t index, gl_mesh& out)
{
    std::vector<float> vertices(6 * m->vertex_count, 0.0f);
    for (size_t v = 0; v < m->vertex_count; v++)
        for (int k = 0; k < 3; k++) {
            vertices[6 * v + k] = m->positions[3 * v + k];
            vertices[6 * v + 3 + k] = m->normals ? m->normals[3 * v + k] : 0.0f;
        }
    std::vector<uint32_t> indices;
    for (size_t f = 0; f < m->face_count; f++) {
        const uint32_t first = m->face_offsets[f], end = m->face_offsets[f + 1];
        for (uint32_t i = first + 2; i < end; i++) {
            indices.push_back(m->indices[first]);
            indices.push_back(m->indices[i - 1]);
            indices.push_back(m->indices[i]);
        }
    }
    if (indices.empty()) {
        adv_logf(ADV_LOG_ERROR, "OpenCSG peer: primitive %zu: mesh has no polygons", index);
        return ADV_ERR_INVALID_ARGUMENT;
    }
    glGenBuffers(1, &out.vbo);
    glGenBuffers(1, &out.ibo);
    glBindBuffer(GL_ARRAY_BUFFER, out.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                 vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, out.ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    out.index_count = static_cast<GLsizei>(indices.size());
    out.has_normals = m->normals != nullptr;
    return ADV_OK;
}

adv_result check_gl(const char* where)
{
    adv_result r = ADV_OK;
    for (GLenum e; (e = glGetError()) != GL_NO_ERROR; r = ADV_ERR_GL)
        adv_logf(ADV_LOG_ERROR, "OpenCSG peer: %s: GL error 0x%04x", where, (unsigned)e);
    return r;
}

// Fixed-function state for the colour pass: light 0 (set while GL_MODELVIEW is the view,
// so its position is world space) or flat colours for ids.
void setup_shading(const ocsg_frame_desc* d)
{
    glShadeModel(d->shading == OCSG_SHADE_IDS ? GL_FLAT : GL_SMOOTH);
    glDisable(GL_DITHER);
    if (d->shading == OCSG_SHADE_IDS) {
        glDisable(GL_LIGHTING);
        return;
    }
    const float white[4] = { 0.8f, 0.8f, 0.8f, 1.0f }, ambient[4] = { 0.25f, 0.25f, 0.25f, 1.0f };
    glLightfv(GL_LIGHT0, GL_POSITION, d->light);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE); // subtracted terms show their back faces
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
}

// The colour pass of one product after OpenCSG::render: its terms where they lie exactly
// on the depth OpenCSG left, intersected terms by their front faces, subtracted by their back.
void shade_product(const std::vector<OpenCSG::Primitive*>& product, ocsg_shading shading)
{
    glDepthFunc(GL_EQUAL);
    glEnable(GL_CULL_FACE);
    for (OpenCSG::Primitive* prim : product) {
        const MeshPrimitive* mp = static_cast<const MeshPrimitive*>(prim);
        glCullFace(mp->getOperation() == OpenCSG::Subtraction ? GL_FRONT : GL_BACK);
        if (shading == OCSG_SHADE_IDS) {
            const uint32_t id = mp->index() + 1;
            glColor4ub(id & 0xff, (id >> 8) & 0xff, (id >> 16) & 0xff, 0xff);
        } else {
            glColor4fv(mp->info().color);
        }
        draw_mesh(mp->info().mesh, shading == OCSG_SHADE_LIT);
    }
    glDisable(GL_CULL_FACE);
    glDepthFunc(GL_LESS);
}

void set_ndc_bounds(ocsg_peer* p, const ocsg_frame_desc* d)
{
    float mvp[16];
    mat4_mul(mvp, d->proj, d->view);
    for (auto& term : p->terms) {
        float lo[3], hi[3];
        ndc_bounds(mvp, term->info().bounds, lo, hi);
        term->setBoundingBox(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
    }
}

adv_result read_pixels(ocsg_peer* p, GLenum format, GLenum type, uint32_t channels,
                       adv_pixel_type pixel_type, adv_image* out)
{
    adv_result r = adv_image_init(out, static_cast<uint32_t>(p->width),
                                  static_cast<uint32_t>(p->height), channels, pixel_type, nullptr);
    if (r != ADV_OK)
        return r;
    glBindFramebuffer(GL_FRAMEBUFFER, p->fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, p->width, p->height, format, type, out->pixels);
    adv_image_flip_rows(out);
    r = check_gl("glReadPixels");
    if (r != ADV_OK)
        adv_image_deinit(out);
    return r;
}

} // namespace

extern "C" {

adv_result ocsg_peer_create(int width, int height, ocsg_peer** out)
{
    ADV_ASSERT(out && width > 0 && height > 0);
    *out = nullptr;
    ocsg_peer* p = new (std::nothrow) ocsg_peer;
    if (!p)
        return ADV_ERR_OUT_OF_MEMORY;
    p->width = width;
    p->height = height;
    adv_result r = create_context(p);
    if (r == ADV_OK)
        r = init_glew();
    if (r == ADV_OK)
        r = create_fbo(p);
    if (r != ADV_OK) {
        ocsg_peer_destroy(p);
        return r;
    }
    OpenCSG::setOption(OpenCSG::OffscreenSetting, OpenCSG::FrameBufferObject);
    *out = p;
    return ADV_OK;
}

void ocsg_peer_destroy(ocsg_peer* p)
{
    if (!p)
        return;
    if (p->ctx != EGL_NO_CONTEXT &&
        eglMakeCurrent(p->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, p->ctx)) {
        clear_primitives(p);
        OpenCSG::freeResources();
        glDeleteFramebuffers(1, &p->fbo);
        glDeleteRenderbuffers(1, &p->color_rb);
        glDeleteRenderbuffers(1, &p->depth_rb);
        eglMakeCurrent(p->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(p->dpy, p->ctx);
    }
    if (p->dpy != EGL_NO_DISPLAY && p->owns_display)
        eglTerminate(p->dpy);
    delete p;
}

void ocsg_peer_make_current(ocsg_peer* p)
{
    ADV_ASSERT(p);
    if (!eglMakeCurrent(p->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, p->ctx))
        adv_logf(ADV_LOG_ERROR, "OpenCSG peer: eglMakeCurrent: %s", egl_error_name(eglGetError()));
}

const char* ocsg_peer_gl_string(const ocsg_peer* p, int which)
{
    ADV_ASSERT(p);
    return which == 0 ? p->version.c_str() : p->renderer.c_str();
}

adv_result ocsg_peer_set_primitives(ocsg_peer* p, const ocsg_primitive* prims, size_t count)
{
    ADV_ASSERT(p && (prims || count == 0));
    clear_primitives(p);
    try {
        for (size_t i = 0; i < count; i++) {
            std::unique_ptr<prim_info> info(new prim_info);
            info->convexity = std::max<uint32_t>(1, prims[i].convexity);
            std::copy(prims[i].color, prims[i].color + 4, info->color);
            info->bounds = prims[i].bounds;
            adv_result r = upload_mesh(prims[i].mesh, i, info->mesh);
            p->prims.push_back(std::move(info));
            if (r != ADV_OK) {
                clear_primitives(p);
                return r;
            }
        }
    } catch (const std::bad_alloc&) {
        clear_primitives(p);
        return ADV_ERR_OUT_OF_MEMORY;
    }
    return check_gl("uploading primitives");
}

adv_result ocsg_peer_set_products(ocsg_peer* p, const adv_csg_sop* sop)
{
    ADV_ASSERT(p && sop);
    p->products.clear();
    p->terms.clear();
    try {
        for (size_t k = 0; k < sop->product_count; k++) {
            std::vector<OpenCSG::Primitive*> product;
            const adv_csg_product& prod = sop->products[k];
            for (size_t t = prod.first; t < prod.first + prod.count; t++) {
                const adv_csg_term& term = sop->terms[t];
                if (term.primitive >= p->prims.size()) {
                    adv_logf(ADV_LOG_ERROR, "OpenCSG peer: product %zu names primitive %u of %zu",
                             k, (unsigned)term.primitive, p->prims.size());
                    p->products.clear();
                    p->terms.clear();
                    return ADV_ERR_INVALID_ARGUMENT;
                }
                p->terms.emplace_back(
                    new MeshPrimitive(*p->prims[term.primitive], term.primitive, term.complement));
                product.push_back(p->terms.back().get());
            }
            p->products.push_back(std::move(product));
        }
    } catch (const std::bad_alloc&) {
        p->products.clear();
        p->terms.clear();
        return ADV_ERR_OUT_OF_MEMORY;
    }
    return ADV_OK;
}

adv_result ocsg_peer_render(ocsg_peer* p, const ocsg_frame_desc* d)
{
    ADV_ASSERT(p && d);
    glBindFramebuffer(GL_FRAMEBUFFER, p->fbo);
    glViewport(0, 0, p->width, p->height);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(d->proj);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(d->view);
    setup_shading(d);
    if (d->shading == OCSG_SHADE_IDS)
        glClearColor(0.0f, 0.0f, 0.0f, 0.0f); // id 0: nothing
    else
        glClearColor(d->background[0], d->background[1], d->background[2], d->background[3]);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    // OpenCSG's contract says it ignores the depth test, but its merge into this buffer
    // only writes depth with the test on (found here: with it off, every frame after the
    // first comes out empty or unsubtracted). OpenSCAD keeps it on.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    set_ndc_bounds(p, d);
    OpenCSG::setOption(OpenCSG::AlgorithmSetting, d->algorithm);
    OpenCSG::setOption(OpenCSG::DepthComplexitySetting, d->depth_complexity);
    try {
        for (const auto& product : p->products) {
            OpenCSG::render(product);
            shade_product(product, d->shading);
        }
    } catch (const std::bad_alloc&) {
        return ADV_ERR_OUT_OF_MEMORY;
    }
    glFinish();
    return check_gl("render");
}

adv_result ocsg_peer_read_color(ocsg_peer* p, adv_image* out)
{
    ADV_ASSERT(p && out);
    return read_pixels(p, GL_RGBA, GL_UNSIGNED_BYTE, 4, ADV_PIXEL_U8, out);
}

adv_result ocsg_peer_read_depth(ocsg_peer* p, adv_image* out)
{
    ADV_ASSERT(p && out);
    return read_pixels(p, GL_DEPTH_COMPONENT, GL_FLOAT, 1, ADV_PIXEL_F32, out);
}

adv_result ocsg_peer_read_ids(ocsg_peer* p, adv_image* out)
{
    ADV_ASSERT(p && out);
    adv_image rgba;
    adv_result r = ocsg_peer_read_color(p, &rgba);
    if (r != ADV_OK)
        return r;
    r = adv_image_init(out, rgba.width, rgba.height, 1, ADV_PIXEL_F32, nullptr);
    for (uint32_t y = 0; r == ADV_OK && y < rgba.height; y++) {
        const uint8_t* src = adv_image_row_u8(&rgba, y);
        float* dst = adv_image_row_f32(out, y);
        for (uint32_t x = 0; x < rgba.width; x++) {
            const uint8_t* px = src + 4 * x;
            const uint32_t id = px[0] | (uint32_t)px[1] << 8 | (uint32_t)px[2] << 16;
            dst[x] = static_cast<float>(id) / 65535.0f;
        }
    }
    adv_image_deinit(&rgba);
    return r;
}

} // extern "C"

#else // ADV_BENCH_NO_OPENCSG

// Without a peer none of the other entry points can be reached.
#define NO_PEER ADV_ASSERT(!"bench_csg was built without OpenCSG")
extern "C" {
adv_result ocsg_peer_create(int, int, ocsg_peer** out)
{
    *out = nullptr;
    adv_logf(ADV_LOG_ERROR, "OpenCSG peer: bench_csg was built without OpenCSG "
                            "(libopencsg-dev or libglew2.2 not found by CMake)");
    return ADV_ERR_UNSUPPORTED;
}
void ocsg_peer_destroy(ocsg_peer*) {}
void ocsg_peer_make_current(ocsg_peer*) { NO_PEER; }
const char* ocsg_peer_gl_string(const ocsg_peer*, int)
{
    NO_PEER;
    return "";
}
adv_result ocsg_peer_set_primitives(ocsg_peer*, const ocsg_primitive*, size_t)
{
    NO_PEER;
    return ADV_ERR_UNSUPPORTED;
}
adv_result ocsg_peer_set_products(ocsg_peer*, const adv_csg_sop*)
{
    NO_PEER;
    return ADV_ERR_UNSUPPORTED;
}
adv_result ocsg_peer_render(ocsg_peer*, const ocsg_frame_desc*)
{
    NO_PEER;
    return ADV_ERR_UNSUPPORTED;
}
adv_result ocsg_peer_read_ids(ocsg_peer*, adv_image*)
{
    NO_PEER;
    return ADV_ERR_UNSUPPORTED;
}
adv_result ocsg_peer_read_depth(ocsg_peer*, adv_image*)
{
    NO_PEER;
    return ADV_ERR_UNSUPPORTED;
}
adv_result ocsg_peer_read_color(ocsg_peer*, adv_image*)
{
    NO_PEER;
    return ADV_ERR_UNSUPPORTED;
}
} // extern "C"

#endif // ADV_BENCH_NO_OPENCSG

// Both builds.
extern "C" {

const char* ocsg_algorithm_name(ocsg_algorithm a)
{
    static const char* const names[] = { "Automatic", "Goldfeather", "SCS" };
    return a >= 0 && a < OCSG_ALGORITHM_COUNT ? names[a] : "?";
}

const char* ocsg_depth_complexity_name(ocsg_depth_complexity d)
{
    static const char* const names[] = { "NoDCS", "OQ", "DCS" };
    return d >= 0 && d < OCSG_DEPTH_COMPLEXITY_COUNT ? names[d] : "?";
}

} // extern "C"
