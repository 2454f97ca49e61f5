#include "envlight/occlusion/animation.h"

#include <cmath>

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
  if (phase.t >= 1.0f) phase.t = 0.0f, phase.first = phase.second, phase.second = (phase.first + 1) % count;
  return phase;
}

std::vector<glm::vec3> interpolatePose(const Mesh& mesh, double timeSeconds) {
  if (!mesh.animated()) return mesh.positions;
  const PosePhase phase = posePhase(mesh, timeSeconds);
  const std::vector<glm::vec3>& a = mesh.keyframes[phase.first];
  const std::vector<glm::vec3>& b = mesh.keyframes[phase.second];
  std::vector<glm::vec3> out(a.size());
  for (std::size_t v = 0; v < a.size(); ++v) out[v] = interpolatePosition(a[v], b[v], phase.t);
  return out;
}

}  // namespace envlight
