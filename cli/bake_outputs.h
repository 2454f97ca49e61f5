// The files of a bake: sh.json plus radiance and irradiance maps in the chosen layout.
#pragma once

#include <string>

#include "envlight/sh/sh_json.h"

namespace envlight::cli {

enum class BakeFormat { Cube, Faces, Cross, LatLong };

// "cube" (one OpenEXR cube envmap: faces stacked +X..-Z, the envmap attribute set),
// "faces" (six files NAME_{px,nx,py,ny,pz,nz}.exr in OpenGL orientation), "cross" (a
// horizontal cross), "latlong"; throws Error(Usage, "--format") otherwise.
BakeFormat parseBakeFormat(const std::string& name);

// Writes DIR/sh.json, DIR/radiance.exr and DIR/irradiance.exr (for "faces":
// radiance_{px,nx,py,ny,pz,nz}.exr and the same for irradiance). radiance is the SH
// reconstruction of the windowed residual environment (the analytic lights are in
// sh.json, to be added exactly); irradiance is the whole model's: SH irradiance plus the
// lights' exact irradiance. `size` is the face size (lat-long: its height). Either every
// file is written or none is left.
void writeBakeOutputs(const std::string& dir, const sh::ShFile& file, const std::string& json,
                      BakeFormat format, int size);

}  // namespace envlight::cli
