#version 330 core
// Stencil CSG: light the result (a G-buffer of depth, id and normal) into the caller's
// framebuffer, with its depth, so ordinary geometry can be drawn over it afterwards.
uniform sampler2D u_depth;
uniform usampler2D u_id;
uniform sampler2D u_normal;
uniform samplerBuffer u_colors;  // RGBA per primitive, index id - 1
uniform mat4 u_inv_view_proj;
uniform vec2 u_origin;           // the viewport's lower-left corner in the framebuffer
uniform vec2 u_size;
uniform vec3 u_eye;
uniform vec4 u_light;            // world space; w = 0: a direction towards the light
uniform vec4 u_background;

out vec4 o_color;

void main()
{
    vec2 pixel = gl_FragCoord.xy - u_origin;
    ivec2 p = ivec2(pixel);
    uint id = texelFetch(u_id, p, 0).r;
    float d = texelFetch(u_depth, p, 0).r;
    if (id == 0u || d >= 1.0) {
        o_color = u_background;
        gl_FragDepth = 1.0;
        return;
    }
    vec4 ndc = vec4(2.0 * pixel / u_size - 1.0, 2.0 * d - 1.0, 1.0);
    vec4 world = u_inv_view_proj * ndc;
    vec3 pos = world.xyz / world.w;
    vec3 n = normalize(texelFetch(u_normal, p, 0).xyz);
    vec3 v = normalize(u_eye - pos);
    if (dot(n, v) < 0.0)
        n = -n; // a surface seen from behind (an eye inside a solid): light its visible side
    vec3 l = u_light.w == 0.0 ? normalize(u_light.xyz) : normalize(u_light.xyz - pos);
    vec3 h = normalize(l + v);
    vec4 albedo = texelFetch(u_colors, int(id) - 1);
    float diffuse = max(dot(n, l), 0.0);
    float specular = diffuse > 0.0 ? pow(max(dot(n, h), 0.0), 48.0) : 0.0;
    vec3 c = albedo.rgb * (0.22 + 0.78 * diffuse) + vec3(0.35 * specular);
    o_color = vec4(min(c, vec3(1.0)), albedo.a);
    gl_FragDepth = d;
}
