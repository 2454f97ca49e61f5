// Analytic lights as a receiver sees them (sh/lights.cpp's capAsSeenFrom, in float):
// the cap's axis, angular radius (0: a delta light) and its facing irradiance. Shared by
// occlusion.comp.glsl (the per-light cone queries) and shade.comp.glsl (the lights'
// exact irradiance); inserted after their #version line by the pipeline.
struct Light {
  vec4 power;      // rgb: colour times intensity; w: sin(angular radius), distant sphere
  vec4 direction;  // distant: unit direction towards the light; w: angular radius (sphere)
  vec4 position;   // positioned: xyz; w: sphere radius
  vec4 spot;       // spot: unit axis it shines along; w: cos of its half angle
  uvec4 kind;      // x: 0 directional, 1 sphere, 2 point, 3 spot; y: positioned
};
layout(std430, binding = 13) readonly buffer Lights { Light lights[]; };
uniform uint lightCount;

// False where the light does not reach the probe (inside a sphere, outside a spot's
// cone); the axis is then what capAsSeenFrom leaves in it.
bool lightCap(uint l, vec3 probe, out vec3 axis, out float radius, out vec3 irradiance) {
  Light light = lights[l];
  axis = vec3(0.0, 1.0, 0.0);
  radius = 0.0;
  irradiance = vec3(0.0);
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
