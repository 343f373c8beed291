#version 330 core
/* Cut-out quads, one per instance (advgl/alpha_trim_gl.h): the quad [0, 1] x [0, 1] at z = 0
 * from gl_VertexID (a strip of 4), texture coordinates = x, y, placed by the instance's model
 * matrix. */
uniform mat4 u_view_proj;
layout(location = 0) in vec4 a_model0;
layout(location = 1) in vec4 a_model1;
layout(location = 2) in vec4 a_model2;
layout(location = 3) in vec4 a_model3;
out vec2 v_uv;

void main()
{
    v_uv = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
    mat4 model = mat4(a_model0, a_model1, a_model2, a_model3);
    gl_Position = u_view_proj * (model * vec4(v_uv, 0.0, 1.0));
}
