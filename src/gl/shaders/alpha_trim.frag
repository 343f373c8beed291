#version 330 core
/* A cut-out texel (advgl/alpha_trim_gl.h, and advgl/antialias_gl.h's adv_aa_cutout_draw):
 * mode 0 alpha test, 1 straight blend, 2 premultiplied blend, 3 alpha to coverage (GL turns
 * the alpha into samples); a distance-field alpha remapped to a one-pixel ramp around its 1/2
 * crossing first. */
in vec2 v_uv;
uniform sampler2D u_texture;
uniform int u_mode;
uniform float u_threshold;
uniform int u_distance_field;
out vec4 frag_color;

void main()
{
    vec4 c = texture(u_texture, v_uv);
    float a = c.a;
    if (u_distance_field != 0)
        a = clamp((a - 0.5) / max(fwidth(a), 1e-4) + 0.5, 0.0, 1.0);
    if (u_mode == 0) {
        if (a < u_threshold)
            discard;
        frag_color = vec4(c.rgb, 1.0);
        return;
    }
    if (a <= 0.0)
        discard;
    if (u_mode == 2 && u_distance_field != 0)
        c.rgb *= a;
    frag_color = vec4(c.rgb, a);
}
