#version 330 core
// Sequenced convex subtraction's output: one pass over the product's rectangle writes the
// surface its depth passes left in the scratch buffer -- colour, id and depth -- into the
// output where the product is (depth < 1) and nearer than what the output holds, instead of
// drawing every term again with a depth comparison per fragment.
uniform sampler2D u_scratch; // the product's window depth (1: not there)
uniform sampler2D u_surface; // its lit colour (csg_scs_surface.frag)
uniform usampler2D u_ids;    // its primitive ids, when u_with_ids
uniform bool u_with_ids;
uniform vec2 u_origin;       // the output viewport's lower-left corner

layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_id;

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy - u_origin);
    float d = texelFetch(u_scratch, p, 0).r;
    if (d >= 1.0)
        discard;
    o_color = texelFetch(u_surface, p, 0);
    o_id = u_with_ids ? texelFetch(u_ids, p, 0).r : 0u;
    gl_FragDepth = d;
}
