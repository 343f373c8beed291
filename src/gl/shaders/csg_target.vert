#version 330 core
// Stencil CSG (csg_render.c): a target surface, drawn into the scratch buffer with its
// primitive id and world-space normal. Shares its position transform with csg_trim.vert,
// both invariant, so one primitive lands on the same depths in every pass.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_view_proj;

invariant gl_Position;
out vec3 v_normal;

void main()
{
    v_normal = a_normal;
    gl_Position = u_view_proj * vec4(a_position, 1.0);
}
