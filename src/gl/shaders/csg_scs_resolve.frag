#version 330 core
// Sequenced convex subtraction's output: one pass over the product's rectangle writes the
// surface its depth passes left in the scratch buffer -- colour, id and depth -- into the
// output where the product is (depth < 1) and nearer than what the output holds, instead of
// drawing every term again with a depth comparison per fragment.
uniform sampler2D u_scratch;  // the product's window depth (1: not there)
uniform usampler2D u_surface; // csg_scs_surface.frag's texels
uniform vec2 u_origin;        // the output viewport's lower-left corner

layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_id;

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy - u_origin);
    float d = texelFetch(u_scratch, p, 0).r;
    if (d >= 1.0)
        discard;
    uvec2 s = texelFetch(u_surface, p, 0).rg;
    o_color = vec4(uvec4(s.x, s.x >> 8u, s.x >> 16u, s.x >> 24u) & 0xFFu) / 255.0;
    o_id = s.y;
    gl_FragDepth = d;
}
