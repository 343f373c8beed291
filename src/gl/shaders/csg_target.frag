#version 330 core
// Stencil CSG: a target surface into the output where its classification in the scratch
// buffer kept it, with its primitive id. Survival is read from the scratch buffer either as
// depth (< 1: the discard passes left it) or, with STENCIL_SURVIVAL (GL 4.3 stencil
// texturing), straight from the stencil: the "drawn" bit and the round's parity bits, which
// saves the discard pass. Sequenced convex subtraction into a multisampled output (ID_EQUAL)
// keeps a term's surface where the product is (depth < 1) and that term made its depth, as the
// id its depth passes kept says: a test per pixel, like Goldfeather's, so that the samples of
// the winning surface keep their coverage (a comparison of depths would fail where a facet
// extrapolates its depth to a pixel centre it does not cover).
in vec4 v_color;

#ifdef STENCIL_SURVIVAL
uniform usampler2D u_scratch; // the scratch stencil
uniform uint u_mask;          // drawn bit | parity bits in use
uniform uint u_want;          // drawn bit | bits that must be 1 (intersected primitives)
#else
uniform sampler2D u_scratch;  // the classified depth of this target layer (ID_EQUAL: the
                              // product's depth by sequenced convex subtraction)
#endif
#ifdef ID_EQUAL
uniform usampler2D u_ids;     // the id of the surface that made it
#endif
uniform bool u_check;         // false: a target without trimming primitives, always kept
uniform vec2 u_size;          // the buffers' size in pixels
uniform vec2 u_origin;        // the output viewport's lower-left corner
uniform uint u_id;            // 1-based primitive index

layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_id;

bool survived()
{
    vec2 uv = (gl_FragCoord.xy - u_origin) / u_size;
#ifdef STENCIL_SURVIVAL
    return (texture(u_scratch, uv).r & u_mask) == u_want;
#else
    float d = texture(u_scratch, uv).r;
#ifdef ID_EQUAL
    return d < 1.0 && texture(u_ids, uv).r == u_id;
#else
    return d < 1.0;
#endif
#endif
}

void main()
{
    if (u_check && !survived())
        discard;
    o_color = v_color;
    o_id = u_id;
}
