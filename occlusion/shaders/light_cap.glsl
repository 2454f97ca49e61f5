// Analytic lights as a receiver sees them (sh/lights.cpp's capAsSeenFrom, in float):
// the cap's axis, angular radius (0: a delta light) and its facing irradiance. Shared by
// occlusion.comp.glsl (the per-light cone queries) and shade.comp.glsl (the lights'
// exact irradiance); inserted after their #version line by the pipeline.
struct Light {
  vec4 power;      // rgb: colour times intensity; w: sin(angular radius), distant sphere
  vec4 direction;  // distant: unit direction towards the light; w: angular radius (sphere)
  vec4 position;   // positioned: xyz; w: sphere radius
  vec4 spot;       // spot: unit axis it shines along; w: cos of its half angle. Polygon:
                   // xyz, the Newell normal of a positioned one's corners (its lit side)
  uvec4 kind;      // x: 0 directional, 1 sphere, 2 point, 3 spot, 4 polygon; y: positioned;
                   // z: a polygon's corner count
  vec4 corners[8];  // polygon: xyz, world positions (positioned) or directions (distant)
};
layout(std430, binding = 13) readonly buffer Lights { Light lights[]; };
uniform uint lightCount;

// A polygon's corner as a vector from the probe (sh::polygonAsSeenFrom).
vec3 polygonCorner(Light light, uint i, vec3 probe) {
  return light.kind.y == 1u ? light.corners[i].xyz - probe : light.corners[i].xyz;
}

// The angle between unit vectors by the chord, 2 asin(|a - b| / 2): accurate near 0.
float chordAngle(vec3 a, vec3 b) {
  return 2.0 * asin(min(1.0, 0.5 * length(a - b)));
}

// A polygon light's cone from the probe, occlusion/src/light_cone.cpp's polygonBoundingCone:
// about its solid-angle centroid (1/2) sum_i theta_i gamma_i, signed towards the corners,
// out to the farthest corner. False where the probe sees its back or lies in its plane.
bool polygonCone(Light light, vec3 probe, out vec3 axis, out float radius) {
  axis = vec3(0.0, 1.0, 0.0);
  radius = 0.0;
  if (light.kind.y == 1u && !(dot(light.spot.xyz, probe - light.corners[0].xyz) > 0.0))
    return false;
  uint count = light.kind.z;
  vec3 sum = vec3(0.0), middle = vec3(0.0);
  for (uint i = 0u; i < count; ++i) {
    vec3 a = normalize(polygonCorner(light, i, probe));
    vec3 b = normalize(polygonCorner(light, (i + 1u) % count, probe));
    vec3 g = cross(a, b);
    float s = length(g);
    if (s > 0.0) middle += g * (chordAngle(a, b) / s);
    sum += a;
  }
  if (dot(middle, sum) < 0.0) middle = -middle;
  if (!(length(middle) > 0.0)) return false;
  axis = normalize(middle);
  for (uint i = 0u; i < light.kind.z; ++i) {
    radius = max(radius, chordAngle(axis, normalize(polygonCorner(light, i, probe))));
  }
  return true;
}

// False where the light does not reach the probe (inside a sphere, outside a spot's
// cone, behind a polygon); the axis is then what capAsSeenFrom leaves in it. A polygon's
// cap is the cone bounding it (polygonCone) and its irradiance its radiance.
bool lightCap(uint l, vec3 probe, out vec3 axis, out float radius, out vec3 irradiance) {
  Light light = lights[l];
  axis = vec3(0.0, 1.0, 0.0);
  radius = 0.0;
  irradiance = vec3(0.0);
  if (light.kind.x == 4u) {
    irradiance = light.power.rgb;
    return polygonCone(light, probe, axis, radius);
  }
  if (light.kind.y == 0u) {
    axis = light.direction.xyz;
    radius = light.kind.x == 1u ? light.direction.w : 0.0;
    irradiance = light.power.rgb;
    return true;
  }
  vec3 toLight = light.position.xyz - probe;
  float d = length(toLight);
  if (!(d > light.position.w) || d == 0.0) return false;
  axis = toLight / d;
  radius = light.kind.x == 1u ? asin(light.position.w / d) : 0.0;
  irradiance = light.power.rgb / (d * d);
  if (light.kind.x == 3u) return dot(light.spot.xyz, -axis) >= light.spot.w;
  return true;
}
