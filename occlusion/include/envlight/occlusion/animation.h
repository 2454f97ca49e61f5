// Keyframe animation (MD2 and the procedural deformers): the pose of a keyframed mesh at
// a time, by linear interpolation between consecutive keyframes, looping. The CPU
// reference of the GPU frame pipeline's deform pass (shaders/deform.comp.glsl), which
// takes its keyframe pair and weight from posePhase so both interpolate the same pair.
// Skinned meshes (glTF/FBX bones) pose through skin.h's joint matrices instead.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "envlight/occlusion/mesh.h"

namespace envlight {

// Which keyframes a time falls between, and how far: pose = (1 - t) K[first] + t K[second].
struct PosePhase {
  std::size_t first = 0, second = 0;
  float t = 0.0f;  // in [0, 1)
};

// frame = time * framesPerSecond, wrapped into [0, keyframes) (negative times too), so
// the last keyframe blends back into the first. A mesh without keyframes, or with
// framesPerSecond <= 0, stays at keyframe 0 (the rest pose).
PosePhase posePhase(const Mesh& mesh, double timeSeconds);
PosePhase posePhase(std::size_t keyframeCount, double framesPerSecond, double timeSeconds);

// One interpolated position, written the way the GLSL pass writes it.
inline glm::vec3 interpolatePosition(const glm::vec3& a, const glm::vec3& b, float t) {
  return (1.0f - t) * a + t * b;
}

// The pose at `timeSeconds`: keyframes blended, or the skin at that time, or
// mesh.positions for a static mesh.
std::vector<glm::vec3> interpolatePose(const Mesh& mesh, double timeSeconds);

// Frames a command or the viewer can step through: the keyframes, or for a skinned mesh
// its clip sampled at framesPerSecond (at least 1); 1 for a static mesh.
std::size_t frameCount(const Mesh& mesh);

// The pose at frame k < frameCount (keyframe k exactly, or the skin at k / fps).
std::vector<glm::vec3> poseAtFrame(const Mesh& mesh, std::size_t k);

}  // namespace envlight
