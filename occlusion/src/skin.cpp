#include "envlight/occlusion/skin.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace envlight {

namespace {

// The value of a key track at `t`: the end keys hold outside the track's span.
template <typename T, typename Blend>
T sample(const KeyTrack<T>& track, double t, Blend blend) {
  if (t <= track.front().first) return track.front().second;
  if (t >= track.back().first) return track.back().second;
  const auto next = std::upper_bound(
      track.begin(), track.end(), t,
      [](double time, const std::pair<double, T>& key) { return time < key.first; });
  const auto prev = next - 1;
  const double span = next->first - prev->first;
  const float u = span > 0.0 ? float((t - prev->first) / span) : 0.0f;
  return blend(prev->second, next->second, u);
}

}  // namespace

glm::mat4 nodeLocalAt(const SkeletonNode& node, double timeSeconds) {
  if (!node.animated()) return node.restLocal;
  const auto lerp = [](const glm::vec3& a, const glm::vec3& b, float u) {
    return glm::mix(a, b, u);
  };
  const auto slerp = [](glm::quat a, const glm::quat& b, float u) {
    if (glm::dot(a, b) < 0.0f) a = -a;  // the shorter way round
    return glm::normalize(glm::slerp(a, b, u));
  };
  const glm::vec3 t = sample(node.translation, timeSeconds, lerp);
  const glm::quat r = sample(node.rotation, timeSeconds, slerp);
  const glm::vec3 s = sample(node.scale, timeSeconds, lerp);
  return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(r) * glm::scale(glm::mat4(1.0f), s);
}

std::vector<glm::mat4> jointMatrices(const Skin& skin, double timeSeconds) {
  double t = 0.0;
  if (skin.durationSeconds > 0.0 && std::isfinite(timeSeconds)) {
    t = std::fmod(timeSeconds, skin.durationSeconds);
    if (t < 0.0) t += skin.durationSeconds;
  }
  std::vector<glm::mat4> global(skin.nodes.size());
  for (std::size_t n = 0; n < skin.nodes.size(); ++n) {
    const SkeletonNode& node = skin.nodes[n];
    const glm::mat4 local = nodeLocalAt(node, t);
    global[n] = node.parent < 0 ? local : global[std::size_t(node.parent)] * local;
  }
  std::vector<glm::mat4> out(skin.jointNode.size());
  for (std::size_t j = 0; j < out.size(); ++j)
    out[j] = global[std::size_t(skin.jointNode[j])] * skin.inverseBind[j];
  return out;
}

std::vector<glm::vec3> skinPose(const Skin& skin, const std::vector<glm::mat4>& joint) {
  std::vector<glm::vec3> out(skin.bindPositions.size());
  for (std::size_t v = 0; v < out.size(); ++v) {
    out[v] = skinPosition(joint.data(), skin.joints[v], skin.weights[v], skin.bindPositions[v]);
  }
  return out;
}

}  // namespace envlight
