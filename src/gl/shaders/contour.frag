#version 330 core
// Contour lines and bands (advgl/contour_gl.h). The scalar v per fragment (a plane, the
// distance from a point, or the interpolated per-vertex value); its band colour from a 1D
// table; lines where s = v * scale + offset is an integer, of constant width in pixels:
// the distance to the nearest integer of s, divided by the length of s's screen gradient,
// is the distance to the iso-line in pixels.
in vec3 v_object;
in vec3 v_normal;
in float v_value;

uniform int u_source;       // 0 plane, 1 point, 2 vertex
uniform vec4 u_plane;
uniform vec3 u_point;
uniform vec2 u_lines;       // value -> s for the lines; scale 0: no lines
uniform float u_width;      // line width in pixels
uniform vec4 u_line_color;
uniform int u_banded;
uniform sampler1D u_colormap;
uniform vec2 u_bands;       // value -> s for the colour table
uniform vec4 u_color;
uniform int u_lit;
uniform vec3 u_light;       // eye space, unit length
uniform float u_ambient;

out vec4 frag_color;

void main()
{
    float v = u_source == 0 ? dot(u_plane, vec4(v_object, 1.0))
            : u_source == 1 ? distance(v_object, u_point)
                            : v_value;
    vec4 base = u_color;
    if (u_banded != 0)
        base = vec4(texture(u_colormap, v * u_bands.x + u_bands.y).rgb, 1.0) * u_color;
    if (u_lit != 0) {
        float d = abs(dot(normalize(v_normal), u_light)); // two-sided
        base.rgb *= u_ambient + (1.0 - u_ambient) * d;
    }
    if (u_lines.x != 0.0) {
        float s = v * u_lines.x + u_lines.y;
        float grad = length(vec2(dFdx(s), dFdy(s)));
        float px = abs(s - floor(s + 0.5)) / max(grad, 1e-20);
        float cover = clamp(0.5 * u_width + 0.5 - px, 0.0, 1.0) * u_line_color.a;
        base.rgb = mix(base.rgb, u_line_color.rgb, cover);
    }
    frag_color = base;
}
