#version 330 core
// adv_gpu_mipmap_draw: one pixel of level k from level k - 1, the course's way. The texture's
// base and max level are both k - 1 and the sampler is GL_LINEAR without mipmaps, so this is
// one bilinear sample of level k - 1 at the pixel's centre: uv runs 0..1 over level k, which
// is half the parent's size, so for an even parent the sample falls on the shared corner of
// a 2x2 block and weighs its four texels 1/4 each -- the box filter.
in vec2 uv;

uniform sampler2D u_src;

out vec4 frag_color;

void main()
{
    frag_color = texture(u_src, uv);
}
