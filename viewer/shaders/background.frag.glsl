#version 450 core
// The environment behind the mesh, looked up with the lat-long mapping of
// docs/conventions.md: u = 0.5 + atan2(x, -z) / (2 pi), v = acos(y) / pi, row 0 = +Y
// (rows are uploaded top first, so texture t = v).
in vec2 ndc;
uniform mat4 inverseViewProjection;
uniform sampler2D environment;
uniform float intensity;
// The environment turned about +Y by `rotation` radians (right-handed, R): the pixel in
// direction d shows the map at R^T d, as sh::rotateAboutY does to the lighting.
uniform float rotation;
layout(location = 0) out vec4 outColor;

const float PI = 3.14159265358979323846;

void main() {
  vec4 nearPoint = inverseViewProjection * vec4(ndc, -1.0, 1.0);
  vec4 farPoint = inverseViewProjection * vec4(ndc, 1.0, 1.0);
  vec3 w = normalize(farPoint.xyz / farPoint.w - nearPoint.xyz / nearPoint.w);
  float c = cos(rotation), s = sin(rotation);
  vec3 d = vec3(c * w.x - s * w.z, w.y, s * w.x + c * w.z);
  vec2 uv = vec2(0.5 + atan(d.x, -d.z) / (2.0 * PI), acos(clamp(d.y, -1.0, 1.0)) / PI);
  // textureGrad with zero derivatives: no mip seam at the u wrap.
  outColor = vec4(intensity * textureGrad(environment, uv, vec2(0.0), vec2(0.0)).rgb, 1.0);
}
