#version 330 core
// Stencil CSG: depth and stencil only (targets into the scratch buffer, trimming
// primitives, the discard pass).
void main()
{
}
