#version 330 core
// Stencil CSG (csg_gl.c): a target surface drawn lit into the output. Shares its position
// transform with csg_trim.vert, both invariant, so the surface lands on exactly the pixels
// and depths its classification in the scratch buffer saw. Lit per vertex (Blinn-Phong):
// per-fragment lighting doubled the cost of this pass on llvmpipe, and the output pass runs
// its fragment shader for every fragment of the target (the survival test discards).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_view_proj;
uniform float u_flip;         // 1 front faces, -1 back faces of a subtracted primitive
uniform vec4 u_color;
uniform vec3 u_eye;
uniform vec4 u_light;         // world space; w = 0: a unit direction towards the light

invariant gl_Position;
// The partial's box, for target passes (GL_CLIP_DISTANCE0..5 enabled): a target point outside
// it is outside a plain term's box, which classification would discard anyway.
uniform vec3 u_clip_min;
uniform vec3 u_clip_max;
out float gl_ClipDistance[6];
out vec4 v_color;

void main()
{
    vec3 n = u_flip * normalize(a_normal);
    vec3 v = normalize(u_eye - a_position);
    if (dot(n, v) < 0.0)
        n = -n; // seen from behind (an eye inside a solid): light the visible side
    vec3 l = u_light.w == 0.0 ? u_light.xyz : normalize(u_light.xyz - a_position);
    float diffuse = max(dot(n, l), 0.0);
    float specular = diffuse > 0.0 ? pow(max(dot(n, normalize(l + v)), 0.0), 32.0) : 0.0;
    v_color = vec4(min(u_color.rgb * (0.22 + 0.78 * diffuse) + vec3(0.3 * specular), vec3(1.0)), u_color.a);
    gl_ClipDistance[0] = a_position.x - u_clip_min.x;
    gl_ClipDistance[1] = a_position.y - u_clip_min.y;
    gl_ClipDistance[2] = a_position.z - u_clip_min.z;
    gl_ClipDistance[3] = u_clip_max.x - a_position.x;
    gl_ClipDistance[4] = u_clip_max.y - a_position.y;
    gl_ClipDistance[5] = u_clip_max.z - a_position.z;
    gl_Position = u_view_proj * vec4(a_position, 1.0);
}
