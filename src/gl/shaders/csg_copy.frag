#version 330 core
// Stencil CSG: the result's colour and depth into a framebuffer a blit cannot reach
// (another depth format, multisampled, the window's).
in vec2 uv;

uniform sampler2D u_color;
uniform sampler2D u_depth;

out vec4 o_color;

void main()
{
    o_color = texture(u_color, uv);
    gl_FragDepth = texture(u_depth, uv).r;
}
