#version 330 core
// Stencil CSG: a primitive drawn depth-only -- a target layer into the scratch buffer, or a
// trimming primitive toggling its parity bit. Invariant like csg_target.vert.
layout(location = 0) in vec3 a_position;

uniform mat4 u_view_proj;

invariant gl_Position;

void main()
{
    gl_Position = u_view_proj * vec4(a_position, 1.0);
}
