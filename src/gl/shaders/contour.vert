#version 330 core
// Contour lines and bands (advgl/contour_gl.h): the object-space position, for the scalar
// evaluated per fragment; the eye-space normal; the per-vertex value in the texcoord's s.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_texcoord;

uniform mat4 u_modelview;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;

out vec3 v_object;
out vec3 v_normal;
out float v_value;

void main()
{
    v_object = a_position;
    v_normal = u_normal_matrix * a_normal;
    v_value = a_texcoord.x;
    gl_Position = u_projection * (u_modelview * vec4(a_position, 1.0));
}
