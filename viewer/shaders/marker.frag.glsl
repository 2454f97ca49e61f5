#version 450 core
// A round marker with a dark rim, so it reads on bright and dark backgrounds alike.
in vec3 colour;
layout(location = 0) out vec4 outColor;

void main() {
  float r = length(gl_PointCoord - vec2(0.5));
  if (r > 0.5) discard;
  outColor = vec4(r > 0.38 ? vec3(0.02) : colour, 1.0);
}
