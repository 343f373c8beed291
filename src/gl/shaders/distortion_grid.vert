#version 330 core
// The warp grid (advgl/distortion_gl.h): each vertex sits at its projector NDC and carries
// its texture coordinate in the observer's image, as a homogeneous (s, t, 0, 1).
layout(location = 0) in vec3 position; // projector NDC (x, y, 0)
layout(location = 2) in vec2 texcoord; // observer image (s, t)
out vec4 stq;

void main()
{
    stq = vec4(texcoord, 0.0, 1.0);
    gl_Position = vec4(position.xy, 0.0, 1.0);
}
