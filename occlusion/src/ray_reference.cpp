#include "envlight/occlusion/ray_reference.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <numbers>

#include <embree3/rtcore.h>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/core/stopwatch.h"
#include "envlight/occlusion/mesh.h"
#include "envlight/sh/polygon_light.h"
#include "polygon_sampling.h"
#include "stratified_sampling.h"

namespace envlight {

// ---------------------------------------------------------------------------------------
// RayScene

// What the file-local helpers below see of RayScene::Impl (a private type).
namespace ray_detail {
struct EmbreeState {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  float radius = 0.0f;
  std::size_t triangles = 0;
  // The first message Embree's error callback reported (rtcSetDeviceErrorFunction: it
  // may be called from any thread, hence the mutex).
  std::mutex mutex;
  std::string message;

  EmbreeState() = default;
  EmbreeState(const EmbreeState&) = delete;
  EmbreeState& operator=(const EmbreeState&) = delete;
  ~EmbreeState() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};
}  // namespace ray_detail

struct RayScene::Impl : ray_detail::EmbreeState {};

struct RaySceneAccess {
  static const ray_detail::EmbreeState& get(const RayScene& s) { return *s.impl_; }
};

namespace {

const char* errorName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_UNKNOWN:
      return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
  }
  return "error";
}

void onEmbreeError(void* user, RTCError code, const char* str) {
  auto* impl = static_cast<ray_detail::EmbreeState*>(user);
  std::lock_guard<std::mutex> lock(impl->mutex);
  if (impl->message.empty()) {
    impl->message = std::string(errorName(code)) + (str && *str ? std::string(": ") + str : "");
  }
}

// rtcGetDeviceError returns (and clears) the first error of this thread on the device.
void checkDevice(ray_detail::EmbreeState& impl, const char* call) {
  const RTCError code = rtcGetDeviceError(impl.device);
  if (code == RTC_ERROR_NONE) return;
  std::string detail;
  {
    std::lock_guard<std::mutex> lock(impl.mutex);
    detail = impl.message.empty() ? std::string(errorName(code)) : impl.message;
  }
  throwRuntimeError("Embree", std::string(call) + " failed: " + detail);
}

// Releases a geometry that was not (yet) handed to the scene when construction throws.
struct GeometryGuard {
  RTCGeometry geometry = nullptr;
  ~GeometryGuard() {
    if (geometry) rtcReleaseGeometry(geometry);
  }
};

}  // namespace

RayScene::RayScene(const std::vector<glm::vec3>& positions,
                   const std::vector<glm::uvec3>& triangles, const std::string& embreeConfig)
    : impl_(std::make_unique<Impl>()) {
  for (const glm::vec3& p : positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throwUsageError("RayScene", "a vertex position is not finite");
    }
  }
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const glm::uvec3& tri = triangles[t];
    if (std::max({tri.x, tri.y, tri.z}) >= positions.size()) {
      throwUsageError("RayScene", "triangle " + std::to_string(t) +
                                      " indexes a vertex out of range (" +
                                      std::to_string(positions.size()) + " vertices)");
    }
  }
  impl_->radius = computeBounds(positions).radius();
  impl_->triangles = triangles.size();

  impl_->device = rtcNewDevice(embreeConfig.empty() ? nullptr : embreeConfig.c_str());
  if (!impl_->device) {
    // A failed rtcNewDevice returns NULL; its error code is read with a NULL device.
    throwRuntimeError("Embree", std::string("rtcNewDevice(\"") + embreeConfig +
                                    "\") failed: " + errorName(rtcGetDeviceError(nullptr)));
  }
  rtcSetDeviceErrorFunction(impl_->device, onEmbreeError,
                            static_cast<ray_detail::EmbreeState*>(impl_.get()));

  impl_->scene = rtcNewScene(impl_->device);
  checkDevice(*impl_, "rtcNewScene");
  // Robust traversal: no rays slipping through the shared edges of neighbouring triangles
  // (rtcSetSceneFlags(3)); high build quality: the tree is built once and traced a lot.
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
  checkDevice(*impl_, "rtcSetSceneFlags");

  if (!triangles.empty()) {
    GeometryGuard guard{rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE)};
    checkDevice(*impl_, "rtcNewGeometry");
    rtcSetGeometryBuildQuality(guard.geometry, RTC_BUILD_QUALITY_HIGH);
    // Embree owns and pads these buffers (rtcSetNewGeometryBuffer(3)).
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(guard.geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), positions.size()));
    checkDevice(*impl_, "rtcSetNewGeometryBuffer(vertex)");
    auto* indices = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(guard.geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), triangles.size()));
    checkDevice(*impl_, "rtcSetNewGeometryBuffer(index)");
    if (!vertices || !indices) throwRuntimeError("Embree", "rtcSetNewGeometryBuffer returned null");
    for (std::size_t i = 0; i < positions.size(); ++i) {
      vertices[3 * i + 0] = positions[i].x;
      vertices[3 * i + 1] = positions[i].y;
      vertices[3 * i + 2] = positions[i].z;
    }
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      indices[3 * t + 0] = triangles[t].x;
      indices[3 * t + 1] = triangles[t].y;
      indices[3 * t + 2] = triangles[t].z;
    }
    rtcCommitGeometry(guard.geometry);
    checkDevice(*impl_, "rtcCommitGeometry");
    rtcAttachGeometry(impl_->scene, guard.geometry);
    checkDevice(*impl_, "rtcAttachGeometry");
  }  // the scene holds its own reference to the geometry now
  rtcCommitScene(impl_->scene);
  checkDevice(*impl_, "rtcCommitScene");
}

RayScene::~RayScene() = default;
RayScene::RayScene(RayScene&& other) noexcept = default;
RayScene& RayScene::operator=(RayScene&& other) noexcept = default;

bool RayScene::occluded(glm::vec3 origin, glm::vec3 dir, float tnear, float tfar) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  ray.org_x = origin.x;
  ray.org_y = origin.y;
  ray.org_z = origin.z;
  ray.tnear = tnear;
  ray.dir_x = dir.x;
  ray.dir_y = dir.y;
  ray.dir_z = dir.z;
  ray.time = 0.0f;
  ray.tfar = tfar;
  ray.mask = ~0u;
  ray.id = 0;
  ray.flags = 0;
  rtcOccluded1(impl_->scene, &context, &ray);
  return ray.tfar < 0.0f;  // set to -inf on a hit (rtcOccluded1(3))
}

float RayScene::boundingRadius() const {
  return impl_->radius;
}
std::size_t RayScene::triangleCount() const {
  return impl_->triangles;
}

// ---------------------------------------------------------------------------------------
// Tracing

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

using sampling::PolygonSampler;
using sampling::Rng;
using sampling::Strata;

// Accumulates rays, traces them with one rtcOccluded16 call per 16 (rtcOccluded4/8/16(3):
// 64-byte aligned packet, valid mask -1 / 0 per lane) and adds each escaped ray's weight
// to its slot.
class ShadowBatch {
 public:
  ShadowBatch(RTCScene scene, float* open) : scene_(scene), open_(open) {
    rtcInitIntersectContext(&context_);
    // All rays of a receiver share their origin and most of a packet one cell.
    context_.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  }
  ~ShadowBatch() = default;
  ShadowBatch(const ShadowBatch&) = delete;
  ShadowBatch& operator=(const ShadowBatch&) = delete;

  void add(const glm::vec3& origin, const glm::vec3& dir, float tnear, float tfar, int slot,
           float weight) {
    packet_.org_x[size_] = origin.x;
    packet_.org_y[size_] = origin.y;
    packet_.org_z[size_] = origin.z;
    packet_.tnear[size_] = tnear;
    packet_.dir_x[size_] = dir.x;
    packet_.dir_y[size_] = dir.y;
    packet_.dir_z[size_] = dir.z;
    packet_.time[size_] = 0.0f;
    packet_.tfar[size_] = tfar;
    packet_.mask[size_] = ~0u;
    packet_.id[size_] = unsigned(size_);
    packet_.flags[size_] = 0;
    slot_[size_] = slot;
    weight_[size_] = weight;
    if (++size_ == kWidth) flush();
  }

  void flush() {
    if (size_ == 0) return;
    alignas(64) std::array<int, kWidth> valid;
    for (int l = 0; l < kWidth; ++l) valid[l] = l < size_ ? -1 : 0;
    rtcOccluded16(valid.data(), scene_, &context_, &packet_);
    for (int l = 0; l < size_; ++l) {
      if (packet_.tfar[l] >= 0.0f) open_[slot_[l]] += weight_[l];  // -inf on a hit
    }
    size_ = 0;
  }

 private:
  static constexpr int kWidth = 16;
  RTCScene scene_;
  float* open_;
  RTCIntersectContext context_;
  RTCRay16 packet_;  // RTC_ALIGN(64)
  std::array<int, kWidth> slot_{};
  std::array<float, kWidth> weight_{};
  int size_ = 0;
};

void checkReceivers(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                    const RayReferenceOptions& options) {
  if (positions.size() != normals.size()) {
    throwUsageError("receivers", std::to_string(positions.size()) + " positions but " +
                                     std::to_string(normals.size()) + " normals");
  }
  if (!(options.offsetScale >= 0.0f) || !std::isfinite(options.offsetScale)) {
    throwUsageError("offsetScale", "must be finite and >= 0");
  }
}

// Distinct generator streams, so the AO and light samples of a receiver are independent.
constexpr std::uint64_t kStreamCells = 1;
constexpr std::uint64_t kStreamLight = 2;

// One receiver of traceVisibility: fills its n cell visibilities and returns its AO.
float traceCells(RTCScene rtc, glm::vec3 position, glm::vec3 normal, int side, const Strata& strata,
                 float offset, Rng& rng, float* open) {
  const int n = side * side;
  normal = glm::normalize(normal);
  glm::vec3 t, b;
  tangentFrame(normal, t, b);
  const glm::vec3 origin = position + normal * offset;
  {
    ShadowBatch batch(rtc, open);
    for (int k = 0; k < n; ++k) {
      const glm::vec2 cell(float(k % side), float(k / side));
      for (int s = 0; s < strata.count; ++s) {
        const glm::vec2 u = (cell + strata.sample(s, rng)) / float(side);
        const glm::vec3 l = liftToHemisphere(concentricSquareToDisk(u));
        const glm::vec3 dir = glm::normalize(l.x * t + l.y * b + l.z * normal);
        batch.add(origin, dir, kRayStartShare * offset, kInfinity, k, 1.0f);
      }
    }
    batch.flush();
  }
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    open[k] /= float(strata.count);
    sum += open[k];
  }
  return float(sum / n);
}

// One receiver of traceLightVisibility for a polygon light: rays uniform in solid angle
// over the polygon as the receiver sees it (polygon_sampling.h), each weighted by
// max(0, n . w). Positioned, a ray stops at the light's plane.
float tracePolygon(RTCScene rtc, glm::vec3 position, glm::vec3 normal, const sh::Light& light,
                   const Strata& strata, float offset, Rng& rng) {
  const std::vector<glm::dvec3> corners = sh::polygonAsSeenFrom(light, glm::dvec3(position));
  const PolygonSampler polygon(corners);
  if (!polygon.valid()) return 0.0f;  // its back, or edge-on: no light of this one arrives
  normal = glm::normalize(normal);
  const glm::vec3 origin = position + normal * offset;
  // The plane's unit normal (Newell's) and distance, for a positioned light's ray length.
  const glm::dvec3 plane = glm::normalize(sh::newellNormal(corners));
  const double height = glm::dot(plane, corners[0]);
  float open = 0.0f, total = 0.0f;
  {
    ShadowBatch batch(rtc, &open);
    for (int i = 0; i < strata.count; ++i) {
      const glm::dvec3 w = polygon.direction(strata.sample(i, rng));
      const float weight = float(glm::dot(glm::dvec3(normal), w));
      if (!(weight > 0.0f)) continue;  // below the horizon: no irradiance either way
      total += weight;
      const double along = glm::dot(plane, w);
      const float tfar = light.positioned && along * height > 0.0
                             ? std::max(offset, float(height / along) - offset)
                             : kInfinity;
      batch.add(origin, glm::vec3(w), kRayStartShare * offset, tfar, 0, weight);
    }
    batch.flush();
  }
  return total > 0.0f ? std::min(1.0f, open / total) : 0.0f;
}

// One receiver of traceLightVisibility.
float traceLight(RTCScene rtc, glm::vec3 position, glm::vec3 normal, const sh::Light& light,
                 const Strata& strata, float offset, Rng& rng) {
  if (light.type == sh::LightType::Polygon)
    return tracePolygon(rtc, position, normal, light, strata, offset, rng);
  const sh::CapView cap = sh::capAsSeenFrom(light, glm::dvec3(position));
  if (!cap.visible) return 0.0f;  // no light of this one arrives
  normal = glm::normalize(normal);
  const glm::vec3 origin = position + normal * offset;
  const glm::vec3 axis(cap.axis);
  glm::vec3 t, b;
  tangentFrame(axis, t, b);
  // 1 - cos(radius), without cancellation for small caps.
  const double halfSin = std::sin(0.5 * cap.radius);
  const float oneMinusCosMax = float(2.0 * halfSin * halfSin);
  const int count = cap.radius > 0.0 ? strata.count : 1;
  const bool sphere = light.type == sh::LightType::Sphere && light.radius > 0.0;
  float open = 0.0f, total = 0.0f;
  {
    ShadowBatch batch(rtc, &open);
    for (int i = 0; i < count; ++i) {
      glm::vec3 dir = axis;
      if (cap.radius > 0.0) {
        // Uniform in solid angle: cos(theta) uniform in [cos(radius), 1].
        const glm::vec2 u = strata.sample(i, rng);
        const float cosTheta = 1.0f - u.x * oneMinusCosMax;
        const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
        const float phi = 2.0f * std::numbers::pi_v<float> * u.y;
        dir = glm::normalize(sinTheta * (std::cos(phi) * t + std::sin(phi) * b) + cosTheta * axis);
      }
      const float weight = glm::dot(normal, dir);
      if (!(weight > 0.0f)) continue;  // below the horizon: no irradiance either way
      total += weight;
      float tfar = kInfinity;
      if (light.positioned) {
        const glm::vec3 toCentre = glm::vec3(light.position) - origin;
        float distance = glm::length(toCentre);
        if (sphere) {
          // Near intersection with the sphere, or the closest approach for a ray that
          // grazes it only because the origin is offset from the probe.
          const float along = glm::dot(dir, toCentre);
          const float radius = float(light.radius);
          const float disc = along * along - (distance * distance - radius * radius);
          distance = disc >= 0.0f ? along - std::sqrt(disc) : along;
        }
        tfar = std::max(offset, distance - offset);
      }
      batch.add(origin, dir, kRayStartShare * offset, tfar, 0, weight);
    }
    batch.flush();
  }
  return total > 0.0f ? std::min(1.0f, open / total) : 0.0f;
}

// Receivers in chunks of this many per task: a few thousand rays each.
constexpr std::size_t kGrain = 8;

}  // namespace

RayReferenceResult traceVisibility(const RayScene& scene, const std::vector<glm::vec3>& positions,
                                   const std::vector<glm::vec3>& normals,
                                   const HemisphereDirections& dirs,
                                   const RayReferenceOptions& options) {
  checkReceivers(positions, normals, options);
  if (options.raysPerCell < 1) {
    throwUsageError("raysPerCell", std::to_string(options.raysPerCell) + " must be >= 1");
  }
  if (dirs.count < 1 || dirs.side * dirs.side != dirs.count ||
      dirs.local.size() != std::size_t(dirs.count)) {
    throwUsageError("dirs", "inconsistent HemisphereDirections (use makeHemisphereDirections)");
  }
  const RTCScene rtc = RaySceneAccess::get(scene).scene;
  const std::size_t n = std::size_t(dirs.count);
  const float offset = options.offsetScale * scene.boundingRadius();
  const Strata strata(options.raysPerCell);

  RayReferenceResult result;
  result.visibility.assign(positions.size() * n, 0.0f);
  result.ao.assign(positions.size(), 0.0f);
  result.rays = positions.size() * n * std::size_t(options.raysPerCell);

  const Stopwatch time;
  auto body = [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t r = range.begin(); r != range.end(); ++r) {
      Rng rng(options.seed, r, kStreamCells);
      result.ao[r] = traceCells(rtc, positions[r], normals[r], dirs.side, strata, offset, rng,
                                result.visibility.data() + r * n);
    }
  };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, positions.size(), kGrain), body);
  result.milliseconds = time.milliseconds();
  return result;
}

std::vector<float> traceLightVisibility(const RayScene& scene,
                                        const std::vector<glm::vec3>& positions,
                                        const std::vector<glm::vec3>& normals,
                                        const sh::Light& light, int rays,
                                        const RayReferenceOptions& options) {
  checkReceivers(positions, normals, options);
  if (light.type == sh::LightType::Hemisphere) {
    throwUsageError("light",
                    "a hemisphere light is not a cap: its shadowing is the "
                    "cosine-weighted hemisphere visibility of traceVisibility");
  }
  if (rays < 1) throwUsageError("rays", std::to_string(rays) + " must be >= 1");
  const RTCScene rtc = RaySceneAccess::get(scene).scene;
  const float offset = options.offsetScale * scene.boundingRadius();
  const Strata strata(rays);

  std::vector<float> visibility(positions.size(), 0.0f);
  auto body = [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t r = range.begin(); r != range.end(); ++r) {
      Rng rng(options.seed, r, kStreamLight);
      visibility[r] = traceLight(rtc, positions[r], normals[r], light, strata, offset, rng);
    }
  };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, positions.size(), kGrain), body);
  return visibility;
}

}  // namespace envlight
