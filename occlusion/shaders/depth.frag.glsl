#version 450 core
// Depth only: the culling pass reads the depth buffer, nothing else.
void main() {}
