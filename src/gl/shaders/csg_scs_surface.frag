#version 330 core
// Sequenced convex subtraction: a depth pass that moves the product's depth in the scratch
// buffer (the intersected terms' front faces, the subtracted terms' back faces) also keeps
// the surface it moved to -- its lit colour and, when ids are kept, its primitive id -- for
// the single resolve pass (csg_scs_resolve.frag).
in vec4 v_color;

uniform uint u_id; // 1-based primitive index

layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_id; // written only while the id attachment is a draw buffer

void main()
{
    o_color = v_color;
    o_id = u_id;
}
