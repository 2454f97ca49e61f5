#version 450 core
// The conformance probe of occlusion/shaders/kernel.glsl (gpu_kernel_conformance_test):
// one invocation per sample evaluates kernel function `probe` on the sample's four vec4
// arguments and writes one vec4. A new kernel function is one more case here and one
// more row in the test's table (same id).
layout(local_size_x = 64) in;

#include "kernel.glsl"
#define ENVLIGHT_FN
#include "union_coverage.glsl"

layout(std430, binding = 0) readonly buffer Arguments { vec4 arguments[]; };  // 4 per sample
layout(std430, binding = 1) writeonly buffer Results { vec4 results[]; };

uniform uint sampleCount;
uniform uint probe;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= sampleCount) return;
  vec4 a = arguments[4u * i], b = arguments[4u * i + 1u];
  vec4 c = arguments[4u * i + 2u], d = arguments[4u * i + 3u];
  vec4 r = vec4(0.0);
  switch (probe) {
    case 0u: r.x = capIntersection(a.x, a.y, a.z); break;
    case 1u: r.x = planarLens(a.x, a.y, a.z, min(a.x, a.y), capSolidAngle(min(a.x, a.y))); break;
    case 2u: r.x = capPairClosedForm(a.x, a.y, a.z, capSolidAngle(min(a.x, a.y))); break;
    case 3u: r.x = circularSegmentFraction(a.x); break;
    case 4u: r.x = fractionAbovePlane(a.x, a.y); break;
    case 5u: {  // p, n, c, m; area a.w; bunnell d.w > 0
      vec3 dir;
      r.w = viewDisk(a.xyz, b.xyz, c.xyz, d.xyz, a.w, d.w > 0.0, dir);
      r.xyz = r.w > 0.0 ? dir : vec3(0.0);  // an invisible disk's direction means nothing
      break;
    }
    case 6u: r.x = triangleSolidAngle(a.xyz, b.xyz, c.xyz); break;
    case 7u: r.xyz = triangleMeanVector(a.xyz, b.xyz, c.xyz); break;
    case 8u: {  // the part above the plane through the receiver with normal d
      float omega = 0.0;
      vec3 mean = vec3(0.0);
      addClippedTriangle(a.xyz, b.xyz, c.xyz, d.xyz, omega, mean);
      r = vec4(mean, omega);
      break;
    }
    case 9u: r.x = capRadiusOf(a.x); break;
    case 10u: r.x = capSolidAngle(a.x); break;
    case 11u: r.x = angleBetween(a.xyz, b.xyz); break;
    case 12u: r.x = acosAccurate(a.x); r.y = asinAccurate(a.x); break;
    case 13u: r.x = atan2Accurate(a.x, a.y); break;
    // union_coverage.glsl: the source the CPU compiles too; this holds the compilers' float
    // to each other (fused multiply-adds, division).
    case 14u: r.x = capSubCoverage(a.x, a.y, a.z, a.w, b.x); break;
    case 15u: r.x = quadSubCoverage(a.x); break;
    case 16u: r.x = capSine(a.x); break;
    case 17u: r.x = quadConeCoverage(a.x, a.y, a.z, a.w); break;
  }
  results[i] = r;
}
