#version 330 core
// A mirror, per fragment (advgl/sphere_map_gl.h, adv_envmap_gl_draw): the view ray from the
// eye reflected in the interpolated, renormalised normal, R = I - 2 (n.I) n, in world space,
// then looked up in a cube map (SPHERE 0: world directions) or a sphere map (SPHERE 1: R
// turned into the eye space of the view the map was made for, then the sphere-map
// coordinates of advgl/sphere_map.h, m = 2 sqrt(Rx^2 + Ry^2 + (Rz + 1)^2)).
in vec3 v_world;
in vec3 v_normal;
out vec4 frag_color;

uniform vec3 u_eye;       // the camera's position, world space
uniform vec4 u_tint;      // the mirror's colour (multiplies the reflection)
#if SPHERE
uniform sampler2D u_map;
uniform mat3 u_to_map;    // world to the map's eye space
#else
uniform samplerCube u_map;
#endif

void main()
{
    vec3 n = normalize(v_normal);
    vec3 i = normalize(v_world - u_eye);
    vec3 r = reflect(i, n);
#if SPHERE
    vec3 e = u_to_map * r;
    float m = 2.0 * sqrt(e.x * e.x + e.y * e.y + (e.z + 1.0) * (e.z + 1.0));
    vec2 st = m > 0.0 ? e.xy / m + 0.5 : vec2(1.0, 0.5);
    frag_color = u_tint * texture(u_map, st);
#else
    frag_color = u_tint * texture(u_map, r);
#endif
}
