// Ray-traced ground truth for occlusion, with Embree 3: the reference every approximate
// occlusion method (the disk kernel, the disk tree, the GPU pass) is measured against.
//
// Per receiver (a point with a unit normal, usually a mesh vertex) and per direction cell
// of HemisphereDirections, traceVisibility shoots stratified shadow rays into the cell and
// reports the fraction that escape the mesh; averaging over the cells gives cosine-weighted
// ambient occlusion (every cell has the same projected solid angle pi / n, directions.h).
// traceLightVisibility does the same for the cap one analytic light subtends.
//
// Embree references (Embree 3 manual pages, embree.org / man rtcOccluded1.3embree3):
// rtcNewDevice, rtcSetDeviceErrorFunction, rtcGetDeviceError (errors are per thread and
// per device; a failed rtcNewDevice returns NULL and is queried with rtcGetDeviceError(NULL)),
// RTC_GEOMETRY_TYPE_TRIANGLE with rtcSetNewGeometryBuffer (RTC_FORMAT_FLOAT3 vertices,
// RTC_FORMAT_UINT3 indices), rtcCommitGeometry, rtcAttachGeometry, rtcCommitScene,
// rtcInitIntersectContext, and rtcOccluded1 / rtcOccluded16: "In case a hit was found, the
// tfar component of the ray is set to -inf"; the ray segment [tnear, tfar] must lie in
// [0, inf]; rtcOccluded16 packets must be 64-byte aligned. Triangles are hit from both
// sides (the Debian build has backface culling off, RTC_DEVICE_PROPERTY_BACKFACE_CULLING).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "envlight/occlusion/directions.h"
#include "envlight/sh/lights.h"

namespace envlight {

// An Embree device and a committed scene of one triangle mesh (static, robust traversal,
// high build quality). RAII: the device and scene are released with the object. Movable,
// not copyable; a moved-from RayScene must only be destroyed or assigned to. Queries are
// const and safe to call from many threads at once.
class RayScene {
 public:
  // `triangles` index `positions` (CCW or not: both sides occlude). Throws Error(Usage,
  // "RayScene") for an index out of range or a non-finite position, and Error(Runtime,
  // "Embree", message) when Embree fails (device creation, buffers, build).
  // `embreeConfig` is passed to rtcNewDevice (empty: Embree's defaults), e.g. "threads=2";
  // an invalid one ("threads=abc") makes device creation fail with Error(Runtime).
  // Zero triangles are legal: an empty scene that occludes nothing.
  RayScene(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles,
           const std::string& embreeConfig = {});
  ~RayScene();
  RayScene(RayScene&& other) noexcept;
  RayScene& operator=(RayScene&& other) noexcept;
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  // Whether any triangle is hit by origin + t dir for t in [tnear, tfar] (Embree makes no
  // promise for hits within rounding of either end). `dir` need not be unit length: t is
  // in units of |dir|. Preconditions: finite origin and dir, dir != 0,
  // 0 <= tnear <= tfar (tfar may be +infinity).
  bool occluded(glm::vec3 origin, glm::vec3 dir, float tnear, float tfar) const;

  // Half the diagonal of the bounding box of all positions (0 for none): the length that
  // RayReferenceOptions::offsetScale is relative to.
  float boundingRadius() const;
  std::size_t triangleCount() const;

 private:
  struct Impl;  // the Embree device and scene (ray_reference.cpp)
  friend struct RaySceneAccess;
  std::unique_ptr<Impl> impl_;
};

// Where a reference ray starts, as a share of the origin's offset along the normal: rays
// begin a quarter of the offset out from the offset origin. The offset keeps a ray off its
// own triangles; the start skips surfaces the origin lies on or within rounding of (a box
// standing on a floor: its base vertices lie in the floor's plane). A start of the whole
// offset let rays skip the walls beside a concave corner too, and escape through them: the
// walls of a room's corner lie offset / sqrt(3) from the origin, so a ray meeting one at
// more than 35 degrees passed it (AO 0.18 where the closed room's corner sees nothing). A
// quarter keeps every wall of a corner whose walls lean up to 75 degrees from the normal.
constexpr float kRayStartShare = 0.25f;

struct RayReferenceOptions {
  // S, rays per direction cell (per light for traceLightVisibility's own count): a
  // sqrt(S) x sqrt(S) jittered grid when S is a perfect square, else S uniform samples.
  int raysPerCell = 64;
  // The ray origin is p + n * offset, with offset = offsetScale times the scene's bounding
  // radius, so that results do not change when the scene and the receivers are scaled
  // together; rays start kRayStartShare of the offset out from there. Must be >= 0.
  float offsetScale = 1e-4f;
  // Receiver i draws from its own generator seeded by (seed, i): results are the same for
  // any thread count and schedule.
  std::uint32_t seed = 1;
};

struct RayReferenceResult {
  // receivers x dirs.count, row-major per receiver: visibility[i * dirs.count + k] in
  // [0, 1] is the fraction of the S rays in cell k that escaped (1 = open).
  std::vector<float> visibility;
  // Per receiver: the cosine-weighted visible fraction of the hemisphere (1 = no
  // occlusion), the mean over cells (each cell has projected solid angle pi / n).
  std::vector<float> ao;
  double milliseconds = 0.0;  // wall time of the tracing (not the scene build)
  std::size_t rays = 0;       // receivers * dirs.count * S
};

// Visibility of every direction cell of `dirs` at every receiver. Receiver i is at
// positions[i] with unit normal normals[i]; cell k is grid cell (k % side, k / side) of
// the side x side grid on [0, 1]^2, mapped by concentricSquareToDisk and liftToHemisphere
// into the tangent frame of tangentFrame(n) (the cells of makeHemisphereDirections). Its
// S rays are stratified within the cell's square before the map, so they are cosine
// distributed within the cell. Rays start at p + n * offset with tnear = offset and
// tfar = +infinity. Runs in parallel over receivers (oneTBB).
// Throws Error(Usage) when positions and normals differ in size, S < 1, offsetScale < 0
// or `dirs` is inconsistent (count != side^2 or != local.size()).
RayReferenceResult traceVisibility(const RayScene& scene, const std::vector<glm::vec3>& positions,
                                   const std::vector<glm::vec3>& normals,
                                   const HemisphereDirections& dirs,
                                   const RayReferenceOptions& options);

// Shadowing of one analytic light at each receiver: the fraction, in [0, 1], of the
// light's unshadowed irradiance at the receiver that is not blocked by the mesh, so that
// shadowed irradiance = visibility * sh::exactIrradiance(light, p, n).
// The cap comes from sh::capAsSeenFrom(light, p). `rays` directions are drawn uniformly
// in the cap's solid angle (stratified like options.raysPerCell; options.raysPerCell is
// not used) and each unblocked ray counts with weight max(0, n . w), so rays below the
// receiver's horizon count for nothing; for a cap entirely above the horizon and small
// this is the plain fraction of unblocked rays. A delta light (point, spot, directional:
// radius 0) is one ray, so its visibility is exactly 0 or 1.
// Rays start at p + n * offset with tnear = offset; tfar is +infinity for a distant light,
// the distance to the light's position for point and spot lights, and the distance to the
// near surface of the sphere for a positioned sphere light (each less the offset), so
// geometry beyond the light does not shadow.
// A polygon light (sh/polygon_light.h) is sampled by `rays` directions uniform in its
// solid angle as the receiver sees it (Arvo's spherical-triangle sampling of its fan,
// stratified; polygon_sampling.h), weighted by max(0, n . w) as a cap's are; a positioned
// one's rays stop at its plane. A receiver that sees its back gets 0.
// A receiver that does not see the light (capAsSeenFrom's visible false: a spot light
// pointing away, a receiver inside a sphere light) or whose horizon hides the whole cap
// gets 0: no light of this one arrives there.
// Hemisphere lights are not caps: throws Error(Usage, "light"); their shadowing is the
// cosine-weighted hemisphere visibility that traceVisibility computes. Also throws
// Error(Usage) when positions and normals differ in size, rays < 1 or offsetScale < 0.
std::vector<float> traceLightVisibility(const RayScene& scene,
                                        const std::vector<glm::vec3>& positions,
                                        const std::vector<glm::vec3>& normals,
                                        const sh::Light& light, int rays,
                                        const RayReferenceOptions& options);

}  // namespace envlight
