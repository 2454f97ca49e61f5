#include "envlight/occlusion/disk_regions.h"

namespace envlight {

DiskRegions buildDiskRegions(const std::vector<glm::uvec3>& triangles,
                             const std::vector<std::uint32_t>& diskOfVertex,
                             std::size_t diskCount) {
  DiskRegions regions;
  regions.offset.assign(diskCount + 1, 0u);
  auto corners = [&](const glm::uvec3& t) {
    return glm::uvec3(diskOfVertex[t.x], diskOfVertex[t.y], diskOfVertex[t.z]);
  };
  auto usable = [](const glm::uvec3& d) { return d.x != d.y && d.y != d.z && d.x != d.z; };
  // Counting sort: sizes, prefix sums, then fill.
  for (const glm::uvec3& t : triangles) {
    const glm::uvec3 d = corners(t);
    if (!usable(d)) continue;
    ++regions.offset[d.x + 1];
    ++regions.offset[d.y + 1];
    ++regions.offset[d.z + 1];
  }
  for (std::size_t i = 0; i < diskCount; ++i) regions.offset[i + 1] += regions.offset[i];
  regions.others.resize(regions.offset[diskCount]);
  std::vector<std::uint32_t> fill(regions.offset.begin(), regions.offset.end() - 1);
  for (const glm::uvec3& t : triangles) {
    const glm::uvec3 d = corners(t);
    if (!usable(d)) continue;
    regions.others[fill[d.x]++] = {d.y, d.z};
    regions.others[fill[d.y]++] = {d.z, d.x};
    regions.others[fill[d.z]++] = {d.x, d.y};
  }
  return regions;
}

}  // namespace envlight
