// The CPU reference of one frame of GpuFramePipeline, shared by its tests: the pose by
// interpolatePose, disks welded by the rest pose, and the rest pose's tree refitted to
// the posed disks (the pipeline builds its topology once and refits it every frame).
#pragma once

#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "envlight/occlusion/animation.h"
#include "envlight/occlusion/disk_tree.h"
#include "envlight/occlusion/disks.h"
#include "envlight/occlusion/mesh.h"
#include "envlight/occlusion/occlusion.h"
#include "envlight/occlusion/scenes.h"

namespace envlight::test {

// The kernel a test of combine mode `m` runs: the union kernel (the default) takes the
// sides and sum combines per sub-direction; the others are the sub-cell kernel's.
inline CoverageKernel kernelFor(CombineMode m) {
  return m == CombineMode::Sides || m == CombineMode::SumClamp ? CoverageKernel::Union
                                                               : CoverageKernel::SubCells;
}

struct CpuFrame {
  std::vector<glm::vec3> positions;
  DiskSet disks;
  DiskTree tree;
};

inline CpuFrame cpuFrame(const Mesh& mesh, double timeSeconds,
                         const std::string& treeName = "auto") {
  const std::vector<glm::vec3>& rest = mesh.keyframes.empty() ? mesh.positions : mesh.keyframes[0];
  std::size_t count = 0;
  const std::vector<std::uint32_t> weld = weldByPosition(rest, &count);
  const DiskSet restDisks = buildDisks(rest, mesh.triangles, weld, count);
  const std::vector<glm::vec2> uvs = diskUvs(restDisks, mesh.uvs);
  CpuFrame f;
  f.positions = interpolatePose(mesh, timeSeconds);
  f.disks = buildDisks(f.positions, mesh.triangles, weld, count);
  f.tree = buildNamedDiskTree(treeName, restDisks, uvs);
  refit(f.tree, f.disks);
  return f;
}

// A small torus twisting about X over 4 keyframes at 30 fps: a cheap deforming mesh.
inline Mesh smallTwistingTorus() {
  Mesh m = makeTorus(24, 12);
  m.name = "small twisting torus";
  m.framesPerSecond = 30.0;
  for (int f = 0; f < 4; ++f) {
    const float amplitude = 0.8f * float(f) / 3.0f;
    std::vector<glm::vec3> ps(m.positions.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const glm::vec3 p = m.positions[i];
      const float a = amplitude * p.x;
      ps[i] = {p.x, std::cos(a) * p.y - std::sin(a) * p.z, std::sin(a) * p.y + std::cos(a) * p.z};
    }
    m.keyframes.push_back(std::move(ps));
  }
  m.positions = m.keyframes[0];
  return m;
}

// A sphere on a plane: a small scene with contact occlusion.
inline Mesh sphereOnPlane() {
  Mesh m = makePlane(10, 3.0f);
  m.name = "sphere on a plane";
  appendMesh(m, makeIcosphere(2, 0.6f), glm::vec3(0.0f, 0.62f, 0.0f));
  return m;
}

// A camera on +Z looking at the origin, for tests that do not cull.
inline glm::mat4 frontCamera(float distance = 5.0f) {
  return glm::perspective(glm::radians(45.0f), 1.0f, 0.1f, 100.0f) *
         glm::lookAt(glm::vec3(0.0f, 0.0f, distance), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
}

}  // namespace envlight::test
