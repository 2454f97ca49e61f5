// The union kernel's passes (union_kernel.h): computeOcclusion and coneVisibility with
// CoverageKernel::Union dispatch here.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "envlight/occlusion/directions.h"
#include "envlight/occlusion/disk_regions.h"
#include "envlight/occlusion/disk_tree.h"
#include "envlight/occlusion/disks.h"
#include "envlight/occlusion/occlusion.h"

namespace envlight::detail {

// `regions` non-null: the near field is the mesh's own pieces (options.nearFieldRadii).
// The combine is per sub-direction: Sides or SumClamp (others: Error(Usage, "--combine")).
OcclusionResult unionOcclusion(const DiskSet& disks, const DiskTree& tree,
                               const HemisphereDirections& dirs, const OcclusionOptions& options,
                               const DiskRegions* regions);

// Whether the union kernel keeps two accumulators (Sides) or one (SumClamp); any other
// combine is Error(Usage, "--combine"). The CPU passes and the GPU host both ask here.
bool unionSides(const OcclusionOptions& options);

std::vector<float> unionConeVisibility(const DiskSet& disks, const DiskTree& tree,
                                       const std::vector<glm::vec3>& axes,
                                       const std::vector<float>& angularRadii,
                                       const OcclusionOptions& options, const DiskRegions* regions);

// The samples of a light's cone for the union kernel: a 4 x 4 concentric grid over the
// cap of angular radius `radius` about the unit `axis` (equal solid angles), in world
// space, each a sub-cap of a 16th of the cone's solid angle.
inline constexpr int kConeSamples = 16;
struct ConeSamples {
  float x[kConeSamples], y[kConeSamples], z[kConeSamples], yb[kConeSamples], sb[kConeSamples];
  float cosBound = 1.0f, sinBound = 0.0f;  // bounds every sample's cap about the axis
};
ConeSamples makeConeSamples(const glm::vec3& axis, float radius);

}  // namespace envlight::detail
