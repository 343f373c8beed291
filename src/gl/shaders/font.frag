#version 330 core
// Glyphs from the atlas, premultiplied: coverage as it is (mode 0), a signed distance field
// thresholded to an edge u_edge screen pixels wide (mode 1), or a solid box (mode 2).
in vec2 v_texel;
out vec4 frag;
uniform sampler2D u_atlas;
uniform vec2 u_atlas_size;
uniform vec4 u_color; // premultiplied
uniform int u_mode;
uniform float u_spread; // texels the 0..255 range spans each way from 128
uniform float u_edge;

void main()
{
    if (u_mode == 2) {
        frag = u_color;
        return;
    }
    float t = texture(u_atlas, v_texel / u_atlas_size).r;
    float a = t;
    if (u_mode == 1) {
        float texels = (t * 255.0 - 128.0) / 128.0 * u_spread; // distance, inside positive
        // Texels per screen pixel here: the mean length of the texel coordinate's derivatives.
        float per_pixel = max(0.5 * (length(dFdx(v_texel)) + length(dFdy(v_texel))), 1e-6);
        a = clamp(texels / per_pixel / u_edge + 0.5, 0.0, 1.0);
    }
    frag = u_color * a;
}
