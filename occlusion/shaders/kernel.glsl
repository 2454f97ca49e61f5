// The occlusion kernel in GLSL: occlusion/include/envlight/occlusion/kernel.h (the disk
// view and the cap intersection) and near_field.h (the exact near field's triangles),
// line for line, in float. Included by occlusion.comp.glsl and by the conformance probe
// (tests/occlusion/gpu_kernel_probe.comp.glsl), which holds each function to its C++
// twin on grids across every hand-over band and edge. Pure functions: no buffers, no
// uniforms.

const float PI = 3.14159265358979323846;

// atan2(y, x) for y >= 0, to a couple of float ulps (std::atan2's answer): Mesa's atan
// is a polynomial whose relative error reaches 2e-5 for small angles, and the mean
// direction sums edge angles that nearly cancel (by the piece's angular size), which a
// tiny light cone then reads at its rim. Cephes' atanf on [0, 1]: reduced by tan(pi / 8).
float atan2Accurate(float y, float x) {
  float ax = abs(x), big = max(y, ax), small = min(y, ax);
  float q = big > 0.0 ? small / big : 0.0;  // in [0, 1]
  bool reduce = q > 0.41421356;             // tan(pi / 8)
  float z = reduce ? (q - 1.0) / (q + 1.0) : q;
  float z2 = z * z;
  float t = (((8.05374449538e-2 * z2 - 1.38776856032e-1) * z2 + 1.99777106478e-1) * z2 -
             3.33329491539e-1) * z2 * z + z;
  if (reduce) t += 0.78539816339744831;     // pi / 4
  if (y > ax) t = 0.5 * PI - t;
  return x < 0.0 ? PI - t : t;
}

// kernel.h's std::acos and std::asin: Mesa's acos and asin are polynomials good to
// ~1e-4, and its atan's relative error reaches 2e-5 for small angles (4e-6 at pi / 4),
// which fractionAbovePlane's cancellation near a disk's rim on the tangent plane turned
// into per-cent errors of tiny fractions (the probe of gpu_kernel_conformance_test
// measured 3e-3 in a disk's view direction). From atan2Accurate they follow the CPU to
// a few ulps.
float acosAccurate(float x) {
  return 2.0 * atan2Accurate(sqrt(max(0.0, 1.0 - x)), sqrt(max(0.0, 1.0 + x)));
}
float asinAccurate(float x) {
  float t = atan2Accurate(abs(x), sqrt(max(0.0, (1.0 - x) * (1.0 + x))));
  return x < 0.0 ? -t : t;
}

// kernel.h's capRadius (named so: occlusion.comp.glsl's locals are called capRadius): the
// angular radius of a cap of solid angle omega, in the half-angle form.
float capRadiusOf(float omega) {
  return 2.0 * asinAccurate(sqrt(clamp(omega / (4.0 * PI), 0.0, 1.0)));
}

// kernel.h's capSolidAngle: 4 pi sin^2(a / 2), accurate for tiny caps.
float capSolidAngle(float a) {
  float s = sin(0.5 * a);
  return 4.0 * PI * s * s;
}

// kernel.h's angleBetween: the angle of unit vectors from their chord, 2 asin(|a - b| / 2).
float angleBetween(vec3 a, vec3 b) { return 2.0 * asinAccurate(min(1.0, 0.5 * length(a - b))); }

float circularSegmentFraction(float x) {
  x = clamp(x, -1.0, 1.0);
  return (acosAccurate(x) - x * sqrt(max(0.0, 1.0 - x * x))) / PI;
}


// kernel.h's piecewise form with its linear hand-overs (planarLens, capPairClosedForm).
float planarLens(float a1, float a2, float g, float small, float smallCap) {
  float x1 = clamp((g * g + a1 * a1 - a2 * a2) / (2.0 * g * a1), -1.0, 1.0);
  float x2 = clamp((g * g + a2 * a2 - a1 * a1) / (2.0 * g * a2), -1.0, 1.0);
  float k = max(0.0, (-g + a1 + a2) * (g + a1 - a2) * (g - a1 + a2) * (g + a1 + a2));
  float lens = a1 * a1 * acosAccurate(x1) + a2 * a2 * acosAccurate(x2) - 0.5 * sqrt(k);
  return clamp(lens * smallCap / (PI * small * small), 0.0, smallCap);
}

float capPairClosedForm(float a1, float a2, float g, float smallCap) {
  float c1 = cos(a1), c2 = cos(a2), cg = cos(g);
  float s1 = sin(a1), s2 = sin(a2), sg = sin(g);
  float t0 = acosAccurate(clamp((cg - c1 * c2) / (s1 * s2), -1.0, 1.0));
  float t1 = acosAccurate(clamp((c2 - cg * c1) / (sg * s1), -1.0, 1.0));
  float t2 = acosAccurate(clamp((c1 - cg * c2) / (sg * s2), -1.0, 1.0));
  return clamp(2.0 * (PI - t0 - c1 * t1 - c2 * t2), 0.0, smallCap);
}

float capIntersection(float a1, float a2, float g) {
  if (g >= a1 + a2) return 0.0;
  float small = min(a1, a2), large = max(a1, a2);
  float smallCap = capSolidAngle(small);
  if (g <= large - small) return smallCap;
  float ratio = small / large;
  float segment = 0.0, pair = 0.0;
  if (ratio < 0.25) {
    segment = smallCap * circularSegmentFraction((g - large) / small);
    if (ratio <= 0.2) return segment;
  }
  float u = clamp((a1 + a2 - 0.6) / 0.2, 0.0, 1.0);
  float lens = u < 1.0 ? planarLens(a1, a2, g, small, smallCap) : 0.0;
  float exact = u > 0.0 ? capPairClosedForm(a1, a2, g, smallCap) : 0.0;
  pair = lens + u * (exact - lens);
  if (ratio >= 0.25) return pair;
  float v = (ratio - 0.2) / 0.05;
  return segment + v * (pair - segment);
}

float fractionAbovePlane(float h, float reach) {
  if (!(reach > 0.0)) return h > 0.0 ? 1.0 : 0.0;
  float x = clamp(-h / reach, -1.0, 1.0);
  return (acosAccurate(x) - x * sqrt(max(0.0, 1.0 - x * x))) / PI;
}

// Returns the cap radius (0: not visible) and the view direction.
float viewDisk(vec3 p, vec3 n, vec3 c, vec3 m, float area, bool bunnell, out vec3 dir) {
  vec3 v = c - p;
  float d2 = dot(v, v);
  dir = vec3(0.0);
  if (!(d2 > 0.0) || !(area > 0.0)) return 0.0;
  float d = sqrt(d2);
  vec3 w = v / d;
  float r2 = area / PI;
  float mn = dot(m, n);
  float sinBeta = sqrt(max(0.0, 1.0 - mn * mn));
  float above = fractionAbovePlane(dot(v, n), sqrt(r2) * sinBeta);
  if (!(above > 0.0)) return 0.0;  // kernel.h: wholly below the tangent plane
  if (bunnell) {  // kernel.h's `bunnell`: Bunnell 2005's element form factor
    float hb = sqrt(d2 + r2);
    float omegaB = 2.0 * PI * (r2 / (hb * (hb + d))) * abs(dot(m, w)) * above;
    if (!(omegaB > 0.0)) return 0.0;
    dir = w;
    return 2.0 * asinAccurate(sqrt(min(1.0, omegaB / (4.0 * PI))));
  }
  float re2 = r2 * abs(dot(m, w));
  float hyp = sqrt(d2 + re2);
  float omega = 2.0 * PI * (re2 / (hyp * (hyp + d))) * above;
  dir = w;
  float hm = dot(v, m);
  vec3 perp = m * hm;
  float rho = length(v - perp), r = sqrt(r2), h = abs(hm);
  if (rho < r && h > 0.0) {
    float rs = r - rho;
    float nearAbove = fractionAbovePlane(dot(perp, n), rs * sinBeta);
    float hypNear = sqrt(h * h + rs * rs);
    float nearOmega = 2.0 * PI * (rs * rs / (hypNear * (hypNear + h))) * nearAbove;
    float t = nearOmega / (nearOmega + omega);  // kernel.h: blend the two views
    dir = normalize((1.0 - t) * w + t * (perp / h));
    omega = max(omega, nearOmega);
  }
  if (!(omega > 0.0)) return 0.0;
  return 2.0 * asinAccurate(sqrt(min(1.0, omega / (4.0 * PI))));
}

// near_field.h, line for line: the solid angle of a triangle (Van Oosterom & Strackee;
// 0 seen edge-on), its mean direction (Arvo: the integral of w dOmega), and the part of a
// triangle above the tangent plane. No dynamically indexed local arrays (llvmpipe spills
// them to scratch, where divergent loops mixed invocations up) and no loops but the fan:
// the clipped polygon's corners are p0..p3, filled in near_field.h's order.
float triangleSolidAngle(vec3 a, vec3 b, vec3 c) {
  float la = length(a), lb = length(b), lc = length(c);
  float triple = abs(dot(a, cross(b, c)));
  if (!(triple > 1e-6 * la * lb * lc)) return 0.0;
  float den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
  return 2.0 * atan2Accurate(triple, den);
}

vec3 edgeMeanVector(vec3 x, vec3 y) {  // theta_e u_e for unit corners x, y (0 for a null edge)
  vec3 cr = cross(x, y);
  float s = length(cr);
  return s > 0.0 ? (atan2Accurate(s, dot(x, y)) / s) * cr : vec3(0.0);
}

vec3 triangleMeanVector(vec3 a, vec3 b, vec3 c) {
  float triple = abs(dot(a, cross(b, c)));
  // Edge-on: no direction.
  if (!(triple > 1e-6 * length(a) * length(b) * length(c))) return vec3(0.0);
  vec3 x = normalize(a), y = normalize(b), z = normalize(c);
  vec3 sum = vec3(0.0);
  sum += edgeMeanVector(x, y);
  sum += edgeMeanVector(y, z);
  sum += edgeMeanVector(z, x);
  sum *= 0.5;
  return dot(sum, a + b + c) < 0.0 ? -sum : sum;
}

void pushCorner(vec3 v, inout uint count, inout vec3 p0, inout vec3 p1, inout vec3 p2,
                inout vec3 p3) {
  if (count == 0u) p0 = v;
  else if (count == 1u) p1 = v;
  else if (count == 2u) p2 = v;
  else p3 = v;
  ++count;
}

void clipEdge(vec3 x, vec3 y, vec3 n, inout uint count, inout vec3 p0, inout vec3 p1,
              inout vec3 p2, inout vec3 p3) {
  float hx = dot(x, n), hy = dot(y, n);
  if (hx > 0.0) pushCorner(x, count, p0, p1, p2, p3);
  if ((hx > 0.0) != (hy > 0.0)) pushCorner(x + (hx / (hx - hy)) * (y - x), count, p0, p1, p2, p3);
}

// Adds the part of triangle (a, b, c) above the plane dot(x, n) > 0 to omega and mean.
// Loop iterations: the fan loop's entry and its 0 to 2 trips, at most 3.
void addClippedTriangle(vec3 a, vec3 b, vec3 c, vec3 n, inout float omega, inout vec3 mean) {
  vec3 p0 = vec3(0.0), p1 = vec3(0.0), p2 = vec3(0.0), p3 = vec3(0.0);
  uint count = 0u;
  clipEdge(a, b, n, count, p0, p1, p2, p3);
  clipEdge(b, c, n, count, p0, p1, p2, p3);
  clipEdge(c, a, n, count, p0, p1, p2, p3);
  for (uint f = 1u; f + 1u < count; ++f) {
    vec3 q1 = f == 1u ? p1 : p2, q2 = f == 1u ? p2 : p3;
    omega += triangleSolidAngle(p0, q1, q2);
    mean += triangleMeanVector(p0, q1, q2);
  }
}
