#version 330 core
// Stencil CSG: trimming primitives and the discard pass write only depth and stencil.
void main()
{
}
