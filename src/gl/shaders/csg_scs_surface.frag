#version 330 core
// Sequenced convex subtraction: a depth pass that moves the product's depth in the scratch
// buffer (the intersected terms' front faces, the subtracted terms' back faces) also keeps
// the surface it moved to -- its lit colour, as GL would store it in 8 bits a channel, and
// its primitive id -- in one texel, for the single resolve pass (csg_scs_resolve.frag).
in vec4 v_color;

uniform uint u_id; // 1-based primitive index

layout(location = 0) out uvec2 o_surface; // x: RGBA8 packed, red lowest; y: the id

void main()
{
    uvec4 c = uvec4(round(clamp(v_color, 0.0, 1.0) * 255.0));
    o_surface = uvec2(c.r | (c.g << 8u) | (c.b << 16u) | (c.a << 24u), u_id);
}
