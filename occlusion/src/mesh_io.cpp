#include "envlight/occlusion/mesh_io.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <memory>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/occlusion/skin.h"
#include "imported_mesh.h"
#include "isolated_call.h"
#include "reader_guards.h"
#include "skin_import.h"

namespace envlight {

namespace {

// Frame k of a skinned clip is the time k / 30 s: --frame and the viewer step by it.
constexpr double kSkinFramesPerSecond = 30.0;

// One face corner as assimp gives it, before welding. In an animated scene, `bind` is the
// mesh-space position, skinned by `skin`, and `position` the pose at time 0.
struct Corner {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;
  glm::vec3 bind;
  skin_import::VertexSkin skin;
};

struct Soup {
  std::vector<Corner> corners;  // 3 per triangle
  bool hasNormals = true;
  bool hasUvs = true;
  std::shared_ptr<Skin> skeleton;  // animated scenes: nodes and joints, no per-vertex data
};

// `skins` is set for an animated scene: corners keep mesh-space positions and their
// joints, posed later; node transforms come in through the joints instead.
void appendNode(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, Soup& soup,
                const std::string& path, skin_import::SkinBuilder* skins) {
  const aiMatrix4x4 transform = parent * node->mTransformation;
  aiMatrix3x3 normalTransform(transform);
  normalTransform.Inverse().Transpose();
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    if (node->mMeshes[m] >= scene->mNumMeshes)
      throwInputError(path, "a node references a mesh that does not exist");
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    soup.hasNormals = soup.hasNormals && mesh->HasNormals();
    soup.hasUvs = soup.hasUvs && mesh->HasTextureCoords(0);
    const std::vector<skin_import::VertexSkin> vertexSkins =
        skins ? skins->vertexSkins(mesh, node) : std::vector<skin_import::VertexSkin>{};
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      for (unsigned c = 0; c < 3; ++c) {
        const unsigned v = face.mIndices[c];
        // Skipping one corner would shift every later triangle; the file is wrong.
        if (v >= mesh->mNumVertices) {
          throwInputError(path, "face " + std::to_string(f) + " indexes vertex " +
                                    std::to_string(v) + " of " +
                                    std::to_string(mesh->mNumVertices));
        }
        Corner corner{};
        const aiVector3D p = transform * mesh->mVertices[v];
        corner.position = {p.x, p.y, p.z};
        if (mesh->HasNormals()) {
          const aiVector3D n = normalTransform * mesh->mNormals[v];
          corner.normal = {n.x, n.y, n.z};
        }
        if (mesh->HasTextureCoords(0)) {
          corner.uv = {mesh->mTextureCoords[0][v].x, mesh->mTextureCoords[0][v].y};
        }
        if (skins) {
          corner.bind = {mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z};
          corner.skin = vertexSkins[v];
        }
        soup.corners.push_back(corner);
      }
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    appendNode(scene, node->mChildren[c], transform, soup, path, skins);
}

// Poses an animated soup at time 0. File normals are in mesh space, not posed: the
// rest normals are recomputed from the faces.
void poseSkinnedSoup(Soup& soup) {
  const std::vector<glm::mat4> joints = jointMatrices(*soup.skeleton, 0.0);
  for (Corner& c : soup.corners)
    c.position = skinPosition(joints.data(), c.skin.joints, c.skin.weights, c.bind);
  soup.hasNormals = false;
}

Soup importSoup(const std::string& path, int md2Keyframe) {
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  if (md2Keyframe >= 0) importer.SetPropertyInteger(AI_CONFIG_IMPORT_MD2_KEYFRAME, md2Keyframe);
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (scene && scene->mRootNode) {
    // assimp 5.2 aborts the process (ai_assert in TriangulateProcess) when a loader flags
    // polygons a mesh does not have, as its PLY reader does on some broken files (found
    // by fuzz_mesh, with faces of no indices): set every mesh's primitive types from its
    // faces, refusing empty faces, then triangulate.
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
      aiMesh* mesh = scene->mMeshes[m];
      unsigned types = 0;
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const unsigned n = mesh->mFaces[f].mNumIndices;
        if (n == 0) throwInputError(path, "face " + std::to_string(f) + " has no vertex indices");
        types |= n == 1   ? aiPrimitiveType_POINT
                 : n == 2 ? aiPrimitiveType_LINE
                 : n == 3 ? aiPrimitiveType_TRIANGLE
                          : aiPrimitiveType_POLYGON;
      }
      mesh->mPrimitiveTypes = types;
    }
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_SortByPType);
  }
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    std::string why = importer.GetErrorString();
    throwInputError(path, "cannot read mesh: " + (why.empty() ? std::string("invalid file") : why));
  }
  Soup soup;
  if (md2Keyframe < 0 && scene->mNumAnimations > 0) {
    skin_import::SkinBuilder skins(scene, path);
    appendNode(scene, scene->mRootNode, aiMatrix4x4(), soup, path, &skins);
    soup.skeleton = std::make_shared<Skin>(skins.skeleton());
    poseSkinnedSoup(soup);
  } else {
    appendNode(scene, scene->mRootNode, aiMatrix4x4(), soup, path, nullptr);
  }
  if (soup.corners.empty()) throwInputError(path, "file has no triangles");
  return soup;
}

// Everything that reads what assimp gave: the import, the welding of its corners and the
// choice of the file's normals. It runs in the reader's child process.
detail::ImportedMesh importMesh(const std::string& path, int md2Frames) {
  std::vector<Soup> frames;
  if (md2Frames == 0) frames.push_back(importSoup(path, -1));
  for (int k = 0; k < md2Frames; ++k) frames.push_back(importSoup(path, k));
  if (md2Frames > 0) {
    for (const Soup& s : frames) {
      if (s.corners.size() != frames[0].corners.size()) {
        throwInputError(path, "MD2 keyframes disagree in triangle count");
      }
    }
  }
  const Soup& base = frames[0];
  const std::size_t cornerCount = base.corners.size();

  // Weld corners that agree exactly in every keyframe's position, the normal and the uv:
  // the key is their bytes, so welding is the same in every frame by construction.
  detail::ImportedMesh imported;
  Mesh& mesh = imported.mesh;
  std::unordered_map<std::string, std::uint32_t> index;
  std::vector<std::uint32_t> cornerVertex(cornerCount);
  std::vector<std::size_t> firstCorner;
  std::string key;
  for (std::size_t c = 0; c < cornerCount; ++c) {
    key.clear();
    for (const Soup& s : frames)
      key.append(reinterpret_cast<const char*>(&s.corners[c].position), sizeof(glm::vec3));
    if (base.hasNormals)
      key.append(reinterpret_cast<const char*>(&base.corners[c].normal), sizeof(glm::vec3));
    if (base.hasUvs)
      key.append(reinterpret_cast<const char*>(&base.corners[c].uv), sizeof(glm::vec2));
    if (base.skeleton) {
      // Corners that coincide at rest but move differently stay apart.
      key.append(reinterpret_cast<const char*>(&base.corners[c].bind), sizeof(glm::vec3));
      key.append(reinterpret_cast<const char*>(&base.corners[c].skin),
                 sizeof(skin_import::VertexSkin));
    }
    auto [it, inserted] = index.try_emplace(key, static_cast<std::uint32_t>(firstCorner.size()));
    if (inserted) firstCorner.push_back(c);
    cornerVertex[c] = it->second;
  }

  for (std::size_t c : firstCorner) {
    mesh.positions.push_back(base.corners[c].position);
    if (base.hasUvs) mesh.uvs.push_back(base.corners[c].uv);
  }
  for (std::size_t t = 0; t < cornerCount / 3; ++t) {
    mesh.triangles.emplace_back(cornerVertex[3 * t], cornerVertex[3 * t + 1],
                                cornerVertex[3 * t + 2]);
  }
  if (base.skeleton) {
    auto skin = std::make_shared<Skin>(*base.skeleton);
    for (std::size_t c : firstCorner) {
      skin->bindPositions.push_back(base.corners[c].bind);
      skin->joints.push_back(base.corners[c].skin.joints);
      skin->weights.push_back(base.corners[c].skin.weights);
    }
    mesh.skin = std::move(skin);
    mesh.framesPerSecond = kSkinFramesPerSecond;
  }
  if (frames.size() > 1) {
    mesh.framesPerSecond = 10.0;
    for (const Soup& s : frames) {
      std::vector<glm::vec3> ps;
      ps.reserve(firstCorner.size());
      for (std::size_t c : firstCorner) ps.push_back(s.corners[c].position);
      mesh.keyframes.push_back(std::move(ps));
    }
  }

  // The file's vertex normals when all present, finite and non-zero (else loadMesh
  // computes them from the faces).
  bool useFileNormals = base.hasNormals;
  if (useFileNormals) {
    for (std::size_t c : firstCorner) {
      const glm::vec3 n = base.corners[c].normal;
      const float len = glm::length(n);
      if (!std::isfinite(len) || len < 1e-12f) {
        useFileNormals = false;
        break;
      }
      mesh.normals.push_back(n / len);
    }
  }
  if (!useFileNormals) mesh.normals.clear();
  imported.normalsFromFile = useFileNormals;
  return imported;
}

}  // namespace

Mesh loadMesh(const std::string& path, MeshLoadReport* report) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throwInputError(path, "is a folder, not a mesh file");
  if (!std::filesystem::is_regular_file(path, ec)) throwInputError(path, "no such file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (size == 0) throwInputError(path, "file is empty");
  detail::guardReaders(path, size);

  // assimp runs in a child process: a fault of its readers is this file's error, not
  // the caller's crash (isolated_call.h).
  const int md2Frames = detail::isMd2(path) ? detail::md2FrameCount(path) : 0;
  detail::ImportedMesh imported;
  detail::callIsolated(
      path, "assimp",
      [&](detail::PipeWriter& out) { detail::writeImportedMesh(out, importMesh(path, md2Frames)); },
      [&](detail::PipeReader& in) { imported = detail::readImportedMesh(in); });
  Mesh mesh = std::move(imported.mesh);
  mesh.name = std::filesystem::path(path).stem().string();
  const bool useFileNormals = imported.normalsFromFile;
  if (!useFileNormals) mesh.normals = computeVertexNormals(mesh.positions, mesh.triangles);

  const std::size_t degenerate = validateMesh(mesh, path);
  if (report) {
    report->degenerateTriangles = degenerate;
    report->normalsFromFile = useFileNormals;
    report->keyframes = mesh.keyframes.size();
    report->skinJoints = mesh.skin ? mesh.skin->jointNode.size() : 0;
    report->animationSeconds = mesh.skin ? mesh.skin->durationSeconds : 0.0;
  }
  return mesh;
}

}  // namespace envlight
