#include "envlight/occlusion/disks.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace envlight {

namespace {
struct PositionHash {
  std::size_t operator()(const glm::vec3& p) const {
    std::uint32_t bits[3];
    std::memcpy(bits, &p, sizeof bits);
    return (std::size_t(bits[0]) * 73856093u) ^ (std::size_t(bits[1]) * 19349663u) ^
           (std::size_t(bits[2]) * 83492791u);
  }
};
}  // namespace

std::vector<std::uint32_t> weldByPosition(const std::vector<glm::vec3>& positions,
                                          std::size_t* diskCount) {
  std::unordered_map<glm::vec3, std::uint32_t, PositionHash> index;
  std::vector<std::uint32_t> diskOf(positions.size());
  for (std::size_t v = 0; v < positions.size(); ++v) {
    auto [it, inserted] = index.try_emplace(positions[v], std::uint32_t(index.size()));
    diskOf[v] = it->second;
  }
  if (diskCount) *diskCount = index.size();
  return diskOf;
}

DiskSet buildDisks(const std::vector<glm::vec3>& positions,
                   const std::vector<glm::uvec3>& triangles,
                   const std::vector<std::uint32_t>& diskOfVertex, std::size_t diskCount) {
  DiskSet disks;
  disks.diskOfVertex = diskOfVertex;
  disks.position.assign(diskCount, glm::vec3(0.0f));
  std::vector<glm::dvec3> normalSum(diskCount, glm::dvec3(0.0));
  std::vector<double> area(diskCount, 0.0);
  // The pieces' reach, from the disk's centre (its representative vertex, as the GPU's
  // disks.comp.glsl measures it) to each incident triangle's edge midpoints and centroid.
  std::vector<double> reach(diskCount, 0.0);
  for (std::size_t v = 0; v < positions.size(); ++v) disks.position[diskOfVertex[v]] = positions[v];
  for (const glm::uvec3& t : triangles) {
    const std::uint32_t a = diskOfVertex[t.x], b = diskOfVertex[t.y], c = diskOfVertex[t.z];
    const glm::dvec3 pa(positions[t.x]), pb(positions[t.y]), pc(positions[t.z]);
    const glm::dvec3 cross = glm::cross(pb - pa, pc - pa);  // twice the area, along the normal
    const double twiceArea = glm::length(cross);
    if (twiceArea == 0.0 || a == b || b == c || a == c) {
      ++disks.degenerateTriangles;
      continue;
    }
    const glm::dvec3 centroid = (pa + pb + pc) / 3.0;
    for (std::uint32_t d : {a, b, c}) {
      normalSum[d] += cross;
      area[d] += twiceArea / 6.0;  // a third of the triangle's area
      const glm::dvec3 p(disks.position[d]);
      reach[d] = std::max({reach[d], 0.5 * glm::length(pa - p), 0.5 * glm::length(pb - p),
                           0.5 * glm::length(pc - p), glm::length(centroid - p)});
    }
  }
  disks.normal.resize(diskCount);
  disks.area.resize(diskCount);
  disks.reach.resize(diskCount);
  for (std::size_t d = 0; d < diskCount; ++d) {
    disks.reach[d] = float(reach[d]);
    const double len = glm::length(normalSum[d]);
    disks.normal[d] = len > 0.0 ? glm::vec3(normalSum[d] / len) : glm::vec3(0.0f, 1.0f, 0.0f);
    disks.area[d] = float(area[d]);
  }
  return disks;
}

DiskSet buildDisks(const std::vector<glm::vec3>& positions,
                   const std::vector<glm::uvec3>& triangles) {
  std::size_t count = 0;
  const std::vector<std::uint32_t> weld = weldByPosition(positions, &count);
  return buildDisks(positions, triangles, weld, count);
}

float leafRadius(const DiskSet& disks, std::size_t d) {
  const float own = std::sqrt(disks.area[d] / std::numbers::pi_v<float>);
  return d < disks.reach.size() ? std::max(own, kReachShare * disks.reach[d]) : own;
}

}  // namespace envlight
