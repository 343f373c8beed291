#version 330 core
// Stencil CSG: a primitive drawn depth-only -- a target layer into the scratch buffer, or a
// trimming primitive toggling its parity bit. Invariant like csg_target.vert.
layout(location = 0) in vec3 a_position;

uniform mat4 u_view_proj;

invariant gl_Position;
// The partial's box, for target passes (GL_CLIP_DISTANCE0..5 enabled): a target point outside
// it is outside a plain term's box, which classification would discard anyway.
uniform vec3 u_clip_min;
uniform vec3 u_clip_max;
out float gl_ClipDistance[6];

void main()
{
    gl_ClipDistance[0] = a_position.x - u_clip_min.x;
    gl_ClipDistance[1] = a_position.y - u_clip_min.y;
    gl_ClipDistance[2] = a_position.z - u_clip_min.z;
    gl_ClipDistance[3] = u_clip_max.x - a_position.x;
    gl_ClipDistance[4] = u_clip_max.y - a_position.y;
    gl_ClipDistance[5] = u_clip_max.z - a_position.z;
    gl_Position = u_view_proj * vec4(a_position, 1.0);
}
