// Polygon (rect) lights in the viewer: where they are drawn and how a rect is rebuilt when
// its centre or axes are edited (sh/polygon_light.h keeps a rect's corners from them).
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "envlight/sh/lights.h"

namespace envlight::view {

// The mean of the corners: a rect's centre (a world position, or a direction when distant).
glm::dvec3 polygonCentre(const sh::Light& light);

// A rect's corners again from `centre` and its kept half-extent axes (sh::setRectCorners);
// a polygon that is not a rect is moved by centre - polygonCentre (positioned) instead.
void placePolygon(sh::Light& light, const glm::dvec3& centre);

// What the "add" button and `light rect` start from: a positioned 1 x 1 rect at (0, 2, 0)
// facing down.
sh::Light defaultRect();

// The points the viewer marks for a polygon: its corners (positioned), or for a distant one
// its corner directions at `reach` from `centre` of the scene.
std::vector<glm::vec3> polygonMarkerPoints(const sh::Light& light, const glm::vec3& centre,
                                           float reach);

}  // namespace envlight::view
