#version 450 core
// Light markers: one point each, a screen-space square of inSize pixels.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inColour;
layout(location = 2) in float inSize;
uniform mat4 viewProjection;
out vec3 colour;

void main() {
  colour = inColour;
  gl_Position = viewProjection * vec4(inPosition, 1.0);
  gl_PointSize = inSize;
}
