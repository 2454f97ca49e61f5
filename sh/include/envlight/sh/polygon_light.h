// Polygon lights: a flat convex polygon of uniform radiance L (color x intensity), exact.
//
// Irradiance by Lambert's formula (J. H. Lambert, Photometria, 1760; in graphics Arvo 1995,
// "Applications of irradiance tensors to the simulation of non-Lambertian phenomena", eq. 2):
// for the polygon's corners p_i as seen from the receiver, the part above the receiver's
// horizon (the polygon clipped by the plane n . x = 0, exact since its edges project to
// great arcs) gives
//   E(n) = L / 2 * | sum_i theta_i (n . gamma_i) |,
//   theta_i = angle between p_i and p_i+1,  gamma_i = normalise(p_i x p_i+1).
// A polygon filling the hemisphere gives pi L; the SH projection integrates Y_lm over the
// polygon's solid angle numerically (fine sub-triangles, each weighted by its exact solid
// angle, Van Oosterom & Strackee 1983), good to ~1e-4 of the light's flux at order 8.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "envlight/sh/coefficients.h"
#include "envlight/sh/lights.h"

namespace envlight::sh {

// Solid angle of the spherical triangle of directions a, b, c, any length (Van Oosterom &
// Strackee 1983).
double triangleSolidAngle(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// Newell's normal of a polygon (not normalised): its direction follows the right-hand rule
// about the corners' order, and it is well defined for any planar polygon.
glm::dvec3 newellNormal(const std::vector<glm::dvec3>& corners);

// The polygon's corners as vectors from `probe` (for a distant polygon, its directions),
// or nothing when the probe sees its back (positioned, one-sided) or lies in its plane.
// A positioned polygon's run counter-clockwise as the probe sees them; a distant one's as
// listed, either way round.
std::vector<glm::dvec3> polygonAsSeenFrom(const Light& light, const glm::dvec3& probe);

// The same, counter-clockwise as the probe sees them (the polygon's inside on the left of
// each edge, seen from the sphere's centre): the orientation that insidePolygon reads.
std::vector<glm::dvec3> orientedPolygon(const Light& light, const glm::dvec3& probe);

// E / L of a convex polygon with corners `p` (vectors from the receiver) on a receiver of
// unit normal n, horizon included; 0 when it lies below the horizon.
double polygonIrradianceFactor(const std::vector<glm::dvec3>& p, const glm::dvec3& n);

// Solid angle of the convex polygon with corners `p` (vectors from the viewer), listed
// either way round.
double polygonSolidAngle(const std::vector<glm::dvec3>& p);

// Whether unit direction d passes through the simple spherical polygon with corners `p`
// (counter-clockwise as seen from the centre: orientedPolygon), convex or not, of any
// solid angle: listed the other way round, the corners bound the rest of the sphere.
bool insidePolygon(const std::vector<glm::dvec3>& p, const glm::dvec3& d);

// Adds the SH projection of radiance `radiance` over the polygon `p` to `sh`.
void addPolygonProjection(ShRgb& sh, const std::vector<glm::dvec3>& p, const glm::dvec3& radiance);

// A rect's corners c + u + v, c - u + v, c - u - v, c + u - v (counter-clockwise about
// u x v), and a distant rect's bounding cone (direction, angular radius) in `light`.
void setRectCorners(Light& light, const glm::dvec3& centre, const glm::dvec3& u,
                    const glm::dvec3& v);

}  // namespace envlight::sh
