#version 330 core
// Stencil CSG's discard pass: the full-screen triangle on the far plane (window depth 1.0
// exactly), drawn where the stencil says "out" to erase a classified target pixel.
void main()
{
    vec2 p = vec2(float((gl_VertexID & 1) << 2), float((gl_VertexID & 2) << 1));
    gl_Position = vec4(p - 1.0, 1.0, 1.0);
}
