#version 450 core
// Presents a scene-linear texture on a window: exposure, then the sRGB transfer
// function (the GPU twin of viewer/src/display.cpp; the fallback when OCIO's view
// transform is not in use). With `encode` 0 the texture is already display-referred (the
// error map) and is shown as it is.
in vec2 ndc;
uniform sampler2D sceneLinear;
uniform float exposureScale;
uniform int encode = 1;
layout(location = 0) out vec4 outColor;

vec3 linearToSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

void main() {
  vec3 value = texture(sceneLinear, 0.5 * ndc + 0.5).rgb;
  outColor = vec4(encode != 0 ? linearToSrgb(value * exposureScale) : clamp(value, 0.0, 1.0), 1.0);
}
