#version 450 core
#include "light_cap.glsl"
// Lambertian exit radiance per receiver disk with anisotropic occlusion (paper, sec. 3,
// eq. 2-4), shading.cpp's shadeReceivers line for line for the SH part:
//   none:  (a / pi) E(n);  ao: (a / pi) E(n) AO;
//   aniso: (a / pi) E(n) S_V / S_1, S_V = sum_k (pi / n) max(0, L~(w_k)) V_k,
// with E the SH irradiance (clamped at 0) and L~ the SH radiance pre-filtered for the
// cells, both given as coefficients. The basis is sh/basis.h's (pole +Y, azimuth
// atan2(x, -z), no Condon-Shortley phase) by basis.cpp's recurrence. Plus each
// analytic light's exact irradiance (sh/lights.cpp's exactIrradiance, horizon included;
// a polygon's by Lambert's formula, polygonIrradiance) times its cone query's visibility
// (1 in mode none).
layout(local_size_x = 64) in;

layout(std430, binding = 1) readonly buffer DiskPositions { vec4 diskPosition[]; };
layout(std430, binding = 2) readonly buffer DiskNormals { vec4 diskNormal[]; };
layout(std430, binding = 6) readonly buffer Visibility { float visibility[]; };
layout(std430, binding = 7) readonly buffer ReceiverList {
  uint dispatchGroups[3];
  uint listCount;
  uint receiverIndex[];
};
layout(std430, binding = 8) readonly buffer Ao { float ao[]; };
// irradiance, then filtered radiance
layout(std430, binding = 10) readonly buffer Coefficients { vec4 coefficient[]; };
// tangent space
layout(std430, binding = 11) readonly buffer Directions { vec4 localDirection[]; };
layout(std430, binding = 12) writeonly buffer DiskRadiance { vec4 diskRadiance[]; };
layout(std430, binding = 14) readonly buffer LightVisibility { float lightVisibility[]; };

uniform uint receiverCount;
uniform uint cellCount;
uniform int order;
uniform float cellWeight;  // pi / n
uniform float scale;       // albedo / pi
uniform uint mode;         // 0 none, 1 ao, 2 aniso
uniform bool useReceiverList;
// The paper's lighting: L~(w_k) looked up in a radiance cube (shading.h's
// cellRadianceCubemap) instead of evaluated from the filtered SH.
uniform bool useCube;
layout(binding = 1) uniform samplerCube radianceCube;

const float PI = 3.14159265358979323846;
const float SQRT2 = 1.41421356237309505;

// sum_k c_k Y_k(d) over the coefficients starting at `first`. basis.cpp: in the basis
// frame (x, y, z) = (-d.z, d.x, d.y) the sin^m(theta) factor comes from (x + i y)^m.
vec3 evalSh(uint first, vec3 d) {
  float x = -d.z, y = d.x, z = d.y;
  vec3 sum = vec3(0.0);
  float qmm = 1.0 / sqrt(4.0 * PI);
  float re = 1.0, im = 0.0;
  for (int m = 0; m <= order; ++m) {
    if (m > 0) {
      qmm *= sqrt((2.0 * float(m) + 1.0) / (2.0 * float(m)));
      float nre = re * x - im * y;
      im = re * y + im * x;
      re = nre;
    }
    float prev = 0.0, cur = qmm;
    float mm = float(m);
    for (int l = m; l <= order; ++l) {
      if (l == m + 1) {
        prev = cur;
        cur = sqrt(2.0 * mm + 3.0) * z * qmm;
      } else if (l > m + 1) {
        float ll = float(l);
        float a = sqrt((4.0 * ll * ll - 1.0) / (ll * ll - mm * mm));
        float b = sqrt(((ll - 1.0) * (ll - 1.0) - mm * mm) / (4.0 * (ll - 1.0) * (ll - 1.0) - 1.0));
        float next = a * (z * cur - b * prev);
        prev = cur;
        cur = next;
      }
      uint k = first + uint(l * (l + 1));
      if (m == 0) sum += coefficient[k].xyz * cur;
      else
        sum += coefficient[k + uint(m)].xyz * (SQRT2 * cur * re) +
               coefficient[k - uint(m)].xyz * (SQRT2 * cur * im);
    }
  }
  return sum;
}

// A light's exact irradiance (sh/lights.cpp's exactIrradiance), in double: near the
// horizon a small cap's irradiance is the difference of nearly equal terms, which float
// and the driver's float acos / atan (Mesa's are good to ~1e-4) turn into noise -- the
// sun's irradiance came out 0 there. GLSL has no double trigonometry, so atan and acos
// are written out below; the rest needs only +, *, / and sqrt.
const double PI_D = 3.14159265358979323846lf;

double atanD(double z) {
  // atan z = 2 atan(z / (1 + sqrt(1 + z^2))): three halvings leave |z| < tan(pi / 16),
  // where 13 terms of the series are exact to double precision.
  for (int i = 0; i < 3; ++i) z = z / (1.0lf + sqrt(1.0lf + z * z));
  double z2 = z * z, term = z, sum = z;
  for (int k = 1; k < 13; ++k) {
    term *= -z2;
    sum += term / double(2 * k + 1);
  }
  return 8.0lf * sum;
}

double acosD(double y) {
  if (y <= -1.0lf) return PI_D;
  return 2.0lf * atanD(sqrt(max(0.0lf, 1.0lf - y)) / sqrt(1.0lf + y));
}

// Irradiance from a unit-radiance cap (sin^2 of its angular radius given) at angle theta
// from the normal, horizon included (Lagarde & de Rousiers 2014, eq. 88).
double unitCapIrradiance(double cosTheta, double sinSigmaSqr) {
  if (cosTheta * cosTheta > sinSigmaSqr) return PI_D * sinSigmaSqr * max(cosTheta, 0.0lf);
  double sinTheta = sqrt(max(0.0lf, 1.0lf - cosTheta * cosTheta));
  double x = sqrt(1.0lf / sinSigmaSqr - 1.0lf);
  double y = sinTheta > 0.0lf ? clamp(-x * cosTheta / sinTheta, -1.0lf, 1.0lf) : 0.0lf;
  double sinThetaSqrtY = sinTheta * sqrt(1.0lf - y * y);
  double e = (cosTheta * acosD(y) - x * sinThetaSqrtY) * sinSigmaSqr + atanD(sinThetaSqrtY / x);
  return max(e, 0.0lf);
}

// atan2(y, x) for y >= 0: the angle between two unit vectors from |a x b| and a . b.
double angleD(double y, double x) {
  if (x > 0.0lf) return atanD(y / x);
  if (x < 0.0lf) return PI_D - atanD(y / -x);
  return 0.5lf * PI_D;
}

// A polygon's exact irradiance (sh/polygon_light.cpp's polygonIrradianceFactor, line for
// line): its corners from the probe clipped to the horizon n . x >= 0 (Sutherland-Hodgman,
// at most one corner more), then Lambert's sum L / 2 |sum_i theta_i (n . gamma_i)|.
vec3 polygonIrradiance(Light light, vec3 probe, vec3 n) {
  uint count = light.kind.z;
  dvec3 dn = dvec3(n), c[9];
  if (light.kind.y == 1u &&
      !(dot(dvec3(light.spot.xyz), dvec3(probe) - dvec3(light.corners[0].xyz)) > 0.0lf))
    return vec3(0.0);  // its back (one-sided)
  uint m = 0u;
  for (uint i = 0u; i < count; ++i) {
    dvec3 a = dvec3(light.corners[i].xyz), b = dvec3(light.corners[(i + 1u) % count].xyz);
    if (light.kind.y == 1u) {
      a -= dvec3(probe);
      b -= dvec3(probe);
    }
    double da = dot(dn, a), db = dot(dn, b);
    if (da >= 0.0lf) c[m++] = a;
    if ((da >= 0.0lf) != (db >= 0.0lf)) c[m++] = a + (b - a) * (da / (da - db));
  }
  if (m < 3u) return vec3(0.0);
  double sum = 0.0lf;
  for (uint i = 0u; i < m; ++i) {
    dvec3 a = normalize(c[i]), b = normalize(c[(i + 1u) % m]);
    dvec3 g = cross(a, b);
    double s = length(g);
    if (s <= 0.0lf) continue;  // a zero-length edge (a corner on the horizon, repeated)
    sum += angleD(s, dot(a, b)) * dot(dn, g) / s;
  }
  return vec3(dvec3(light.power.rgb) * (0.5lf * abs(sum)));
}

vec3 lightIrradiance(uint l, vec3 probe, vec3 n) {
  Light light = lights[l];
  if (light.kind.x == 4u) return polygonIrradiance(light, probe, n);
  dvec3 axis, irradiance = dvec3(light.power.rgb);
  double sinSigma = 0.0lf;
  if (light.kind.y == 0u) {
    axis = dvec3(light.direction.xyz);
    if (light.kind.x == 1u) sinSigma = double(light.power.w);  // sin(angular radius), from the CPU
  } else {
    dvec3 toLight = dvec3(light.position.xyz) - dvec3(probe);
    double d = sqrt(dot(toLight, toLight));
    if (!(d > double(light.position.w)) || d == 0.0lf) return vec3(0.0);
    axis = toLight / d;
    if (light.kind.x == 1u) sinSigma = double(light.position.w) / d;
    irradiance /= d * d;
    if (light.kind.x == 3u && dot(dvec3(light.spot.xyz), -axis) < double(light.spot.w))
      return vec3(0.0);
  }
  double cosTheta = dot(dvec3(n), axis);
  if (sinSigma <= 0.0lf) return vec3(irradiance * max(cosTheta, 0.0lf));
  double s2 = sinSigma * sinSigma;
  return vec3(irradiance / (PI_D * s2) * unitCapIrradiance(cosTheta, s2));
}

void main() {
  uint r = gl_GlobalInvocationID.x;
  if (useReceiverList) {
    if (r >= listCount) return;
    r = receiverIndex[r];
  }
  if (r >= receiverCount) return;
  vec3 n = diskNormal[r].xyz;
  uint filtered = uint((order + 1) * (order + 1));
  vec3 exact = max(evalSh(0u, n), vec3(0.0));
  vec3 e = exact;
  if (mode == 1u) {
    e = exact * ao[r];
  } else if (mode == 2u) {
    // Tangent frame of directions.cpp (world +X projected, +Z within 30 degrees of +-X).
    vec3 reference = abs(n.x) < 0.8660254 ? vec3(1, 0, 0) : vec3(0, 0, 1);
    vec3 t = normalize(reference - dot(reference, n) * n);
    vec3 b = cross(n, t);
    vec3 occluded = vec3(0.0), open = vec3(0.0);
    for (uint k = 0u; k < cellCount; ++k) {
      vec3 l = localDirection[k].xyz;
      vec3 w = l.x * t + l.y * b + l.z * n;
      vec3 lw = useCube ? textureLod(radianceCube, w, 0.0).rgb : evalSh(filtered, w);
      vec3 radiance = max(lw, vec3(0.0)) * cellWeight;
      occluded += radiance * visibility[r * cellCount + k];
      open += radiance;
    }
    for (int c = 0; c < 3; ++c)
      e[c] = open[c] > 0.0 ? exact[c] * occluded[c] / open[c] : exact[c] * ao[r];
  }
  for (uint l = 0u; l < lightCount; ++l) {
    // Positioned lights are seen from the receiver itself, not from the probe.
    float v = mode == 0u ? 1.0 : lightVisibility[r * lightCount + l];
    e += lightIrradiance(l, diskPosition[r].xyz, n) * v;
  }
  diskRadiance[r] = vec4(e * scale, 1.0);
}
