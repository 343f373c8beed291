#version 330 core
// A mirror (advgl/sphere_map_gl.h, adv_envmap_gl_draw): world-space position and normal per
// vertex, for the per-fragment reflection vector of envmap.frag.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model;      // object to world
uniform mat3 u_normal;     // inverse transpose of the model's 3x3
uniform mat4 u_view_proj;  // world to clip

out vec3 v_world;
out vec3 v_normal;

void main()
{
    vec4 w = u_model * vec4(a_position, 1.0);
    v_world = w.xyz / w.w;
    v_normal = u_normal * a_normal;
    gl_Position = u_view_proj * w;
}
