// The union kernel's coverage of one sub-direction (docs/design.md, "The union kernel"),
// in the subset of GLSL that is also C++: occlusion/src/union_kernel.h includes this file
// with ENVLIGHT_FN = inline and GLM's vec3, dot, min, max and clamp; occlusion.comp.glsl
// includes it with ENVLIGHT_FN empty. One source for the CPU and the GPU.
//
// A sub-direction is a small cell of the hemisphere taken as a cap of its own solid angle:
// 1 - cos of its angular radius `yb` (= its solid angle / 2 pi) and the sine `sb`. An
// occluder is a cap of solid angle 2 pi ya (ya = 1 - cos a) and sine sa about a direction
// whose cosine with the sub-direction's centre is x.
//
// The exact coverage (the lens of the two caps over the sub-direction's solid angle) is a
// plateau of min(1, ya / yb) while one cap holds the other, falling to 0 once they part.
// It is replaced by a trapezoid in x: 1 at x >= cos(a - b) ... 0 at x <= cos(a + b),
// scaled by the plateau h chosen so that the integral over the sphere equals the
// occluder's solid angle exactly (a function of x alone integrates as 2 pi dx):
//   2 pi h (1 - cos a cos b) = 2 pi (1 - cos a)  =>  h = ya / (1 - cos a cos b),
// and 1 - cos a cos b = ya + yb - ya yb without cancellation. So the coverage summed over
// the sub-directions is the occluder's solid angle, whatever its size against theirs, and
// no transcendental function is evaluated per sub-direction.
ENVLIGHT_FN float capSubCoverage(float x, float ya, float sa, float yb, float sb) {
  float oneMinusCc = ya + yb - ya * yb;  // 1 - cos a cos b
  float width = 2.0f * sa * sb;          // the ramp's width in x: cos(a - b) - cos(a + b)
  float u = x - 1.0f + oneMinusCc + 0.5f * width;  // x - cos(a + b)
  // h clamp(u / width, 0, 1), h = ya / (1 - cos a cos b), with one division.
  return min(1.0f, clamp(ya * u, 0.0f, ya * width) / max(oneMinusCc * width, 1e-30f));
}

// A cell's occluded fraction from its sub-directions' union `unionMean` (the mean of
// min(1, per sub-direction)) and the cell's own summed coverage per side, `sumMean` (the
// larger of the two sides' mean coverage). The pieces of one surface tile it, but their
// caps tile it only on average: sub-directions a little over and a little under, and the
// union keeps the shortfalls. Inside a closed surface (an inside-out torus, a room) that
// leaked 9 % of the sky (AO 0.089 where the rays see 0) through walls the rays see solid.
// A cell the union finds mostly covered is taken as covered as far as its summed coverage
// says (the per-cell sum counts overlap twice, but mostly in cells the union finds partly
// covered, where it is kept): blended in from a union of 0.5 to 1, which brings the
// inside-out torus to 0.031 and costs the scans 0.001-0.003 of AO MAE (docs/results.md;
// from 0.75 the torus read 0.048).
ENVLIGHT_FN float cellOccluded(float unionMean, float sumMean) {
  float t = clamp((unionMean - 0.5f) / 0.5f, 0.0f, 1.0f);
  float w = t * t * (3.0f - 2.0f * t);
  return unionMean + w * max(0.0f, min(1.0f, sumMean) - unionMean);
}

// cellOccluded's blend wants about 16 sub-directions: over fewer, the caps' summed coverage
// swings above and below the cell from cell to cell, and min(1, sum) keeps the swings
// below, so a closed room leaked sky at 64 cells of 4 sub-directions (AO bias +0.021 against
// +0.002 at 16 cells: docs/results.md). Small cells are therefore blended in blocks
// (sub_directions.h's blendSide): the block's union and sums give its occluded fraction,
// and each cell keeps its own union plus a share of the block's lift in proportion to what
// it leaves open, so the cells' mean is the block's fraction and none passes 1.
ENVLIGHT_FN float blockCellOccluded(float cellUnion, float blockUnion, float blockOccluded) {
  float open = 1.0f - blockUnion;
  return open > 0.0f
             ? min(1.0f, cellUnion + (blockOccluded - blockUnion) * ((1.0f - cellUnion) / open))
             : cellUnion;
}

// The sine of the angular radius of a cap of solid angle omega (0 .. 4 pi) by the half
// angle, sin a = 2 sin(a / 2) cos(a / 2) with sin^2(a / 2) = omega / 4 pi: accurate for the
// tiny caps of far occluders, where 1 - cos a would cancel.
ENVLIGHT_FN float capSine(float omega) {
  float s2 = clamp(omega / 12.566370614359172f, 0.0f, 1.0f);
  return 2.0f * sqrt(s2 * (1.0f - s2));
}

// The coverage of a sub-direction by a near-field quad (a spherical polygon through its
// four edge planes), from the least of the sub-direction's signed distances to those
// planes (dot products with their unit inward normals, ~ the angle inside the edge). A
// point test, softened over kQuadEdgeWidth so that the CPU and the GPU, whose dot
// products round differently, never disagree by a whole sub-direction on an edge; the
// width (0.06 degrees) is far below a sub-direction's (about 4 degrees at 16 cells).
const float kQuadEdgeWidth = 1e-3f;
ENVLIGHT_FN float quadSubCoverage(float minEdgeDistance) {
  return clamp(0.5f + minEdgeDistance / kQuadEdgeWidth, 0.0f, 1.0f);
}

// quadSubCoverage within the quad's bounding cone (cosine axisCos of the sample with its
// axis; cos / sin of its spread). Seen nearly edge-on, a quad's four edge planes nearly
// coincide and the soft edges admit a band along the whole great circle through it: on the
// room, samples 42 degrees from a quad 7 degrees wide. The cell cull cut that band where a
// cell ended, so the AO hung on the cell grid (up to 2e-4 between 16 and 64 cells). The
// cone ends it where the quad ends: whole out to half a soft edge's width past the cone
// (as far as the soft edges reach a true quad's samples), then ramped to 0 over the next
// half, in cosine (cos(a + e) ~ cos a - e sin a) so that the CPU and the GPU never differ
// by a whole sub-direction there; all within the cull's slack (1e-3), so the cull never
// drops coverage the raster would find.
ENVLIGHT_FN float quadConeCoverage(float minEdgeDistance, float axisCos, float cosSpread,
                                   float sinSpread) {
  float halfWidth = 0.5f * kQuadEdgeWidth * sinSpread;
  float cone = clamp((axisCos - (cosSpread - 2.0f * halfWidth)) / max(halfWidth, 1e-12f), 0.0f,
                     1.0f);
  return cone * quadSubCoverage(minEdgeDistance);
}

// Whether a cone (cos / sin of its angular radius, its axis at cosine d with a cell's
// centre) can reach a cell whose sub-caps lie within `bound` (cos / sin) of that centre:
// their angle is below the sum of the radii. When the sum reaches pi every cell is
// reached (cos a <= -cos b; the least cosine is then below any d). Branch-free (a
// selection, not `||`), so the CPU's cull tests all cells in one vectorised loop.
ENVLIGHT_FN bool coneReaches(float d, float ca, float sa, float cb, float sb) {
  float least = ca <= -cb ? -2.0f : ca * cb - sa * sb;
  return d > least;
}

// The cosine of a near-field polygon's bounding cone for the cell cull, from the least
// cosine of its corners' directions to its axis (their normalised sum, `sumLength` long
// before normalising). A cap that holds the corners holds the polygon only while the cap
// is convex, no wider than a hemisphere. A polygon passing right over the receiver is
// wider (its corners lie around it and their directions sum to almost nothing): -1, every
// cell (UnionKernel.QuadsWiderThanAHemisphereReachEveryCellTheyCover: the cap through the
// corners missed cells such a quad covers).
ENVLIGHT_FN float polygonSpread(float sumLength, float leastCos) {
  return sumLength > 0.0f && leastCos >= 1e-3f ? leastCos : -1.0f;
}

// With the exact near field, a receiver is the point a hair off its disk's centre along its
// normal: kReceiverLift of its disk radius (sqrt(area / pi)), as the ray reference starts
// its rays a hair off the surface, and from there it sees its own piece of mesh too.
//   - At the vertex itself, geometry that passes through it or within float precision of
//     it (a T-junction, parts of a scan that touch or interpenetrate, coincident faces) is
//     seen edge-on from the wrong side as often as not, and one such quad covers a whole
//     wedge of the hemisphere: on the Wuson scan, vertices lying within 1e-5 of another
//     part's triangle read AO 0 where the rays see 0.8. Lifted, they see what rays see.
//   - At a concave crease (a room's corners and edges, the folds of a character) the
//     vertex normal leans over the faces, and the part of its hemisphere that dives into
//     them is occluded for the rays; at the vertex the faces are edge-on and hid nothing
//     (a 10 x 10 room read AO MAE 0.057, p95 0.26). The receiver's own piece, seen from
//     the lifted point, is that wedge: 0.009, p95 0.018 (docs/results.md). Only the cells
//     see it: through a light's 16 cone samples the GPU and the CPU read it up to 4.6e-3
//     apart on an animated torus (not understood), and a light that low on the horizon
//     carries little irradiance.
const float kReceiverLift = 0.01f;
ENVLIGHT_FN float receiverLift(float area) {
  return kReceiverLift * sqrt(max(area, 0.0f) / 3.14159265358979f);
}

