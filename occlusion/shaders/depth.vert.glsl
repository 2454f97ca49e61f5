#version 450 core
// Image-space culling, first pass (paper, sec. 4): the deformed mesh into a depth buffer,
// straight from the pipeline's position buffer (bound as the vertex buffer).
layout(location = 0) in vec4 position;
uniform mat4 viewProjection;
void main() { gl_Position = viewProjection * vec4(position.xyz, 1.0); }
