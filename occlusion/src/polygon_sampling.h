// Points on a polygon light for the ray-traced reference (ray_reference.cpp): uniform by
// area on a plane, each with the weight that turns an average over them into the light's
// irradiance-weighted visibility. Private to occlusion/src.
//
// A positioned polygon is sampled on its own plane (area sampling); a distant one, whose
// corners are directions and whose edges are great arcs, on its gnomonic image, the plane
// tangent to the unit sphere at the corners' mean direction m, where great arcs are straight
// lines: q_i = p_i / (m . p_i). Either way a point x (a vector from the receiver) of area
// element dA subtends d(omega) = |N . x^| dA / |x|^2 (N the plane's unit normal), so the
// irradiance integral over the polygon, int V(w) max(0, n . w) d(omega), is the area
// average of V times
//   weight(x) = max(0, n . x^) |N . x^| / |x|^2,
// and the visibility sum(weight V) / sum(weight) estimates E_visible / E.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace envlight::sampling {

class PolygonSampler {
 public:
  // `corners`: the convex polygon as vectors from the receiver (sh::polygonAsSeenFrom);
  // `distant`: they are directions. valid() is false for a degenerate polygon, or a distant
  // one whose corners are not all within 90 degrees of their mean.
  PolygonSampler(const std::vector<glm::dvec3>& corners, bool distant) : q_(corners) {
    if (q_.size() < 3) return;
    if (distant) {
      glm::dvec3 m(0.0);
      for (const glm::dvec3& c : q_) m += glm::normalize(c);
      if (!(glm::length(m) > 0.0)) return;
      m = glm::normalize(m);
      for (glm::dvec3& c : q_) {
        const double along = glm::dot(m, c);
        if (!(along > 0.0)) return;
        c /= along;
      }
    }
    glm::dvec3 newell(0.0);
    for (std::size_t i = 0; i < q_.size(); ++i)
      newell += glm::cross(q_[i], q_[(i + 1) % q_.size()]);
    if (!(glm::length(newell) > 0.0)) return;
    normal_ = glm::normalize(newell);
    // The fan (q_0, q_t, q_t+1) and its cumulative areas, to pick a triangle by area.
    double total = 0.0;
    for (std::size_t t = 1; t + 1 < q_.size(); ++t) {
      total += 0.5 * glm::length(glm::cross(q_[t] - q_[0], q_[t + 1] - q_[0]));
      cumulative_.push_back(total);
    }
    valid_ = total > 0.0;
  }

  bool valid() const { return valid_; }

  // The point of u in [0, 1)^2, uniform by area: u.x picks the fan triangle (and is
  // stretched back to [0, 1) within it, keeping the stratification), then the square-root
  // map of (u.x, u.y) onto the triangle.
  glm::dvec3 point(glm::vec2 u) const {
    const double total = cumulative_.back();
    double x = double(u.x) * total, lo = 0.0;
    std::size_t t = 0;
    while (t + 1 < cumulative_.size() && x >= cumulative_[t]) lo = cumulative_[t++];
    const double span = cumulative_[t] - lo;
    x = span > 0.0 ? std::min((x - lo) / span, 1.0) : 0.0;
    const double s = std::sqrt(x), y = double(u.y);
    return (1.0 - s) * q_[0] + s * (1.0 - y) * q_[t + 1] + s * y * q_[t + 2];
  }

  // weight(x) above for the receiver's unit normal n (0 below its horizon).
  double weight(const glm::dvec3& x, const glm::dvec3& n) const {
    const double d2 = glm::dot(x, x);
    if (!(d2 > 0.0)) return 0.0;
    const glm::dvec3 w = x / std::sqrt(d2);
    return std::max(0.0, glm::dot(n, w)) * std::abs(glm::dot(normal_, w)) / d2;
  }

 private:
  std::vector<glm::dvec3> q_;
  std::vector<double> cumulative_;
  glm::dvec3 normal_{0.0};
  bool valid_ = false;
};

}  // namespace envlight::sampling
