#version 450 core
// Comparison of two scene-linear renders of the same view.
//  mode 0 (split): a left of `split` (a fraction of the width), b right of it, with a thin
//                  divider; the result stays scene-linear (displayed like any render).
//  mode 1 (error): the relative luminance error |L(a) - L(b)| / L(b) of a against the
//                  reference b, divided by `scale` and mapped through a false-colour
//                  ramp (black, blue, cyan, green, yellow, red at 1 and above). The result
//                  is display-referred: it is shown as it is, not through the view transform.
in vec2 ndc;
uniform sampler2D a;
uniform sampler2D b;
uniform int mode;
uniform float split;
uniform float scale;
uniform vec2 size;
layout(location = 0) out vec4 outColor;

float luminance(vec3 c) { return dot(c, vec3(0.2126, 0.7152, 0.0722)); }

vec3 ramp(float t) {
  const vec3 stops[6] = vec3[6](vec3(0.0), vec3(0.0, 0.0, 1.0), vec3(0.0, 1.0, 1.0),
                                vec3(0.0, 1.0, 0.0), vec3(1.0, 1.0, 0.0), vec3(1.0, 0.0, 0.0));
  float x = clamp(t, 0.0, 1.0) * 5.0;
  int i = min(int(floor(x)), 4);
  return mix(stops[i], stops[i + 1], x - float(i));
}

void main() {
  // texelFetch, not texture(): both inputs are the target's size, and exact texels keep a
  // split's halves bit-identical to the renders they come from.
  vec2 uv = 0.5 * ndc + 0.5;
  ivec2 texel = ivec2(gl_FragCoord.xy);
  vec3 ca = texelFetch(a, texel, 0).rgb, cb = texelFetch(b, texel, 0).rgb;
  if (mode == 0) {
    float x = uv.x * size.x, edge = split * size.x;
    if (abs(x - edge) < 1.0) {
      outColor = vec4(vec3(1.0), 1.0);
      return;
    }
    outColor = vec4(x < edge ? ca : cb, 1.0);
  } else {
    float lb = luminance(cb);
    float err = abs(luminance(ca) - lb) / max(lb, 1e-6);
    outColor = vec4(ramp(err / max(scale, 1e-9)), 1.0);
  }
}
