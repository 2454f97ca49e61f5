// Analytic lights (docs/conventions.md, "Lights") and what a probe at one position sees of
// them: their SH projection, their exact irradiance and radiance.
//
// Units. Every light has an RGB `color` times a scalar `intensity`; their product is
//   directional        irradiance E on a surface facing the light (a Lambertian surface
//                      of albedo a facing it exits a E / pi)
//   sphere, distant    the same E, from a sphere of angular radius `angularRadius`
//   sphere, positioned radiant intensity I (as a point light of the same power): the
//                      probe at distance d sees E = I / d^2 on a surface facing it
//   point              radiant intensity I, E = I / d^2 (a sphere of radius 0)
//   spot               radiant intensity I inside the cone, 0 outside
//   hemisphere         radiance of the sky (above the plane normal to `up`); `ground`
//                      is the radiance below
//   polygon, rect      radiance of a flat convex polygon (polygon_light.h): positioned,
//                      world-space vertices, lit on the side they wind counter-clockwise
//                      around; distant, vertices are directions (a polygon on the sky)
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "envlight/sh/coefficients.h"

namespace envlight::sh {

enum class LightType { Directional, Sphere, Point, Spot, Hemisphere, Polygon };

struct Light {
  LightType type = LightType::Directional;
  glm::dvec3 color{1.0};
  double intensity = 1.0;
  // Directional and distant sphere: the unit direction the light comes from.
  glm::dvec3 direction{0.0, 1.0, 0.0};
  double angularRadius = 0.0;  // radians, distant sphere
  // Positioned sphere, point and spot.
  bool positioned = false;
  glm::dvec3 position{0.0};
  double radius = 0.0;                  // sphere radius (world units)
  glm::dvec3 spotAxis{0.0, -1.0, 0.0};  // spot: the direction it shines towards
  double coneAngle = 0.0;               // spot: half angle, radians
  // Hemisphere.
  glm::dvec3 up{0.0, 1.0, 0.0};
  glm::dvec3 ground{0.0};
  // Polygon: the corners, in order (world positions when `positioned`, else directions from
  // the probe); a rect keeps its centre (`position`, or `direction` when distant) and its
  // two half-extent axes, and is written back as one. Distant polygons also carry in
  // `direction` / `angularRadius` the cone that bounds them (for sameSource, extract.h).
  std::vector<glm::dvec3> vertices;
  bool rect = false;
  glm::dvec3 rectAxes[2] = {glm::dvec3(0.0), glm::dvec3(0.0)};
  std::string name;  // optional, for reports
};

// What the probe at `probe` sees of a light (not a polygon: polygonAsSeenFrom): a uniform cap of
// angular radius `radius` around `axis` whose irradiance on a surface facing it is `irradiance` (a
// delta when radius = 0), or for a hemisphere light its sky/ground radiances. `visible` is false
// for a spot light pointing away from the probe or a light at the probe itself.
struct CapView {
  bool visible = false;
  glm::dvec3 axis{0.0, 1.0, 0.0};
  double radius = 0.0;
  glm::dvec3 irradiance{0.0};
};
CapView capAsSeenFrom(const Light& light, const glm::dvec3& probe);

// The light's SH projection at the probe, order L (exact for caps and hemispheres:
// zonal coefficients of a cap, Sloan 2008 "Stupid SH tricks", rotated to the axis).
ShRgb projectLight(const Light& light, const glm::dvec3& probe, int order);

// Exact irradiance on a surface with unit normal n at the probe, with the horizon
// (the sphere-cap form factor of Snyder 1996, in the form of Lagarde & de Rousiers 2014
// "Moving Frostbite to PBR", eq. 88; the hemisphere in closed form).
glm::dvec3 exactIrradiance(const Light& light, const glm::dvec3& probe, const glm::dvec3& n);

// Exact radiance arriving from unit direction d (a cap's radiance inside it; 0 for a
// delta light, which has no finite radiance).
glm::dvec3 exactRadiance(const Light& light, const glm::dvec3& probe, const glm::dvec3& d);

// Zonal coefficients z_l = integral of a unit-radiance cap of angular radius `radius`
// about the pole against Y_l0, l = 0..order.
std::vector<double> capZonalCoefficients(double radius, int order);

// A band-limited lobe as a function of the angle gamma to its axis:
// f(gamma) = sum_l sqrt((2l + 1) / (4 pi)) z_l P_l(cos gamma); what an order-L SH
// reconstruction of a zonal light looks like, as a 1-D function for per-receiver use.
double bandLimitedLobe(const std::vector<double>& zonal, double cosGamma);

// Parses lights.json text (docs/cli.md, "lights.json"); throws Error(Input) naming `source`,
// the field and the line. Returns the lights and sets `probe` from "probe_position".
std::vector<Light> parseLightsJson(const std::string& text, const std::string& source,
                                   glm::dvec3& probe);

// The JSON form of a light, as parseLightsJson reads it back.
std::string lightTypeName(LightType type);

}  // namespace envlight::sh
