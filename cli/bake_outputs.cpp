#include "bake_outputs.h"

#include <filesystem>
#include <functional>
#include <memory>

#include "envlight/core/atomic_file.h"
#include "envlight/core/cubemap.h"
#include "envlight/core/cubemap_io.h"
#include "envlight/core/error.h"
#include "envlight/core/image_io.h"
#include "envlight/core/latlong.h"

namespace envlight::cli {

namespace {

using DirectionalFunction = std::function<glm::dvec3(const glm::dvec3&)>;

ImageRGB sampleLatLong(const DirectionalFunction& f, int height) {
  ImageRGB image(2 * height, height);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < 2 * height; ++i)
      image.at(i, j) = glm::vec3(f(latlong::pixelCentreDirection(i, j, 2 * height, height)));
  return image;
}

// Removes the listed files unless dismissed: a bake that fails half-way leaves nothing,
// and neither does one interrupted half-way (each path is registered with the signal
// clean-up before it is written).
class WrittenFiles {
 public:
  ~WrittenFiles() {
    if (keep_) return;
    std::error_code ec;
    for (const std::string& p : paths_) std::filesystem::remove(p, ec);
  }
  void add(const std::string& p) {
    paths_.push_back(p);
    guards_.push_back(std::make_unique<RemovedOnSignal>(p));
  }
  void keep() {
    keep_ = true;
    for (auto& g : guards_) g->release();
  }

 private:
  std::vector<std::string> paths_;
  std::vector<std::unique_ptr<RemovedOnSignal>> guards_;
  bool keep_ = false;
};

}  // namespace

BakeFormat parseBakeFormat(const std::string& name) {
  if (name == "cube") return BakeFormat::Cube;
  if (name == "faces") return BakeFormat::Faces;
  if (name == "cross") return BakeFormat::Cross;
  if (name == "latlong") return BakeFormat::LatLong;
  throwUsageError("--format", "unknown format '" + name + "' (cube, faces, cross, latlong)");
}

void writeBakeOutputs(const std::string& dir, const sh::ShFile& file, const std::string& json,
                      BakeFormat format, int size) {
  const sh::ShRgb radiance = file.model.windowedResidual();
  const sh::ShRgb irradiance = sh::irradianceFromRadiance(radiance);
  const DirectionalFunction radianceAt = [&](const glm::dvec3& d) { return radiance.eval(d); };
  const DirectionalFunction irradianceAt = [&](const glm::dvec3& n) {
    glm::dvec3 e = irradiance.eval(n);
    for (const sh::Light& l : file.model.lights) e += sh::exactIrradiance(l, file.model.probe, n);
    return e;
  };
  const std::filesystem::path base(dir);
  WrittenFiles written;
  for (const auto& [name, f] :
       {std::pair{"radiance", radianceAt}, std::pair{"irradiance", irradianceAt}}) {
    const std::string path = (base / (std::string(name) + ".exr")).string();
    switch (format) {
      case BakeFormat::LatLong:
        written.add(path);
        writeLinearImage(path, sampleLatLong(f, size));
        break;
      case BakeFormat::Cube:
        written.add(path);
        writeCubemap(path, cubemapFromFunction(f, size), CubeLayout::Stacked);
        break;
      case BakeFormat::Cross:
        written.add(path);
        writeCubemap(path, cubemapFromFunction(f, size), CubeLayout::HorizontalCross);
        break;
      case BakeFormat::Faces: {
        const std::string pattern = (base / (std::string(name) + "_%s.exr")).string();
        for (CubeFace face : kCubeFaces) written.add(cubeFacePath(pattern, face));
        writeCubemap(pattern, cubemapFromFunction(f, size), CubeLayout::FaceFiles);
        break;
      }
    }
  }
  written.add((base / "sh.json").string());
  writeTextFileAtomically((base / "sh.json").string(), json);
  written.keep();
}

}  // namespace envlight::cli
