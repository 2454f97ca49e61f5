#include "imported_mesh.h"

#include <cstdint>
#include <memory>

#include "envlight/occlusion/skin.h"

namespace envlight::detail {

namespace {

// std::pair is not trivially copyable: a key track goes as its times, then its values.
template <typename T>
void writeTrack(PipeWriter& out, const KeyTrack<T>& track) {
  std::vector<double> times;
  std::vector<T> values;
  for (const auto& [t, v] : track) {
    times.push_back(t);
    values.push_back(v);
  }
  out.vector(times);
  out.vector(values);
}

template <typename T>
KeyTrack<T> readTrack(PipeReader& in) {
  std::vector<double> times;
  std::vector<T> values;
  in.vector(times);
  in.vector(values);
  if (times.size() != values.size()) throw PipeReader::StreamEnded{};
  KeyTrack<T> track;
  for (std::size_t k = 0; k < times.size(); ++k) track.emplace_back(times[k], values[k]);
  return track;
}

void writeSkin(PipeWriter& out, const Skin& skin) {
  out.value<std::uint64_t>(skin.nodes.size());
  for (const SkeletonNode& node : skin.nodes) {
    out.value(node.parent);
    out.value(node.restLocal);
    writeTrack(out, node.translation);
    writeTrack(out, node.rotation);
    writeTrack(out, node.scale);
  }
  out.vector(skin.jointNode);
  out.vector(skin.inverseBind);
  out.vector(skin.bindPositions);
  out.vector(skin.joints);
  out.vector(skin.weights);
  out.value(skin.durationSeconds);
}

Skin readSkin(PipeReader& in) {
  Skin skin;
  const auto nodes = in.value<std::uint64_t>();
  for (std::uint64_t k = 0; k < nodes; ++k) {  // each node's bytes arrive before it is kept
    SkeletonNode node;
    node.parent = in.value<int>();
    node.restLocal = in.value<glm::mat4>();
    node.translation = readTrack<glm::vec3>(in);
    node.rotation = readTrack<glm::quat>(in);
    node.scale = readTrack<glm::vec3>(in);
    skin.nodes.push_back(std::move(node));
  }
  in.vector(skin.jointNode);
  in.vector(skin.inverseBind);
  in.vector(skin.bindPositions);
  in.vector(skin.joints);
  in.vector(skin.weights);
  skin.durationSeconds = in.value<double>();
  return skin;
}

}  // namespace

void writeImportedMesh(PipeWriter& out, const ImportedMesh& imported) {
  const Mesh& mesh = imported.mesh;
  out.value<std::uint8_t>(imported.normalsFromFile);
  out.vector(mesh.positions);
  out.vector(mesh.normals);
  out.vector(mesh.uvs);
  out.vector(mesh.triangles);
  out.value<std::uint64_t>(mesh.keyframes.size());
  for (const std::vector<glm::vec3>& frame : mesh.keyframes) out.vector(frame);
  out.value<std::uint8_t>(mesh.skin != nullptr);
  if (mesh.skin) writeSkin(out, *mesh.skin);
  out.value(mesh.framesPerSecond);
}

ImportedMesh readImportedMesh(PipeReader& in) {
  ImportedMesh imported;
  Mesh& mesh = imported.mesh;
  imported.normalsFromFile = in.value<std::uint8_t>() != 0;
  in.vector(mesh.positions);
  in.vector(mesh.normals);
  in.vector(mesh.uvs);
  in.vector(mesh.triangles);
  const auto frames = in.value<std::uint64_t>();
  for (std::uint64_t k = 0; k < frames; ++k) in.vector(mesh.keyframes.emplace_back());
  if (in.value<std::uint8_t>() != 0) mesh.skin = std::make_shared<Skin>(readSkin(in));
  mesh.framesPerSecond = in.value<double>();
  return imported;
}

}  // namespace envlight::detail
