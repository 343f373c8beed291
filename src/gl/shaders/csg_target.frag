#version 330 core
// Stencil CSG: the target's id (1-based primitive index) and its normal, flipped for the
// back faces of a subtracted primitive, which face the viewer from inside the cavity.
in vec3 v_normal;

uniform uint u_id;
uniform float u_flip; // 1 front faces, -1 back faces

layout(location = 0) out uint o_id;
layout(location = 1) out vec4 o_normal;

void main()
{
    o_id = u_id;
    o_normal = vec4(u_flip * normalize(v_normal), 0.0);
}
