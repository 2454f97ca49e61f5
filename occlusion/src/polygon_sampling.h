// Directions towards a polygon light for the ray-traced reference (ray_reference.cpp):
// uniform in solid angle over the polygon as the receiver sees it. Private to occlusion/src.
//
// The convex polygon (corners p_i as vectors from the receiver; a distant one's are
// directions, its edges great arcs) is the fan of spherical triangles (p_0, p_t, p_t+1);
// u.x picks one in proportion to its solid angle (Van Oosterom & Strackee 1983) and
// (u.x stretched back to [0, 1), u.y) is mapped to a direction uniform in it by Arvo's
// method (J. Arvo 1995, "Stratified sampling of spherical triangles", SIGGRAPH, fig. 3),
// in double. Uniform in solid angle, each ray counts with max(0, n . w): the average of
// V weighted so is E_visible / E. Sampling by area instead starves the part of a large,
// near light that the receiver sees most of: under a 2000 x 2000 rect 1 unit up, almost
// every point falls beyond 80 degrees.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "envlight/sh/polygon_light.h"

namespace envlight::sampling {

class PolygonSampler {
 public:
  // valid() is false for fewer than three corners or a polygon of no solid angle.
  explicit PolygonSampler(const std::vector<glm::dvec3>& corners) {
    if (corners.size() < 3) return;
    for (const glm::dvec3& c : corners) {
      if (!(glm::length(c) > 0.0)) return;
      w_.push_back(glm::normalize(c));
    }
    double total = 0.0;
    for (std::size_t t = 1; t + 1 < w_.size(); ++t) {
      total += sh::triangleSolidAngle(w_[0], w_[t], w_[t + 1]);
      cumulative_.push_back(total);
    }
    valid_ = total > 0.0;
  }

  bool valid() const { return valid_; }
  double solidAngle() const { return cumulative_.back(); }

  // The unit direction of u in [0, 1)^2.
  glm::dvec3 direction(glm::vec2 u) const {
    const double total = cumulative_.back();
    double x = double(u.x) * total, lo = 0.0;
    std::size_t t = 0;
    while (t + 1 < cumulative_.size() && x >= cumulative_[t]) lo = cumulative_[t++];
    const double area = cumulative_[t] - lo;
    x = area > 0.0 ? std::clamp((x - lo) / area, 0.0, 1.0) : 0.0;
    return arvo(w_[0], w_[t + 1], w_[t + 2], area, x, double(u.y));
  }

 private:
  // The unit component of v orthogonal to unit a (v itself when it is a's multiple: unused).
  static glm::dvec3 orthogonal(const glm::dvec3& v, const glm::dvec3& a) {
    const glm::dvec3 o = v - glm::dot(v, a) * a;
    const double length = glm::length(o);
    return length > 0.0 ? o / length : o;
  }

  // Arvo's map of (u1, u2) to the spherical triangle (a, b, c) of solid angle `area`: the
  // sub-triangle (a, b, c') of area u1 * area, then a point on the arc b c' by u2.
  static glm::dvec3 arvo(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, double area,
                         double u1, double u2) {
    // The triangle's angle at a, between the great circles a b and a c.
    const glm::dvec3 nb = glm::cross(a, b), nc = glm::cross(a, c);
    const double alpha = std::atan2(glm::length(glm::cross(nb, nc)), glm::dot(nb, nc));
    const double sub = u1 * area;
    const double s = std::sin(sub - alpha), t = std::cos(sub - alpha);
    const double u = t - std::cos(alpha);
    const double v = s + std::sin(alpha) * glm::dot(a, b);
    const double den = (v * s + u * t) * std::sin(alpha);
    const double q =
        den != 0.0 ? std::clamp(((v * t - u * s) * std::cos(alpha) - v) / den, -1.0, 1.0) : 1.0;
    const glm::dvec3 cSub = q * a + std::sqrt(std::max(0.0, 1.0 - q * q)) * orthogonal(c, a);
    const double z = 1.0 - u2 * (1.0 - glm::dot(cSub, b));
    return glm::normalize(z * b + std::sqrt(std::max(0.0, 1.0 - z * z)) * orthogonal(cSub, b));
  }

  std::vector<glm::dvec3> w_;
  std::vector<double> cumulative_;
  bool valid_ = false;
};

}  // namespace envlight::sampling
