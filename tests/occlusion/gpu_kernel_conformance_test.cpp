// Kernel conformance: every function of occlusion/shaders/kernel.glsl, evaluated by a
// compute probe (gpu_kernel_probe.comp.glsl) on llvmpipe (never skipped), against its C++
// twin in kernel.h / near_field.h, on grids that straddle every hand-over band and edge
// of the piecewise forms. The scene tests (gpu_occlusion_test) bound the whole pass to
// 1e-3; this holds each function to ~1e-5, so a kernel change that drifts shows here,
// named, before it is lost in a scene's sums.
//
// Adding a function: one case in the probe shader and one row in probes() (same id).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "envlight/gl/context.h"
#include "envlight/gl/program.h"
#include "envlight/occlusion/kernel.h"
#include "envlight/occlusion/near_field.h"
#include "occlusion/src/gpu_layout.h"
#include "occlusion/src/union_kernel.h"
#include "occlusion_tests_embedded.h"

namespace envlight {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// One evaluation: up to four vec4 arguments (the probe shader's a, b, c, d).
struct Sample {
  glm::vec4 a{0.0f}, b{0.0f}, c{0.0f}, d{0.0f};
};

// Per component: |gpu - cpu| <= absolute * scale(sample) + relative * |cpu| + spread,
// where spread is how far the C++ function itself moves when any one argument moves by
// kUlps float ulps (conditioning()). Where a function is well conditioned the spread is
// ~0 and the stated bound is the test; across a discontinuity (a disk's rim on the
// tangent plane, a triangle on the edge-on test) or an ill-conditioned form (acos near
// +-1 in the closed form at its containment and disjoint edges) the CPU cannot agree with
// itself at that distance either, and the GPU's different rounding is held to that. The
// test prints per function how many samples needed the spread and the largest.
struct Tolerance {
  float absolute = 0.0f, relative = 0.0f;
};

struct Probe {
  const char* name;
  unsigned id;  // the probe shader's case
  int components;
  Tolerance tolerance;
  std::vector<Sample> samples;
  glm::vec4 (*cpu)(const Sample&);
  float (*scale)(const Sample&) = nullptr;  // of the absolute bound; null: 1
};

std::vector<float> linspace(float lo, float hi, int n) {
  std::vector<float> v;
  for (int i = 0; i < n; ++i) v.push_back(lo + (hi - lo) * float(i) / float(n - 1));
  return v;
}
// x and its float neighbours: both sides of an edge at x. At 0 a tiny normal float stands
// for the neighbour: the GPU flushes denormals to 0 (and kernel.h's planarLens returns
// NaN for two equal caps 1 denormal apart, 2 g a1 underflowing to 0).
std::vector<float> around(float x) {
  if (x == 0.0f) return {0.0f, 1e-30f};
  return {std::nextafter(x, -1e30f), x, std::nextafter(x, 1e30f)};
}

// Two caps (radii a1, a2, both orders) at centre distances g across [|a1 - a2|, a1 + a2],
// past both ends, and on both sides of the containment and disjoint edges.
void addCapPair(std::vector<Sample>& s, float a1, float a2) {
  const float lo = std::abs(a1 - a2), hi = a1 + a2;
  std::vector<float> gs = linspace(lo - 0.05f * (hi - lo), hi + 0.05f * (hi - lo), 45);
  for (float e : {lo, hi})
    for (float g : around(e)) gs.push_back(g);
  for (float g : gs) {
    if (g < 0.0f) continue;
    s.push_back({glm::vec4(a1, a2, g, 0.0f)});
    s.push_back({glm::vec4(a2, a1, g, 0.0f)});
  }
}

// Where kernel.h's closed form for two caps (weighted in for a1 + a2 > 0.6 and small /
// large > 0.2) is within `reach` of its containment or disjoint edge: there its first
// angle is acos of nearly +-1, whose slope is infinite, so float rounding of the argument
// (1e-7) moves it by sqrt(2e-7) ~ 5e-4.
bool nearClosedFormEdge(const Sample& x, float reach = 1e-4f) {
  const float a1 = x.a.x, a2 = x.a.y, g = x.a.z;
  const bool closed = a1 + a2 > 0.6f && std::min(a1, a2) > 0.2f * std::max(a1, a2);
  return closed && g < a1 + a2 + reach && g > std::abs(a1 - a2) - reach &&
         (g - std::abs(a1 - a2) < reach || a1 + a2 - g < reach);
}

std::vector<Sample> capIntersectionGrid(bool edges) {
  std::vector<Sample> s;
  // Segment to pair: small / large across [0.2, 0.25] (and its ends exactly).
  std::vector<float> ratios = linspace(0.15f, 0.3f, 25);
  for (float e : {0.2f, 0.25f})
    for (float r : around(e)) ratios.push_back(r);
  for (float large : {0.05f, 0.3f, 0.7f, 1.2f, 2.0f})
    for (float ratio : ratios) addCapPair(s, ratio * large, large);
  // Lens to closed form: a1 + a2 across [0.6, 0.8], at several ratios.
  std::vector<float> sums = linspace(0.5f, 0.9f, 41);
  for (float e : {0.6f, 0.8f})
    for (float x : around(e)) sums.push_back(x);
  for (float ratio : {0.3f, 0.5f, 0.75f, 1.0f})
    for (float sum : sums) addCapPair(s, sum * ratio / (1.0f + ratio), sum / (1.0f + ratio));
  // Wide caps, to beyond a hemisphere (a cell's bound, a near occluder).
  for (float a1 : {0.9f, 1.6f, 2.6f})
    for (float a2 : {0.4f, 1.2f, 2.0f}) addCapPair(s, a1, a2);
  // Tiny caps: a distant occluder, the cone query's 0.25 degree floor.
  for (float a1 : {1e-4f, 4.4e-3f})
    for (float a2 : {4.4e-3f, 0.02f, 0.3f}) addCapPair(s, a1, a2);
  std::erase_if(s, [&](const Sample& x) { return nearClosedFormEdge(x) != edges; });
  return s;
}

// The lens band's caps strictly inside each other's reach (where the forms are used).
std::vector<Sample> lensBandGrid(float lo, float hi) {
  std::vector<Sample> s;
  for (float ratio : {0.2f, 0.3f, 0.5f, 0.75f, 1.0f})
    for (float sum : linspace(lo, hi, 21)) {
      const float a1 = sum * ratio / (1.0f + ratio), a2 = sum / (1.0f + ratio);
      for (float t : linspace(0.02f, 0.98f, 25)) {
        const float g = std::abs(a1 - a2) + t * (sum - std::abs(a1 - a2));
        s.push_back({glm::vec4(a1, a2, g, 0.0f)});
      }
    }
  return s;
}

std::vector<Sample> unitIntervalGrid() {  // [-1.2, 1.2], and both sides of -1, 0, 1
  std::vector<Sample> s;
  std::vector<float> xs = linspace(-1.2f, 1.2f, 241);
  for (float e : {-1.0f, 0.0f, 1.0f})
    for (float x : around(e)) xs.push_back(x);
  for (float x : xs) s.push_back({glm::vec4(x, 0.0f, 0.0f, 0.0f)});
  return s;
}

// quadConeCoverage: edge distances across the soft edge, sample cosines across the ramp
// past the cone's edge, for narrow, wide and hemisphere-wide (cos -1) cones.
std::vector<Sample> quadConeGrid() {
  std::vector<Sample> s;
  for (float cs : {0.999f, 0.99f, 0.5f, 0.0f, -1.0f}) {
    const float ss = std::sqrt(std::max(0.0f, 1.0f - cs * cs));
    const float edge = cs - ss * 1e-3f, inner = cs - ss * 5e-4f;  // 1 and 0.5 kQuadEdgeWidth
    for (float c : {edge - 1e-3f, edge - 1e-6f, edge, 0.5f * (edge + inner), inner, inner + 1e-6f,
                    cs, edge + 1e-3f, 1.0f})
      for (float e : {-2e-3f, -2e-4f, 0.0f, 2e-4f, 2e-3f})
        s.push_back({glm::vec4(e, std::min(c, 1.0f), cs, ss)});
  }
  return s;
}

std::vector<Sample> fractionAbovePlaneGrid() {
  std::vector<Sample> s;
  for (float reach : {1e-6f, 1e-3f, 0.1f, 1.0f, 30.0f}) {
    std::vector<float> ts = linspace(-1.3f, 1.3f, 53);
    for (float e : {-1.0f, 1.0f})
      for (float t : around(e)) ts.push_back(t);
    for (float t : ts) s.push_back({glm::vec4(t * reach, reach, 0.0f, 0.0f)});
  }
  for (float h : {-1.0f, 0.0f, 1e-30f, 1.0f})
    s.push_back({glm::vec4(h, 0.0f, 0.0f, 0.0f)});  // an edge-on disk
  return s;
}

// A receiver at the origin facing +Z (and the same scene turned, off the axes) and a disk of
// radius 0.1 at (x, 0, h), tilted by beta about Y, facing either way: across the tangent
// plane (the disk partly below it: fractionAbovePlane's edges), across the rim of the
// sub-disk near field (the receiver's foot on the disk's plane at distance r from its
// centre), on the disk's axis, and degenerate (at the receiver, no area); both solid
// angles (step 1, Bunnell's).
std::vector<Sample> viewDiskGrid() {
  std::vector<Sample> s;
  const float r = 0.1f, area = kPi * r * r;
  const glm::mat4 turn =
      glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
  std::vector<float> xs = linspace(-0.25f, 0.25f, 21);
  for (float e : {-r, r})
    for (float d : {-1e-4f, -1e-6f, 0.0f, 1e-6f, 1e-4f}) xs.push_back(e + d);
  const std::vector<float> heights = {-0.12f, -0.08f, -0.05f, -0.02f, -1e-3f, -1e-6f, 0.0f,
                                      1e-6f,  1e-3f,  0.02f,  0.05f,  0.1f,   0.2f,   0.3f};
  for (bool turned : {false, true})
    for (float beta : {0.0f, 30.0f, 60.0f, 85.0f, 90.0f})
      for (float facing : {1.0f, -1.0f})
        for (float bunnell : {0.0f, 1.0f})
          for (float x : xs) {
            // And across the tangent plane's edges: the tilted disk's rim touching it.
            const float b = glm::radians(beta), reach = r * std::sin(b);
            std::vector<float> hs = heights;
            for (float e : {-reach, reach})
              for (float f : {0.999f, 1.0f, 1.001f}) hs.push_back(e * f);
            for (float h : hs) {
              glm::vec3 n(0.0f, 0.0f, 1.0f), c(x, 0.0f, h),
                  m = facing * glm::vec3(std::sin(b), 0.0f, std::cos(b));
              if (turned) {
                n = glm::vec3(turn * glm::vec4(n, 0.0f));
                c = glm::vec3(turn * glm::vec4(c, 0.0f));
                m = glm::vec3(turn * glm::vec4(m, 0.0f));
              }
              s.push_back({glm::vec4(0.0f, 0.0f, 0.0f, area), glm::vec4(n, 0.0f),
                           glm::vec4(c, 0.0f), glm::vec4(m, bunnell)});
            }
          }
  const glm::vec4 up(0.0f, 0.0f, 1.0f, 0.0f);
  s.push_back({glm::vec4(0.0f, 0.0f, 0.0f, area), up, glm::vec4(0.0f), up});  // at the receiver
  s.push_back({glm::vec4(0.0f), up, glm::vec4(0.0f, 0.0f, 1.0f, 0.0f), up});  // no area
  s.push_back({glm::vec4(0.0f, 0.0f, 0.0f, area), up, glm::vec4(0.0f, 0.0f, 0.5f, 0.0f),
               -up});  // on the axis
  return s;
}

// Triangles of corners (relative to the receiver) from a lattice of `heights` about the
// plane z = 0 (on it, across it), and near ones subtending almost a hemisphere, far small
// ones. `normals`: the clipping planes' (probe 8).
std::vector<Sample> triangleGrid(const std::vector<glm::vec3>& normals,
                                 const std::vector<float>& heights) {
  std::vector<glm::vec3> points;
  for (float x : {-1.0f, 0.3f, 1.0f})
    for (float y : {-0.5f, 0.8f})
      for (float z : heights) points.push_back({x, y, z});
  std::vector<Sample> s;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j)
      for (std::size_t k = j + 1; k < points.size(); ++k)
        for (const glm::vec3& n : normals) {
          s.push_back({glm::vec4(points[i], 0.0f), glm::vec4(points[j], 0.0f),
                       glm::vec4(points[k], 0.0f), glm::vec4(n, 0.0f)});
        }
  // Nearly a hemisphere: the receiver just above a large triangle; far and tiny.
  for (float d : {1e-3f, 1e-2f, 0.1f, 1.0f}) {
    s.push_back({glm::vec4(-1.0f, -1.0f, d, 0.0f), glm::vec4(1.0f, -1.0f, d, 0.0f),
                 glm::vec4(0.0f, 1.0f, d, 0.0f), glm::vec4(normals[0], 0.0f)});
    s.push_back({glm::vec4(30.0f, 0.0f, 1.0f, 0.0f), glm::vec4(30.0f, 1e-2f, 1.0f, 0.0f),
                 glm::vec4(30.0f, 0.0f, 1.0f + d, 0.0f), glm::vec4(normals[0], 0.0f)});
  }
  return s;
}

std::vector<Sample> solidAngleGrid() {  // 0 to beyond 4 pi, log-spaced below 1, and negative
  std::vector<Sample> s;
  for (float e = -10.0f; e <= 0.0f; e += 0.25f)
    s.push_back({glm::vec4(std::pow(10.0f, e), 0.0f, 0.0f, 0.0f)});
  for (float w : linspace(1.0f, 4.0f * kPi, 60)) s.push_back({glm::vec4(w, 0.0f, 0.0f, 0.0f)});
  for (float w : {-1.0f, 0.0f, std::nextafter(4.0f * kPi, 100.0f), 20.0f})
    s.push_back({glm::vec4(w, 0.0f, 0.0f, 0.0f)});
  return s;
}

std::vector<Sample> capRadiusGrid() {  // 1e-6 to pi
  std::vector<Sample> s;
  for (float e = -6.0f; e <= 0.0f; e += 0.25f)
    s.push_back({glm::vec4(std::pow(10.0f, e), 0.0f, 0.0f, 0.0f)});
  for (float a : linspace(1.0f, kPi, 40)) s.push_back({glm::vec4(a, 0.0f, 0.0f, 0.0f)});
  return s;
}

std::vector<Sample> anglePairGrid() {  // unit vectors 1e-5 to pi apart, off the axes
  std::vector<Sample> s;
  const glm::vec3 a = glm::normalize(glm::vec3(0.3f, -0.5f, 0.8f));
  const glm::vec3 axis = glm::normalize(glm::cross(a, glm::vec3(0.0f, 0.0f, 1.0f)));
  std::vector<float> angles;
  for (float e = -5.0f; e <= 0.0f; e += 0.25f) angles.push_back(std::pow(10.0f, e));
  for (float t : linspace(1.0f, kPi, 30)) angles.push_back(t);
  for (float t : angles) {
    const glm::vec3 b = glm::vec3(glm::rotate(glm::mat4(1.0f), t, axis) * glm::vec4(a, 0.0f));
    s.push_back({glm::vec4(a, 0.0f), glm::vec4(b, 0.0f)});
  }
  return s;
}

std::vector<Sample> atan2Grid() {  // y >= 0 (the kernel's use), every x, over many scales
  std::vector<Sample> s;
  for (float scale : {1e-20f, 1e-3f, 1.0f, 1e20f})
    for (float t : linspace(0.0f, kPi, 181)) {
      s.push_back({glm::vec4(scale * std::abs(std::sin(t)), scale * std::cos(t), 0.0f, 0.0f)});
    }
  for (float t : {1e-7f, 1e-5f, 0.41421356f}) {
    for (float y : around(t))
      s.push_back({glm::vec4(y, 1.0f, 0.0f, 0.0f)});  // tiny angles; the reduction's edge
  }
  return s;
}

glm::vec4 scalar(float x) {
  return glm::vec4(x, 0.0f, 0.0f, 0.0f);
}
glm::vec3 xyz(const glm::vec4& v) {
  return glm::vec3(v);
}

// capSubCoverage across its ramp (x from below cos(a + b) to above cos(a - b)) for caps
// from far smaller than the sub-direction to beyond a hemisphere.
std::vector<Sample> capSubCoverageGrid() {
  std::vector<Sample> v;
  for (float yb : {1e-3f, 1e-2f, 5e-2f}) {
    const float sb = std::sqrt(yb * (2.0f - yb)), cb = 1.0f - yb;
    for (float ya : {1e-6f, 1e-4f, 1e-3f, 1e-2f, 0.1f, 0.5f, 1.0f, 1.9f}) {
      const float sa = union_kernel::capSine(2.0f * kPi * ya), ca = 1.0f - ya;
      const float lo = ca * cb - sa * sb, hi = ca * cb + sa * sb;
      for (float t : linspace(-0.2f, 1.2f, 29)) {
        const float x = std::clamp(lo + t * (hi - lo), -1.0f, 1.0f);
        v.push_back({{x, ya, sa, yb}, {sb, 0.0f, 0.0f, 0.0f}});
      }
    }
  }
  return v;
}

std::vector<Sample> scalarGrid(std::vector<float> xs) {
  std::vector<Sample> v;
  for (float x : xs) v.push_back({{x, 0.0f, 0.0f, 0.0f}});
  return v;
}

const std::vector<Probe>& probes() {
  static const std::vector<Probe> table = [] {
    const std::vector<glm::vec3> clipNormals = {{0.0f, 0.0f, 1.0f},
                                                glm::normalize(glm::vec3(0.3f, -0.2f, 1.0f))};
    // Heights 1e-6 off the plane put triangles through (nearly) the receiver on both sides
    // of triangleSolidAngle's edge-on test (|triple| > 1e-6 |a||b||c|), where it jumps from
    // 0 to up to 2 pi by design (near_field.h); exact corners land on the same side on CPU
    // and GPU. A clipped triangle's corners are interpolated, rounded differently, and a
    // fan triangle can land on the test's other side: the clip is probed clear of it.
    const std::vector<float> heights = {-0.4f, -1e-6f, 0.0f, 1e-6f, 0.2f, 1.0f},
                             clear = {-0.4f, 0.0f, 0.2f, 1.0f};
    // The cap forms' natural scale is the smaller cap's solid angle: a cell's coverage
    // divides by it.
    auto smallCap = [](const Sample& s) { return kernel::capSolidAngle(std::min(s.a.x, s.a.y)); };
    return std::vector<Probe>{
        // The forms sum and subtract angles from acos (the GPU's from kernel.glsl's atan2,
        // a few ulps): the segment and the lens agree to ~1e-6 of the smaller cap; the
        // closed form subtracts three angles of up to pi, measured to 6e-5 of it.
        {"capIntersection",
         0,
         1,
         {1e-4f, 0.0f},
         capIntersectionGrid(false),
         [](const Sample& s) { return scalar(kernel::capIntersection(s.a.x, s.a.y, s.a.z)); },
         smallCap},
        // The closed form within 1e-4 of containment or disjointness (nearClosedFormEdge):
        // measured 1.6e-2 of the smaller cap (0.162 and 0.7 at 1e-8 from containment, in the
        // segment band's blend), the CPU's own rounding as much as the GPU's. A known
        // weakness of kernel.h's closed form, bounded here so it cannot grow unseen.
        {"capIntersection, closed form at its edges",
         0,
         1,
         {2e-2f, 0.0f},
         capIntersectionGrid(true),
         [](const Sample& s) { return scalar(kernel::capIntersection(s.a.x, s.a.y, s.a.z)); },
         smallCap},
        {"planarLens",
         1,
         1,
         {1e-5f, 0.0f},
         lensBandGrid(1e-3f, 0.8f),
         [](const Sample& s) {
           const float small = std::min(s.a.x, s.a.y);
           return scalar(
               kernel::planarLens(s.a.x, s.a.y, s.a.z, small, kernel::capSolidAngle(small)));
         },
         smallCap},
        {"capPairClosedForm",
         2,
         1,
         {1e-4f, 0.0f},
         lensBandGrid(0.8f, 3.0f),
         [](const Sample& s) {
           return scalar(kernel::capPairClosedForm(s.a.x, s.a.y, s.a.z,
                                                   kernel::capSolidAngle(std::min(s.a.x, s.a.y))));
         },
         smallCap},
        // Fractions in [0, 1] from one acos: absolute.
        {"circularSegmentFraction",
         3,
         1,
         {2e-6f, 0.0f},
         unitIntervalGrid(),
         [](const Sample& s) { return scalar(kernel::circularSegmentFraction(s.a.x)); }},
        {"fractionAbovePlane",
         4,
         1,
         {2e-6f, 0.0f},
         fractionAbovePlaneGrid(),
         [](const Sample& s) { return scalar(kernel::fractionAbovePlane(s.a.x, s.a.y)); }},
        // Direction (unit, absolute) and cap radius (relative: far disks' caps are tiny)
        // from sqrt, normalize and one asin; the sub-disk blend is continuous.
        {"viewDisk",
         5,
         4,
         {1e-5f, 1e-5f},
         viewDiskGrid(),
         [](const Sample& s) {
           const kernel::DiskView v =
               kernel::viewDisk(xyz(s.a), xyz(s.b), xyz(s.c), xyz(s.d), s.a.w, s.d.w > 0.0f);
           return v.visible ? glm::vec4(v.direction, v.capRadius) : glm::vec4(0.0f);
         }},
        // Solid angles up to 2 pi from the accurate atan2; edge-on triangles near the 1e-6
        // test subtend ~1e-6 at most, which the absolute bound covers on either side of it.
        {"triangleSolidAngle",
         6,
         1,
         {1e-5f, 1e-5f},
         triangleGrid({clipNormals[0]}, heights),
         [](const Sample& s) {
           return scalar(near_field::triangleSolidAngle(xyz(s.a), xyz(s.b), xyz(s.c)));
         }},
        {"triangleMeanVector",
         7,
         3,
         {1e-5f, 1e-5f},
         triangleGrid({clipNormals[0]}, heights),
         [](const Sample& s) {
           return glm::vec4(near_field::triangleMeanVector(xyz(s.a), xyz(s.b), xyz(s.c)), 0.0f);
         }},
        {"addClippedTriangle",
         8,
         4,
         {1e-5f, 1e-5f},
         triangleGrid(clipNormals, clear),
         [](const Sample& s) {
           near_field::Subtended out;
           near_field::addClippedTriangle(xyz(s.a), xyz(s.b), xyz(s.c), xyz(s.d), out);
           return glm::vec4(out.mean, out.omega);
         }},
        // Closed forms of one asin or sin: relative (tiny caps), plus rounding near 0.
        {"capRadius",
         9,
         1,
         {1e-7f, 4e-6f},
         solidAngleGrid(),
         [](const Sample& s) { return scalar(kernel::capRadius(s.a.x)); }},
        {"capSolidAngle",
         10,
         1,
         {1e-7f, 4e-6f},
         capRadiusGrid(),
         [](const Sample& s) { return scalar(kernel::capSolidAngle(s.a.x)); }},
        {"angleBetween",
         11,
         1,
         {1e-7f, 4e-6f},
         anglePairGrid(),
         [](const Sample& s) { return scalar(kernel::angleBetween(xyz(s.a), xyz(s.b))); }},
        // kernel.glsl's acos / asin from atan against the C library's, which kernel.h uses.
        {"acosAccurate, asinAccurate",
         12,
         2,
         {2e-6f, 2e-6f},
         unitIntervalGrid(),
         [](const Sample& s) {
           const float x = std::clamp(s.a.x, -1.0f, 1.0f);
           return glm::vec4(std::acos(x), std::asin(x), 0.0f, 0.0f);
         }},
        {"atan2Accurate",
         13,
         1,
         {0.0f, 1e-6f},
         atan2Grid(),
         [](const Sample& s) { return scalar(std::atan2(s.a.x, s.a.y)); }},
        // The union kernel's shared formulas (union_coverage.glsl): one source, so only the
        // compilers' rounding differs; a coverage is at most 1.
        {"capSubCoverage",
         14,
         1,
         {1e-5f, 0.0f},
         capSubCoverageGrid(),
         [](const Sample& s) {
           return scalar(union_kernel::capSubCoverage(s.a.x, s.a.y, s.a.z, s.a.w, s.b.x));
         }},
        {"quadSubCoverage",
         15,
         1,
         {1e-5f, 0.0f},
         scalarGrid(linspace(-2e-3f, 2e-3f, 41)),
         [](const Sample& s) { return scalar(union_kernel::quadSubCoverage(s.a.x)); }},
        {"quadConeCoverage",
         17,
         1,
         {1e-5f, 0.0f},
         quadConeGrid(),
         [](const Sample& s) {
           return scalar(union_kernel::quadConeCoverage(s.a.x, s.a.y, s.a.z, s.a.w));
         }},
        {"capSine",
         16,
         1,
         {0.0f, 1e-6f},
         scalarGrid({1e-8f, 1e-6f, 1e-4f, 1e-2f, 0.1f, 1.0f, 2.0f * kPi, 3.0f * kPi, 4.0f * kPi}),
         [](const Sample& s) { return scalar(union_kernel::capSine(s.a.x)); }},
    };
  }();
  return table;
}

// Input rounding the GPU may differ by: its dot, sqrt, sin and cos round differently and
// it fuses multiply-adds, a few ulps of each argument.
constexpr float kUlps = 8.0f;

glm::vec4 conditioning(const Probe& p, const Sample& s) {
  const glm::vec4 base = p.cpu(s);
  glm::vec4 spread(0.0f);
  for (int v = 0; v < 4; ++v)
    for (int c = 0; c < 4; ++c)
      for (float sign : {-1.0f, 1.0f}) {
        Sample t = s;
        glm::vec4* args[4] = {&t.a, &t.b, &t.c, &t.d};
        float& x = (*args[v])[c];
        if (x == 0.0f) continue;
        x *= 1.0f + sign * kUlps * std::ldexp(1.0f, -24);
        spread = glm::max(spread, glm::abs(p.cpu(t) - base));
      }
  return spread;
}

std::vector<glm::vec4> runProbe(GLuint program, const Probe& p) {
  std::vector<glm::vec4> args;
  for (const Sample& s : p.samples) args.insert(args.end(), {s.a, s.b, s.c, s.d});
  gl::Buffer in, out;
  gpu::upload(in, args);
  gpu::allocate<glm::vec4>(out, p.samples.size());
  glProgramUniform1ui(program, glGetUniformLocation(program, "sampleCount"),
                      GLuint(p.samples.size()));
  glProgramUniform1ui(program, glGetUniformLocation(program, "probe"), p.id);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, in);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, out);
  glUseProgram(program);
  glDispatchCompute(GLuint((p.samples.size() + 63) / 64), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glUseProgram(0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << p.name;
  return gl::readBuffer<glm::vec4>(out, p.samples.size());
}

std::string describe(const Sample& s) {
  std::ostringstream o;
  o.precision(9);
  for (const glm::vec4& v : {s.a, s.b, s.c, s.d})
    o << " (" << v.x << ", " << v.y << ", " << v.z << ", " << v.w << ")";
  return o.str();
}

TEST(GpuKernelConformance, EveryKernelFunctionEqualsItsCppTwinAcrossItsBands) {
  auto context = gl::createHeadlessContext();
  const gl::Program program =
      gl::linkProgram({{GL_COMPUTE_SHADER, gpu::withIncludes(test_shaders::gpu_kernel_probe_comp),
                        "gpu_kernel_probe.comp.glsl"}});
  // ENVLIGHT_PROBE_DEBUG=<a probe's name> lists its every sample past the bound.
  const char* debug = std::getenv("ENVLIGHT_PROBE_DEBUG");
  for (const Probe& p : probes()) {
    ASSERT_FALSE(p.samples.empty()) << p.name;
    const std::vector<glm::vec4> gpu = runProbe(program, p);
    float worst = 0.0f, worstStated = 0.0f,
          worstSpread = 0.0f;  // error over bound; over the stated part
    std::size_t at = 0, spreadAt = 0, needed = 0;
    int component = 0;
    for (std::size_t i = 0; i < p.samples.size(); ++i) {
      const glm::vec4 cpu = p.cpu(p.samples[i]);
      const float scale = p.scale ? p.scale(p.samples[i]) : 1.0f;
      glm::vec4 spread(0.0f);
      bool computed = false, neededHere = false;
      for (int c = 0; c < p.components; ++c) {
        const float stated = p.tolerance.absolute * scale + p.tolerance.relative * std::abs(cpu[c]);
        const float err = std::abs(gpu[i][c] - cpu[c]);
        if (!(err <= stated) && !computed) spread = conditioning(p, p.samples[i]), computed = true;
        const float bound = stated + spread[c];
        const float ratio = std::isnan(err) ? 1e30f
                            : err == 0.0f   ? 0.0f
                            : bound > 0.0f  ? err / bound
                                            : 1e30f;
        if (ratio > worst) worst = ratio, at = i, component = c;
        if (debug && ratio > 1.0f && p.name == std::string_view(debug)) {
          std::printf("  component %d gpu %.7g cpu %.7g: %.3g of the bound (spread %.3g) at%s\n", c,
                      double(gpu[i][c]), double(cpu[c]), double(ratio), double(spread[c]),
                      describe(p.samples[i]).c_str());
        }
        if (!(err <= stated)) {
          neededHere = true;
          worstStated =
              std::max(worstStated, std::isnan(err) ? 1e30f : err / std::max(stated, 1e-30f));
          if (spread[c] > worstSpread) worstSpread = spread[c], spreadAt = i;
        }
      }
      needed += neededHere ? 1 : 0;
    }
    const glm::vec4 cpu = p.cpu(p.samples[at]);
    EXPECT_LE(worst, 1.0f) << p.name << ": component " << component << " gpu " << gpu[at][component]
                           << " cpu " << cpu[component] << " at" << describe(p.samples[at]);
    std::printf(
        "%-26s %6zu samples: worst %.2g of the bound; %zu past the stated one (worst %.3g x), by "
        "the C++'s own "
        "spread up to %.3g%s\n",
        p.name, p.samples.size(), double(worst), needed, double(worstStated), double(worstSpread),
        needed ? (" at" + describe(p.samples[spreadAt])).c_str() : "");
  }
}

}  // namespace
}  // namespace envlight
