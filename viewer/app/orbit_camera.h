// The orbit camera: azimuth/elevation about the mesh's centre, a zoom factor on the
// framing distance and a pan in the camera plane (in mesh radii, so it scales with any
// mesh), turned into a viewer::Camera. Mouse gestures edit the OrbitPose.
#pragma once

#include "envlight/occlusion/mesh.h"
#include "envlight/viewer/camera.h"
#include "view_state.h"

namespace envlight::view {

viewer::Camera cameraFor(const OrbitPose& pose, const Bounds& bounds, float fovYDegrees = 40.0f);

// Mouse gestures, in pixels of motion (and wheel steps).
void orbitBy(OrbitPose& pose, float dxPixels, float dyPixels);
void panBy(OrbitPose& pose, float dxPixels, float dyPixels, int viewportHeight);
void zoomBy(OrbitPose& pose, float wheelSteps);
// Frame the mesh: keeps the angles, resets zoom and pan.
void frameMesh(OrbitPose& pose);

}  // namespace envlight::view
