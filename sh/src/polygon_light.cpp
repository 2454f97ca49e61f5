#include "envlight/sh/polygon_light.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "envlight/sh/basis.h"

namespace envlight::sh {

namespace {

// Sub-triangles per side of each fan triangle in the SH projection: the midpoint rule on
// each (its exact solid angle times Y at its centre) errs by O((L h)^2) for band L and
// sub-triangles of angular size h, so the split is kSplitPerBandRadian (L + 1) times the
// triangle's angular size: about 1e-4 of the light's flux in any coefficient up to order 8.
constexpr double kSplitPerBandRadian = 8.0;
constexpr int kMaxSplit = 256;

// Solid angle of the spherical triangle of directions a, b, c (Van Oosterom & Strackee),
// signed: positive when a, b, c run counter-clockwise as seen from the centre (the
// orientation orientedPolygon gives), negative the other way round. In (-2 pi, 2 pi).
double signedTriangleSolidAngle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 x = glm::normalize(a), y = glm::normalize(b), z = glm::normalize(c);
  const double num = -glm::dot(x, glm::cross(y, z));
  const double den = 1.0 + glm::dot(x, y) + glm::dot(y, z) + glm::dot(z, x);
  return 2.0 * std::atan2(num, den);
}

// The signed fan of triangles (apex, p_i, p_i+1) over every edge. The fan's triangles add
// up to the polygon's inside plus a whole number of spheres, and no triangle holds the
// apex's antipode, so the sum is the solid angle A less 4 pi when the antipode is inside:
// A - 4 pi w(-apex), w the polygon's indicator (its winding number).
double signedFan(const std::vector<glm::dvec3>& p, const glm::dvec3& apex) {
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    sum += signedTriangleSolidAngle(apex, p[i], p[(i + 1) % p.size()]);
  return sum;
}

// The solid angle of the simple polygon on the left of its edges (counter-clockwise as
// seen from the centre), in (0, 4 pi): the fan from corner 0 (its first and last
// triangles empty) is A, or A - 4 pi when the corner's antipode is inside.
double orientedSolidAngle(const std::vector<glm::dvec3>& p) {
  const double fan = signedFan(p, p[0]);
  return fan > 0.0 ? fan : fan + 4.0 * std::numbers::pi;
}

}  // namespace

double triangleSolidAngle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return std::abs(signedTriangleSolidAngle(a, b, c));
}

glm::dvec3 newellNormal(const std::vector<glm::dvec3>& v) {
  glm::dvec3 n(0.0);
  for (std::size_t i = 0; i < v.size(); ++i) n += glm::cross(v[i], v[(i + 1) % v.size()]);
  return n;
}

std::vector<glm::dvec3> polygonAsSeenFrom(const Light& light, const glm::dvec3& probe) {
  if (light.type != LightType::Polygon || light.vertices.size() < 3) return {};
  if (!light.positioned) return light.vertices;
  std::vector<glm::dvec3> p;
  p.reserve(light.vertices.size());
  for (const glm::dvec3& v : light.vertices) p.push_back(v - probe);
  // One-sided: lit towards Newell's normal of the world-space corners.
  if (!(glm::dot(newellNormal(light.vertices), -p[0]) > 0.0)) return {};
  return p;
}

std::vector<glm::dvec3> orientedPolygon(const Light& light, const glm::dvec3& probe) {
  std::vector<glm::dvec3> p = polygonAsSeenFrom(light, probe);
  // A distant polygon is the smaller of the two regions its corners bound (lights.json
  // holds it within a hemisphere), whichever way they are listed.
  if (!light.positioned && orientedSolidAngle(p) > 2.0 * std::numbers::pi)
    std::reverse(p.begin(), p.end());
  return p;
}

double polygonIrradianceFactor(const std::vector<glm::dvec3>& p, const glm::dvec3& n) {
  // Sutherland-Hodgman against the half-space n . x >= 0.
  std::vector<glm::dvec3> c;
  c.reserve(p.size() + 2);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const glm::dvec3 &a = p[i], &b = p[(i + 1) % p.size()];
    const double da = glm::dot(n, a), db = glm::dot(n, b);
    if (da >= 0.0) c.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) c.push_back(a + (b - a) * (da / (da - db)));
  }
  if (c.size() < 3) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const glm::dvec3 a = glm::normalize(c[i]), b = glm::normalize(c[(i + 1) % c.size()]);
    const glm::dvec3 g = glm::cross(a, b);
    const double s = glm::length(g);
    if (s <= 0.0) continue;  // a zero-length edge (a corner on the horizon, repeated)
    sum += std::atan2(s, glm::dot(a, b)) * glm::dot(n, g) / s;
  }
  return 0.5 * std::abs(sum);
}

double polygonSolidAngle(const std::vector<glm::dvec3>& p) {
  double omega = 0.0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) omega += triangleSolidAngle(p[0], p[i], p[i + 1]);
  return omega;
}

bool insidePolygon(const std::vector<glm::dvec3>& p, const glm::dvec3& d) {
  if (p.size() < 3) return false;
  // The fan from -d is A - 4 pi when d is inside and A when it is not, and the solid angle
  // A lies in (0, 4 pi): the sign decides, with a margin of the smaller of A and 4 pi - A
  // (rounding is about 1e-15 of pi; a light of 0.01 degrees is 3e-8 sr). No reference
  // direction is needed, nor convexity: the corners' mean direction, a convex test's
  // natural reference, cancels under a polygon that fills the hemisphere.
  return signedFan(p, -d) < 0.0;
}

void addPolygonProjection(ShRgb& sh, const std::vector<glm::dvec3>& p, const glm::dvec3& radiance) {
  std::array<double, coefficientCount(kMaxOrder)> y{};
  const auto angle = [](const glm::dvec3& u, const glm::dvec3& v) {
    return std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v));
  };
  for (std::size_t t = 1; t + 1 < p.size(); ++t) {
    const double size = std::max({angle(p[0], p[t]), angle(p[t], p[t + 1]), angle(p[0], p[t + 1])});
    const int n =
        std::clamp(int(std::ceil(kSplitPerBandRadian * (sh.order + 1) * size)), 2, kMaxSplit);
    const glm::dvec3 a = p[0], e1 = (p[t] - a) / double(n), e2 = (p[t + 1] - a) / double(n);
    // The fan triangle (a, p_t, p_t+1) cut into n^2 sub-triangles on its plane: upright
    // ones (i, j), (i+1, j), (i, j+1) and inverted ones (i+1, j), (i+1, j+1), (i, j+1).
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        for (int flip = 0; flip < (i + j + 1 < n ? 2 : 1); ++flip) {
          const glm::dvec3 q0 = a + double(i + flip) * e1 + double(j) * e2;
          const glm::dvec3 q1 = flip ? a + double(i + 1) * e1 + double(j + 1) * e2
                                     : a + double(i + 1) * e1 + double(j) * e2;
          const glm::dvec3 q2 = a + double(i) * e1 + double(j + 1) * e2;
          const double omega = triangleSolidAngle(q0, q1, q2);
          evalBasis(sh.order,
                    glm::normalize(glm::normalize(q0) + glm::normalize(q1) + glm::normalize(q2)),
                    y);
          for (int k = 0; k < coefficientCount(sh.order); ++k)
            sh.coeffs[k] += radiance * (omega * y[k]);
        }
      }
  }
}

void setRectCorners(Light& light, const glm::dvec3& centre, const glm::dvec3& u,
                    const glm::dvec3& v) {
  light.type = LightType::Polygon;
  light.rect = true;
  light.rectAxes[0] = u;
  light.rectAxes[1] = v;
  light.vertices = {centre + u + v, centre - u + v, centre - u - v, centre + u - v};
  if (light.positioned) {
    light.position = centre;
    return;
  }
  light.direction = glm::normalize(centre);
  double radius = 0.0;
  for (const glm::dvec3& c : light.vertices)
    radius = std::max(
        radius, std::acos(std::clamp(glm::dot(light.direction, glm::normalize(c)), -1.0, 1.0)));
  light.angularRadius = radius;
}

}  // namespace envlight::sh
