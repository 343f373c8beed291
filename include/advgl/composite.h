/*
 * advgl/composite.h -- compositing two images (course section 6.1, "Compositing"), the blend
 * equations beyond plain alpha blending (6.2, "Advanced Blending") and transitions between
 * two images (6.5, "Blend Transitions"): the CPU half, which is also the reference the GL half
 * (advgl/composite_gl.h) is tested against.
 *
 * Layer: advgl_image (core, libm; no GL).
 *
 * ---- Porter-Duff operators (6.1) ---------------------------------------------------------
 * A is the source (what is drawn), B the destination (what is there). With premultiplied
 * colours (each colour channel already multiplied by its pixel's alpha), every operator is one
 * sum per channel, alpha included:
 *
 *     R = Fa * A + Fb * B
 *
 * with the two factors below, each 0, 1, an alpha or one minus an alpha. These are exactly GL
 * blend factors (GL_ZERO, GL_ONE, GL_DST_ALPHA, ...), which is how the GL half runs them with
 * one glBlendFunc; adv_composite_op_factors gives the table and adv_composite_factor_name the
 * GL names, so a program can print it (`advgl composite --list-ops`).
 *
 *     op         Fa        Fb          what shows
 *     over       1         1 - aA      A on top of B (the default)
 *     clear      0         0           nothing
 *     src        1         0           A only
 *     dst        0         1           B only
 *     dst-over   1 - aB    1           B on top of A
 *     in         aB        0           A where B is
 *     dst-in     0         aA          B where A is
 *     out        1 - aB    0           A where B is not
 *     dst-out    0         1 - aA      B where A is not
 *     atop       aB        1 - aA      A on B, only where B is
 *     dst-atop   1 - aB    aA          B on A, only where A is
 *     xor        1 - aB    1 - aA      each where the other is not
 *     plus       1         1           the sum, clamped to 1 (not Porter-Duff's; pixman's ADD)
 *
 * Straight alpha (colours not multiplied by alpha, as PNG files store them). The operators are
 * defined on premultiplied values; on straight ones they mean: premultiply both, apply the
 * operator, divide the colour by the resulting alpha (0 where that alpha is 0). The CPU path
 * does exactly that (ADV_COMPOSITE_STRAIGHT). Note what GL blending cannot do: with straight
 * colours in the framebuffer, R = Fa * aA * cA + Fb * aB * cB and then a division by aR, and
 * no glBlendFunc factor is "aB * cB / aR". Only src, dst and clear (and over onto an opaque
 * destination, with alpha factors of its own) come out right in one blend; the GL half therefore premultiplies in a shader,
 * blends, and divides in a last pass (advgl/composite_gl.h), and never blends straight
 * colours with the premultiplied factors.
 *
 * Accuracy, 8-bit (U8): each product Fa * A and Fb * B is rounded to the nearest 1/255 and
 * the two are added with saturation (pixman's arithmetic), so a result differs from the exact
 * formula by at most 1/255. Float (F32) images are computed in float, unclamped (colours may
 * exceed 1) except plus, which clamps to 1 as everywhere.
 *
 * ---- blend equations (6.2) --------------------------------------------------------------
 * GL's blend stage computes, per channel, f(S * Fs, D * Fd) with S the incoming colour and D
 * the stored one. adv_blend_mode names the useful settings; each is a fixed equation and
 * factors (adv_blend_mode_formula says which), plus the constant colour C where it is used:
 *     alpha             S * aS + D * (1 - aS)       glBlendFunc(SRC_ALPHA, ONE_MINUS_SRC_ALPHA)
 *     add               S + D                       ONE, ONE
 *     multiply          S * D                       DST_COLOR, ZERO
 *     screen            S + D - S * D               ONE, ONE_MINUS_SRC_COLOR
 *     min               min(S, D)                   glBlendEquation(GL_MIN) (factors ignored)
 *     max               max(S, D)                   GL_MAX
 *     subtract          S - D                       GL_FUNC_SUBTRACT, ONE, ONE
 *     reverse-subtract  D - S                       GL_FUNC_REVERSE_SUBTRACT, ONE, ONE
 *     constant-color    S * C + D * (1 - C)         CONSTANT_COLOR, ONE_MINUS_CONSTANT_COLOR
 *     constant-alpha    S * aC + D * (1 - aC)       CONSTANT_ALPHA, ONE_MINUS_CONSTANT_ALPHA
 *     xor, and, or      S ^ D, S & D, S | D         glLogicOp on the stored bits (8-bit only)
 * Results are clamped to [0, 1] for U8 images (as a fixed-point framebuffer clamps), not for
 * F32. Every channel, alpha included, goes through the same equation.
 *
 * ---- transitions (6.5) ------------------------------------------------------------------
 * A transition from image A to image B is a picture for each t in [0, 1]: all A at t = 0 and
 * exactly B at t = 1 (bit for bit, in both halves). Every channel, alpha included, is mixed
 * as stored: for images with transparency give premultiplied values, for which mixing is the
 * physically right blend (the command premultiplies).
 *     dissolve  the cross-fade (1 - t) A + t B, the course's blend with a constant alpha t;
 *     wipe      B behind an edge that sweeps across the image in the direction `angle`
 *               (degrees from +x towards +y, image coordinates: 0 left to right, 90 top to
 *               bottom), with an optional soft edge `softness` (a fraction of the sweep);
 *     fade      through a colour: A fades to `color` over the first half, which fades to B
 *               over the second (t = 0.5 is the colour alone);
 *     stencil   a pattern dissolve: each pixel switches from A to B when t reaches its
 *               threshold, the thresholds being advgl/dissolve.h's (random dots, noise, an
 *               iris, a rank-equalised wipe), as advgl/dissolve_gl.h draws with the stencil.
 * The wipe's edge: a pixel centre's position along the direction, as a fraction s in (0, 1)
 * of the image's extent that way (measured between the extreme corners); the pixel's weight
 * of B is clamp((t * (1 + softness) - s) / softness, 0, 1), or (s <= t) for a hard edge.
 * Dissolve, wipe and stencil are monotone in t: a pixel's weight of B never decreases.
 *
 * Sources: T. Porter and T. Duff, "Compositing Digital Images", SIGGRAPH 1984; the course
 * notes, sections 6.1, 6.2, 6.5 and 14.1; the OpenGL 3.3 specification, 4.1.8 (Blending).
 */
#ifndef ADVGL_COMPOSITE_H
#define ADVGL_COMPOSITE_H

#include <advgl/dissolve.h>
#include <advgl/image.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum adv_composite_op {
    ADV_COMPOSITE_OVER = 0, /* default */
    ADV_COMPOSITE_CLEAR,
    ADV_COMPOSITE_SRC,
    ADV_COMPOSITE_DST,
    ADV_COMPOSITE_DST_OVER,
    ADV_COMPOSITE_IN,
    ADV_COMPOSITE_DST_IN,
    ADV_COMPOSITE_OUT,
    ADV_COMPOSITE_DST_OUT,
    ADV_COMPOSITE_ATOP,
    ADV_COMPOSITE_DST_ATOP,
    ADV_COMPOSITE_XOR,
    ADV_COMPOSITE_PLUS,
    ADV_COMPOSITE_OP_COUNT
} adv_composite_op;

/* The factor of a Porter-Duff operator: what A or B is multiplied by. */
typedef enum adv_composite_factor {
    ADV_FACTOR_ZERO = 0,
    ADV_FACTOR_ONE,
    ADV_FACTOR_SRC_ALPHA,           /* aA */
    ADV_FACTOR_ONE_MINUS_SRC_ALPHA, /* 1 - aA */
    ADV_FACTOR_DST_ALPHA,           /* aB */
    ADV_FACTOR_ONE_MINUS_DST_ALPHA  /* 1 - aB */
} adv_composite_factor;

/* "over", "clear", "src", "dst", "dst-over", "in", "dst-in", "out", "dst-out", "atop",
 * "dst-atop", "xor", "plus"; "?" out of range. */
const char* adv_composite_op_name(adv_composite_op op);
/* The op of that name (exact, as above; "dst_over" with underscores too). false: none. */
bool adv_composite_op_parse(adv_composite_op* op, const char* name);
/* Fa and Fb of op (the table above). op in range (ADV_ASSERT). */
void adv_composite_op_factors(adv_composite_op op, adv_composite_factor* fa,
                              adv_composite_factor* fb);
/* The GL blend factor of the same meaning: "GL_ZERO", "GL_ONE", "GL_SRC_ALPHA",
 * "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA", "GL_ONE_MINUS_DST_ALPHA"; "?" out of range. */
const char* adv_composite_factor_name(adv_composite_factor f);
/* The factor's value for alphas aA and aB. */
static inline float adv_composite_factor_value(adv_composite_factor f, float a_alpha,
                                               float b_alpha)
{
    switch (f) {
    case ADV_FACTOR_ONE: return 1.0f;
    case ADV_FACTOR_SRC_ALPHA: return a_alpha;
    case ADV_FACTOR_ONE_MINUS_SRC_ALPHA: return 1.0f - a_alpha;
    case ADV_FACTOR_DST_ALPHA: return b_alpha;
    case ADV_FACTOR_ONE_MINUS_DST_ALPHA: return 1.0f - b_alpha;
    default: return 0.0f;
    }
}

typedef enum adv_composite_alpha {
    ADV_COMPOSITE_PREMULTIPLIED = 0, /* default: colours are multiplied by alpha */
    ADV_COMPOSITE_STRAIGHT           /* colours are not (PNG files); see above */
} adv_composite_alpha;

typedef struct adv_composite_desc {
    adv_composite_op op;       /* default ADV_COMPOSITE_OVER */
    adv_composite_alpha alpha; /* default ADV_COMPOSITE_PREMULTIPLIED */
    const char* src_name;      /* names for messages (file paths, say); NULL: "source" */
    const char* dst_name;      /* NULL: "destination" */
} adv_composite_desc;

/*
 * dst = src OP dst, in place: dst is B, src is A. Both RGBA (4 channels) of one pixel type
 * (U8 or F32) and one size: ADV_ERR_INVALID_ARGUMENT otherwise, logged naming both images and
 * their sizes ("a.png is 64x48 but b.png is 64x64") or the one of a wrong shape, and dst left
 * as it was; likewise for an op out of range. desc may be NULL (premultiplied over).
 * Premultiplied U8 is the fast path (integer arithmetic on four channels at once).
 */
adv_result adv_composite_images(adv_image* dst, const adv_image* src,
                                const adv_composite_desc* desc);

/* One pixel in double precision, straight or premultiplied (alpha as desc.alpha): out =
 * a OP b, RGBA. The formula of the table, with no rounding. out may alias a or b. */
void adv_composite_pixel(double out[4], const double a[4], const double b[4], adv_composite_op op,
                         adv_composite_alpha alpha);

/* In place: colour channels multiplied by alpha (U8: rounded to the nearest step), or divided
 * by it (0 where alpha is 0; U8: rounded and clamped to 255). adv_image_premultiply: RGBA or
 * grey + alpha images; adv_image_unpremultiply: RGBA (ADV_ASSERT).
 * Premultiplying an 8-bit image loses colour precision where alpha is small: convert to F32
 * first (adv_image_convert) when the result is to be made straight again. */
void adv_image_premultiply(adv_image* img);
void adv_image_unpremultiply(adv_image* img);

/* ---- blend equations (6.2) ------------------------------------------------------------- */

typedef enum adv_blend_mode {
    ADV_BLEND_ALPHA = 0, /* default */
    ADV_BLEND_ADD,
    ADV_BLEND_MULTIPLY,
    ADV_BLEND_SCREEN,
    ADV_BLEND_MIN,
    ADV_BLEND_MAX,
    ADV_BLEND_SUBTRACT,
    ADV_BLEND_REVERSE_SUBTRACT,
    ADV_BLEND_CONSTANT_COLOR,
    ADV_BLEND_CONSTANT_ALPHA,
    ADV_BLEND_LOGIC_XOR,
    ADV_BLEND_LOGIC_AND,
    ADV_BLEND_LOGIC_OR,
    ADV_BLEND_MODE_COUNT
} adv_blend_mode;

/* "alpha", "add", "multiply", "screen", "min", "max", "subtract", "reverse-subtract",
 * "constant-color", "constant-alpha", "xor", "and", "or"; "?" out of range. */
const char* adv_blend_mode_name(adv_blend_mode m);
bool adv_blend_mode_parse(adv_blend_mode* m, const char* name);
/* The mode's equation in words, as in the table above ("S * aS + D * (1 - aS)"). */
const char* adv_blend_mode_formula(adv_blend_mode m);
/* True for the logic-op modes (8-bit only). */
bool adv_blend_mode_is_logic(adv_blend_mode m);

/* One channel-set: out = S blended onto D (RGBA, values in [0, 1] for 8-bit, as floats),
 * constant the blend colour C. Unclamped; logic modes work on round(v * 255). */
void adv_blend_pixel(float out[4], const float s[4], const float d[4], adv_blend_mode m,
                     const float constant[4]);

typedef struct adv_blend_desc {
    adv_blend_mode mode; /* default ADV_BLEND_ALPHA */
    float constant[4];   /* C, the blend colour of CONSTANT_COLOR / CONSTANT_ALPHA; default
                            0 0 0 0 */
} adv_blend_desc;

/* dst = src blended onto dst, in place; shapes as adv_composite_images (RGBA, one type, one
 * size; ADV_ERR_INVALID_ARGUMENT, logged). U8 results are clamped to [0, 1] and rounded;
 * logic modes on an F32 image are ADV_ERR_INVALID_ARGUMENT. desc may be NULL. */
adv_result adv_blend_images(adv_image* dst, const adv_image* src, const adv_blend_desc* desc);

/* ---- transitions (6.5) ----------------------------------------------------------------- */

typedef enum adv_transition_kind {
    ADV_TRANSITION_DISSOLVE = 0, /* default: the cross-fade */
    ADV_TRANSITION_WIPE,
    ADV_TRANSITION_FADE,
    ADV_TRANSITION_STENCIL,
    ADV_TRANSITION_KIND_COUNT
} adv_transition_kind;

/* "dissolve", "wipe", "fade", "stencil"; "?" out of range. */
const char* adv_transition_name(adv_transition_kind k);
bool adv_transition_parse(adv_transition_kind* k, const char* name);

typedef struct adv_transition_desc {
    adv_transition_kind kind; /* default ADV_TRANSITION_DISSOLVE */
    float angle;              /* WIPE: degrees from +x towards +y (down); default 0: left to
                                 right */
    float softness;           /* WIPE: width of the soft edge, a fraction of the sweep, 0..1;
                                 default 0: a hard edge */
    float color[4];           /* FADE: the colour passed through, RGBA; default 0 0 0 0 -- for
                                 a fade through opaque black give 0 0 0 1 */
    adv_dissolve_desc stencil; /* STENCIL: the pattern (advgl/dissolve.h); default random */
    const char* a_name;       /* names for messages; NULL: "A" */
    const char* b_name;       /* NULL: "B" */
} adv_transition_desc;

/* t and desc checked as adv_transition_images checks them (desc may be NULL):
 * ADV_ERR_INVALID_ARGUMENT, logged by `who` naming t or the field. */
adv_result adv_transition_check(const char* who, float t, const adv_transition_desc* desc);

/* The wipe's edge as a line: a pixel centre (x, y) (image coordinates, rows down, x + 0.5 for
 * column x) lies at s = line[0] * x + line[1] * y + line[2], in (0, 1) over the image. */
void adv_transition_wipe_line(float line[3], float angle, uint32_t width, uint32_t height);

/* B's weight at pixel (x, y) of a width x height image at time t, for DISSOLVE and WIPE
 * (the formulas above; the GL half uses the same line and formula). */
float adv_transition_weight(const adv_transition_desc* desc, uint32_t x, uint32_t y,
                            uint32_t width, uint32_t height, float t);

/*
 * dst (initialised here: the size, channels and type of a) = the transition from a to b at
 * t. a and b: one size, channel count and pixel type (ADV_ERR_INVALID_ARGUMENT otherwise,
 * logged naming both and their sizes); t in [0, 1] (ADV_ERR_INVALID_ARGUMENT, logged,
 * otherwise: a NaN too); a kind out of range, a non-finite angle, softness outside [0, 1]:
 * ADV_ERR_INVALID_ARGUMENT naming the field; the stencil pattern's errors
 * (adv_dissolve_thresholds). U8 results are rounded; at t = 0 dst equals a and at t = 1 b,
 * bit for bit. On failure dst is zeroed. desc may be NULL (dissolve).
 */
adv_result adv_transition_images(adv_image* dst, const adv_image* a, const adv_image* b, float t,
                                 const adv_transition_desc* desc);

#ifdef __cplusplus
}
#endif
#endif /* ADVGL_COMPOSITE_H */
