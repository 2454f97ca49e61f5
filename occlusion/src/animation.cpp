#include "envlight/occlusion/animation.h"

#include <cmath>

#include "envlight/occlusion/skin.h"

namespace envlight {

PosePhase posePhase(const Mesh& mesh, double timeSeconds) {
  return posePhase(mesh.keyframes.size(), mesh.framesPerSecond, timeSeconds);
}

PosePhase posePhase(std::size_t count, double framesPerSecond, double timeSeconds) {
  PosePhase phase;
  if (count == 0 || !(framesPerSecond > 0.0) || !std::isfinite(timeSeconds)) return phase;
  double frame = std::fmod(timeSeconds * framesPerSecond, double(count));
  if (frame < 0.0) frame += double(count);
  const double whole = std::floor(frame);
  phase.first = std::size_t(whole) % count;
  phase.second = (phase.first + 1) % count;
  phase.t = float(frame - whole);
  if (phase.t >= 1.0f)
    phase.t = 0.0f, phase.first = phase.second, phase.second = (phase.first + 1) % count;
  return phase;
}

std::vector<glm::vec3> interpolatePose(const Mesh& mesh, double timeSeconds) {
  if (mesh.skin) return skinPose(*mesh.skin, jointMatrices(*mesh.skin, timeSeconds));
  if (!mesh.animated()) return mesh.positions;
  const PosePhase phase = posePhase(mesh, timeSeconds);
  const std::vector<glm::vec3>& a = mesh.keyframes[phase.first];
  const std::vector<glm::vec3>& b = mesh.keyframes[phase.second];
  std::vector<glm::vec3> out(a.size());
  for (std::size_t v = 0; v < a.size(); ++v) out[v] = interpolatePosition(a[v], b[v], phase.t);
  return out;
}

std::size_t frameCount(const Mesh& mesh) {
  if (mesh.skin) {
    const double frames = std::round(mesh.skin->durationSeconds * mesh.framesPerSecond);
    return frames >= 1.0 && std::isfinite(frames) ? std::size_t(frames) : 1;
  }
  return mesh.keyframes.empty() ? 1 : mesh.keyframes.size();
}

std::vector<glm::vec3> poseAtFrame(const Mesh& mesh, std::size_t k) {
  if (mesh.skin)
    return interpolatePose(mesh,
                           mesh.framesPerSecond > 0.0 ? double(k) / mesh.framesPerSecond : 0.0);
  if (mesh.keyframes.empty()) return mesh.positions;
  return mesh.keyframes.at(k);
}

}  // namespace envlight
