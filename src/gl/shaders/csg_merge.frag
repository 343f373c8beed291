#version 330 core
// Stencil CSG: merge the classified target layer in the scratch buffer into the result.
// Where the target survived (depth < 1) its depth, id and normal go through the depth test
// (LESS) against the result: the union of all partial products keeps the nearest surface.
uniform sampler2D u_depth;
uniform usampler2D u_id;
uniform sampler2D u_normal;

layout(location = 0) out uint o_id;
layout(location = 1) out vec4 o_normal;

void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    float d = texelFetch(u_depth, p, 0).r;
    if (d >= 1.0)
        discard;
    gl_FragDepth = d;
    o_id = texelFetch(u_id, p, 0).r;
    o_normal = texelFetch(u_normal, p, 0);
}
