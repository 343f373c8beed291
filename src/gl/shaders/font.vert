#version 330 core
// A glyph quad's corner: layout pixels (y up) through the caller's transform; texels in the atlas.
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec2 a_texel;
uniform mat4 u_transform;
out vec2 v_texel;

void main()
{
    v_texel = a_texel;
    gl_Position = u_transform * vec4(a_position, 0.0, 1.0);
}
