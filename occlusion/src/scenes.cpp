#include "envlight/occlusion/scenes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include <glm/geometric.hpp>

#include "envlight/core/error.h"
#include "envlight/core/latlong.h"
#include "envlight/occlusion/skin.h"

namespace envlight {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// Indices of a (rows x cols) vertex grid as quads split into two CCW triangles.
// `wrapCols`/`wrapRows` join the last column/row to the first (closed surfaces).
void gridTriangles(Mesh& m, std::uint32_t base, int rows, int cols, bool wrapRows, bool wrapCols) {
  const int quadRows = wrapRows ? rows : rows - 1;
  const int quadCols = wrapCols ? cols : cols - 1;
  for (int r = 0; r < quadRows; ++r) {
    for (int c = 0; c < quadCols; ++c) {
      auto id = [&](int rr, int cc) {
        return base + std::uint32_t((rr % rows) * cols + (cc % cols));
      };
      const std::uint32_t a = id(r, c), b = id(r, c + 1), d = id(r + 1, c), e = id(r + 1, c + 1);
      m.triangles.emplace_back(a, d, b);
      m.triangles.emplace_back(b, d, e);
    }
  }
}

glm::vec3 torusPoint(float u, float v, float R, float r) {
  const float phi = 2.0f * kPi * u, theta = 2.0f * kPi * v;
  return {(R + r * std::cos(theta)) * std::cos(phi), r * std::sin(theta),
          -(R + r * std::cos(theta)) * std::sin(phi)};
}

}  // namespace

Mesh makeTorus(int ringSegments, int tubeSegments, float majorRadius, float minorRadius) {
  Mesh m;
  m.name = "torus";
  for (int i = 0; i < ringSegments; ++i) {
    for (int j = 0; j < tubeSegments; ++j) {
      const float u = float(i) / ringSegments, v = float(j) / tubeSegments;
      m.positions.push_back(torusPoint(u, v, majorRadius, minorRadius));
      const glm::vec3 centre = torusPoint(u, v, majorRadius, 0.0f);
      m.normals.push_back(glm::normalize(m.positions.back() - centre));
      m.uvs.emplace_back(u, v);
    }
  }
  gridTriangles(m, 0, ringSegments, tubeSegments, true, true);
  return m;
}

Mesh makePlane(int cells, float size) {
  Mesh m;
  m.name = "plane";
  const int n = cells + 1;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const float u = float(c) / cells, v = float(r) / cells;
      m.positions.emplace_back((u - 0.5f) * size, 0.0f, (v - 0.5f) * size);
      m.normals.emplace_back(0.0f, 1.0f, 0.0f);
      m.uvs.emplace_back(u, v);
    }
  }
  gridTriangles(m, 0, n, n, false, false);
  return m;
}

Mesh makeIcosphere(int levels, float radius) {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  std::vector<glm::vec3> ps = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                               {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                               {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<glm::uvec3> tris = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                  {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                  {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                  {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (glm::vec3& p : ps) p = glm::normalize(p);
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      auto [it, inserted] = midpoints.try_emplace(key, std::uint32_t(ps.size()));
      if (inserted) ps.push_back(glm::normalize(ps[a] + ps[b]));
      return it->second;
    };
    std::vector<glm::uvec3> next;
    for (const glm::uvec3& tri : tris) {
      const std::uint32_t ab = midpoint(tri.x, tri.y), bc = midpoint(tri.y, tri.z),
                          ca = midpoint(tri.z, tri.x);
      next.insert(next.end(), {{tri.x, ab, ca}, {tri.y, bc, ab}, {tri.z, ca, bc}, {ab, bc, ca}});
    }
    tris = std::move(next);
  }
  Mesh m;
  m.name = "icosphere";
  for (const glm::vec3& p : ps) {
    m.positions.push_back(p * radius);
    m.normals.push_back(p);
    // Spherical mapping (paper sec. 2: "spherical mapping" for meshes without UVs): the
    // lat-long mapping of core/latlong.h.
    m.uvs.emplace_back(glm::vec2(latlong::directionToUv(glm::dvec3(p))));
  }
  m.triangles = std::move(tris);
  return m;
}

void appendMesh(Mesh& scene, const Mesh& part, glm::vec3 translation) {
  const auto base = std::uint32_t(scene.positions.size());
  for (std::size_t i = 0; i < part.positions.size(); ++i) {
    scene.positions.push_back(part.positions[i] + translation);
    scene.normals.push_back(part.normals[i]);
    scene.uvs.push_back(part.uvs.empty() ? glm::vec2(0.0f) : part.uvs[i]);
  }
  for (const glm::uvec3& t : part.triangles) scene.triangles.push_back(t + glm::uvec3(base));
}

namespace {

// An axis-aligned box of edge `size` without its bottom face (it stands on the ground:
// a face lying on the floor is hidden and makes every occlusion method, ray tracing
// included, decide contact), each face a `cells` x `cells` grid with its own vertices
// (sharp edges keep face normals).
Mesh makeBox(int cells, float size) {
  Mesh box;
  const glm::vec3 axes[5] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& n : axes) {
    Mesh face = makePlane(cells, size);
    // Rotate the +Y facing plane so that +Y maps to n, keeping CCW winding outward.
    const glm::vec3 up(0, 1, 0);
    glm::vec3 tangent =
        std::abs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::normalize(glm::cross(up, n));
    glm::vec3 bitangent = glm::cross(tangent, n);  // right-handed (tangent, n, bitangent)
    for (std::size_t i = 0; i < face.positions.size(); ++i) {
      const glm::vec3 p = face.positions[i];
      face.positions[i] = p.x * tangent + p.z * bitangent + n * (0.5f * size);
      face.normals[i] = n;
    }
    appendMesh(box, face, glm::vec3(0.0f));
  }
  return box;
}

// A cylinder side about Y with a flat top cap (no bottom cap: it stands on the ground),
// `segments` around and `rings` up.
Mesh makeCylinder(int segments, int rings, float radius, float height) {
  Mesh side;
  for (int r = 0; r <= rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const float a = 2.0f * kPi * s / segments;
      const glm::vec3 n(std::cos(a), 0.0f, -std::sin(a));
      side.positions.push_back(n * radius + glm::vec3(0.0f, height * r / rings, 0.0f));
      side.normals.push_back(n);
      side.uvs.emplace_back(float(s) / segments, float(r) / rings);
    }
  }
  gridTriangles(side, 0, rings + 1, segments, false, true);
  // Triangles from gridTriangles face along d x b; flip so the side faces outward.
  for (glm::uvec3& t : side.triangles) std::swap(t.y, t.z);
  for (int cap = 1; cap < 2; ++cap) {
    const float y = cap ? height : 0.0f;
    const glm::vec3 n(0.0f, cap ? 1.0f : -1.0f, 0.0f);
    const auto centre = std::uint32_t(side.positions.size());
    side.positions.emplace_back(0.0f, y, 0.0f);
    side.normals.push_back(n);
    side.uvs.emplace_back(0.5f, 0.5f);
    for (int s = 0; s < segments; ++s) {
      const float a = 2.0f * kPi * s / segments;
      side.positions.emplace_back(radius * std::cos(a), y, -radius * std::sin(a));
      side.normals.push_back(n);
      side.uvs.emplace_back(0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a));
    }
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = centre + 1 + s, b = centre + 1 + (s + 1) % segments;
      if (cap)
        side.triangles.emplace_back(centre, a, b);
      else
        side.triangles.emplace_back(centre, b, a);
    }
  }
  return side;
}

}  // namespace

Mesh makeShapes() {
  Mesh scene;
  scene.name = "shapes";
  appendMesh(scene, makePlane(23, 6.0f), glm::vec3(0.0f));
  appendMesh(scene, makeIcosphere(3, 0.6f), {-1.2f, 0.6f, 0.0f});
  appendMesh(scene, makeBox(7, 1.0f), {1.2f, 0.5f, 0.0f});
  appendMesh(scene, makeCylinder(24, 6, 0.35f, 1.2f), {0.0f, 0.0f, -1.4f});
  appendMesh(scene, makeTorus(24, 12, 0.45f, 0.2f), {0.0f, 0.2f, 1.3f});
  return scene;
}

namespace {

// One wall of a room: a grid of `cu` x `cv` cells from `origin` along `u` and `v`, facing
// `inward`, without the cells whose centres fall in the window [w0, w1] (fractions of u, v),
// and without the grid points no kept cell uses (receivers on no surface).
void appendWall(Mesh& m, glm::vec3 origin, glm::vec3 u, glm::vec3 v, glm::vec3 inward, int cu,
                int cv, glm::vec2 w0 = glm::vec2(2.0f), glm::vec2 w1 = glm::vec2(2.0f)) {
  const auto kept = [&](int i, int j) {
    if (i < 0 || j < 0 || i >= cu || j >= cv) return false;
    const glm::vec2 c((i + 0.5f) / cu, (j + 0.5f) / cv);
    return !(c.x > w0.x && c.x < w1.x && c.y > w0.y && c.y < w1.y);
  };
  std::vector<std::uint32_t> index(std::size_t(cu + 1) * std::size_t(cv + 1));
  for (int j = 0; j <= cv; ++j) {
    for (int i = 0; i <= cu; ++i) {
      if (!kept(i - 1, j - 1) && !kept(i, j - 1) && !kept(i - 1, j) && !kept(i, j)) continue;
      index[std::size_t(j) * (cu + 1) + i] = std::uint32_t(m.positions.size());
      m.positions.push_back(origin + u * (float(i) / cu) + v * (float(j) / cv));
      m.normals.push_back(inward);
      m.uvs.emplace_back(float(i) / cu, float(j) / cv);
    }
  }
  const bool flip = glm::dot(glm::cross(u, v), inward) < 0.0f;
  const auto id = [&](int i, int j) { return index[std::size_t(j) * (cu + 1) + i]; };
  for (int j = 0; j < cv; ++j) {
    for (int i = 0; i < cu; ++i) {
      if (!kept(i, j)) continue;  // the window
      const std::uint32_t a = id(i, j), b = id(i + 1, j), d = id(i + 1, j + 1), e = id(i, j + 1);
      if (flip) {
        m.triangles.emplace_back(a, d, b);
        m.triangles.emplace_back(a, e, d);
      } else {
        m.triangles.emplace_back(a, b, d);
        m.triangles.emplace_back(a, d, e);
      }
    }
  }
}

}  // namespace

Mesh makeRoom(int cellsPerMetre) {
  Mesh m;
  m.name = "room";
  const float w = 4.0f, h = 2.8f, half = 0.5f * w;
  const int cw = std::max(1, int(std::lround(w * cellsPerMetre)));
  const int ch = std::max(1, int(std::lround(h * cellsPerMetre)));
  const glm::vec3 x(w, 0, 0), y(0, h, 0), z(0, 0, w);
  appendWall(m, {-half, 0, -half}, x, z, {0, 1, 0}, cw, cw);   // floor
  appendWall(m, {-half, h, -half}, x, z, {0, -1, 0}, cw, cw);  // ceiling
  appendWall(m, {-half, 0, -half}, z, y, {1, 0, 0}, cw, ch);   // x = -2
  appendWall(m, {half, 0, -half}, z, y, {-1, 0, 0}, cw, ch);   // x = +2
  appendWall(m, {-half, 0, -half}, x, y, {0, 0, 1}, cw, ch);   // z = -2
  // z = +2, with a window 1.6 m wide and 1.2 m high, its sill at 0.9 m.
  appendWall(m, {-half, 0, half}, x, y, {0, 0, -1}, cw, ch, {0.3f, 0.9f / h}, {0.7f, 2.1f / h});
  // A table-sized box on the floor, casting the contact shadows rooms have.
  appendMesh(m, makeBox(std::max(1, int(std::lround(0.8f * cellsPerMetre))), 0.8f),
             {-0.6f, 0.4f, -0.5f});
  return m;
}

Mesh makeTwistingTorus(int frames) {
  Mesh m = makeTorus();
  m.name = "twisting-torus";
  // Stand the torus on its rim: rotate +Y (its axis) to +Z, then lift it onto y = 0.
  auto stand = [](glm::vec3 p) { return glm::vec3(p.x, -p.z + 1.4f, p.y); };
  for (glm::vec3& n : m.normals) n = glm::vec3(n.x, -n.z, n.y);
  std::vector<glm::vec3> rest = m.positions;
  for (glm::vec3& p : rest) p = stand(p);
  m.framesPerSecond = 30.0;
  for (int f = 0; f < frames; ++f) {
    const float amplitude = (kPi / 3.0f) * std::sin(2.0f * kPi * f / frames);
    std::vector<glm::vec3> ps(rest.size());
    for (std::size_t i = 0; i < rest.size(); ++i) {
      const glm::vec3 p = rest[i];
      const float a = amplitude * (p.y - 1.4f) / 1.4f;  // twist grows with height off centre
      ps[i] = {std::cos(a) * p.x + std::sin(a) * p.z, p.y, -std::sin(a) * p.x + std::cos(a) * p.z};
    }
    m.keyframes.push_back(std::move(ps));
  }
  m.positions = m.keyframes[0];
  m.normals = computeVertexNormals(m.positions, m.triangles);
  return m;
}

Mesh makeBendingTube() {
  constexpr int kAlong = 32, kAround = 16;
  constexpr float kRadius = 0.2f, kHeight = 0.5f;
  Mesh tube;
  for (int a = 0; a < kAlong; ++a) {
    const float x = -1.0f + 2.0f * float(a) / float(kAlong - 1);
    for (int r = 0; r < kAround; ++r) {
      const float phi = 2.0f * kPi * float(r) / float(kAround);
      const glm::vec3 n(0.0f, std::cos(phi), std::sin(phi));
      tube.positions.push_back(glm::vec3(x, kHeight, 0.0f) + kRadius * n);
      tube.normals.push_back(n);
      tube.uvs.emplace_back(float(a) / float(kAlong - 1), float(r) / float(kAround));
    }
  }
  gridTriangles(tube, 0, kAlong, kAround, false, true);
  Mesh m;
  m.name = "bending-tube";
  appendMesh(m, tube, glm::vec3(0.0f));
  appendMesh(m, makePlane(16, 3.0f), glm::vec3(0.0f));

  // Skeleton: a static root (the ground's joint), the tube's base and its elbow at x = 0,
  // which bends by up to 70 degrees about Z and back over two seconds.
  auto skin = std::make_shared<Skin>();
  skin->nodes.resize(3);
  skin->nodes[1].parent = 0;
  skin->nodes[1].restLocal = glm::mat4(1.0f);
  skin->nodes[1].restLocal[3] = glm::vec4(0.0f, kHeight, 0.0f, 1.0f);
  skin->nodes[2].parent = 1;
  const glm::vec3 noTranslation(0.0f), unitScale(1.0f);
  skin->nodes[2].translation = {{0.0, noTranslation}};
  skin->nodes[2].scale = {{0.0, unitScale}};
  const float bend = 70.0f * kPi / 180.0f;
  skin->nodes[2].rotation = {{0.0, glm::quat(1.0f, 0.0f, 0.0f, 0.0f)},
                             {1.0, glm::angleAxis(bend, glm::vec3(0.0f, 0.0f, 1.0f))},
                             {2.0, glm::quat(1.0f, 0.0f, 0.0f, 0.0f)}};
  glm::mat4 lower(1.0f);
  lower[3] = glm::vec4(0.0f, -kHeight, 0.0f, 1.0f);  // inverse of the joints' bind pose
  skin->jointNode = {0, 1, 2};
  skin->inverseBind = {glm::mat4(1.0f), lower, lower};
  skin->durationSeconds = 2.0;
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const glm::vec3 p = m.positions[v];
    skin->bindPositions.push_back(p);
    if (v < tube.positions.size()) {
      // Blend from the base to the elbow over |x| < 0.3: a smooth bend, two joints each.
      const float u = std::clamp((p.x + 0.3f) / 0.6f, 0.0f, 1.0f), w = u * u * (3.0f - 2.0f * u);
      skin->joints.emplace_back(1u, 2u, 0u, 0u);
      skin->weights.emplace_back(1.0f - w, w, 0.0f, 0.0f);
    } else {
      skin->joints.emplace_back(0u, 0u, 0u, 0u);
      skin->weights.emplace_back(1.0f, 0.0f, 0.0f, 0.0f);
    }
  }
  m.skin = std::move(skin);
  m.framesPerSecond = 30.0;
  return m;
}

std::vector<std::string> builtinSceneNames() {
  return {"torus", "shapes", "room", "twisting-torus", "bending-tube"};
}

Mesh makeBuiltinScene(const std::string& name) {
  if (name == "torus") return makeTorus();
  if (name == "shapes") return makeShapes();
  if (name == "room") return makeRoom();
  if (name == "twisting-torus") return makeTwistingTorus();
  if (name == "bending-tube") return makeBendingTube();
  std::string valid;
  for (const std::string& n : builtinSceneNames()) valid += (valid.empty() ? "" : ", ") + n;
  throwUsageError("--scene", "unknown scene '" + name + "' (valid: " + valid + ")");
}

}  // namespace envlight
