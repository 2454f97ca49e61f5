// Band-wise SH windowing against ringing (Gibbs oscillations), and the automatic choice of
// the weakest window that makes a reconstruction non-negative everywhere.
//
// A window multiplies every coefficient of band l by a factor w_l (w_0 = 1). That is a
// convolution with the zonal kernel sum_l (2l + 1) / (4 pi) w_l P_l (Funk-Hecke), so it
// commutes with rotation and keeps the mean (Sloan 2008, "Stupid Spherical Harmonics (SH)
// Tricks", GDC, on windowing with Hann and Lanczos factors of a width w; Sloan 2017,
// "Deringing Spherical Harmonics", SIGGRAPH Asia technical brief).
//
// Every family takes a `strength` >= 0; strength 0 is no window (all factors 1) and each
// factor w_l falls monotonically as the strength grows, so "weaker" and "stronger" are
// well defined. With L the order (bands 0..L) and x = strength * l / (L + 1):
//   Hann      w_l = (1 + cos(pi x)) / 2 for x < 1, else 0   Sloan 2008 (window width
//   Lanczos   w_l = sin(pi x) / (pi x)  for x < 1, else 0   W = (L + 1) / strength)
//   Gaussian  w_l = exp(-strength * l (l + 1))              the heat kernel on the sphere
// Strength 1 is the width Sloan 2008 suggests, the SH order in his convention (bands
// 0..n-1), i.e. W = L + 1; the factors are clamped to 0 past the window's first zero (the
// raised cosine would rise again, the sinc turn negative). The Gaussian is
// exp(strength * Laplacian): Y_lm are eigenfunctions of the Laplace-Beltrami operator with
// eigenvalue -l (l + 1), so it is diffusion for time `strength` and never cuts a band off
// (the "Gauss window" of spherical smoothing, e.g. Khalid, Kennedy & Durrani 2014, "On the
// choice of window for spatial smoothing of spherical data", ICASSP).
#pragma once

#include <limits>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "envlight/sh/coefficients.h"
#include "envlight/sh/sphere_minimum.h"

namespace envlight::sh {

enum class WindowKind {
  None,      // all factors 1
  Hann,      // raised cosine (Sloan 2008)
  Lanczos,   // sinc, the sigma factors (Sloan 2008)
  Gaussian,  // heat kernel exp(-strength l (l + 1)); the family `Auto` searches
  Auto,      // the weakest Gaussian window that leaves no negative value (autoWindow)
};

// The family autoWindow searches by default and that windowFactors uses for `Auto`.
// Sloan 2017 solves for the window that makes the function non-negative by minimising a
// univariate polynomial (three bands, rotated to the optimal linear direction; its code, as
// ported in Unity HDRP and Filament's cmgen, bisects a one-parameter window family on the
// sign of that minimum). The family is ours to pick; the Gaussian is the one for which the
// search is well posed at any order, and it costs the least detail:
//  - exp(-lambda l (l + 1)) applied to any function is heat flow for time lambda, and by
//    the parabolic minimum principle the minimum over the sphere never decreases as lambda
//    grows. So the non-negative strengths are exactly [lambda*, infinity): the bisection
//    finds the weakest one, and every stronger window stays non-negative. Hann and
//    Lanczos are not monotone, because their cut-off drops whole bands as the width
//    shrinks (sky.exr at order 8, Hann: non-negative at strengths 1.5-2.6 and 2.9-3.2,
//    negative at 2.7-2.8 and 3.3-4.7, non-negative again from 4.8).
//  - At each family's weakest non-negative strength, on the four bundled maps at orders
//    2-8, the Gaussian changes the coefficients least (relative L2 change of bands >= 1) in
//    24 of the 28 cases and ties in one; Hann is smaller for sky.exr at orders 3-5 (by at
//    most 0.08: 0.60 against 0.68 at order 3). Ranges: Gaussian 0.11-0.85, Hann
//    0.11-0.98, Lanczos 0.11-0.99, which on the sun maps keeps bands 0 and 1 only.
inline constexpr WindowKind kAutoWindowFamily = WindowKind::Gaussian;

// "none" | "hann" | "lanczos" | "gauss" | "auto" (exact, lower case). Throws
// Error(Usage, "--window") naming the accepted names for anything else.
WindowKind parseWindowKind(std::string_view name);

// The name parseWindowKind accepts for `kind`.
std::string_view windowKindName(WindowKind kind);

// w_0..w_order of `kind` at `strength` (see the top of this file); Auto means
// kAutoWindowFamily, None ignores the strength. Throws Error(Usage, "--window") for a
// negative or non-finite strength or an order outside 0..kMaxOrder.
std::vector<double> windowFactors(WindowKind kind, int order, double strength);

// Coefficients of band l scaled by factors[l]. Throws Error(Usage, "--window") unless
// factors.size() == order + 1.
ShRgb applyWindow(const ShRgb& sh, const std::vector<double>& factors);

struct AutoWindowResult {
  double strength = 0.0;        // of `family`; 0 when nothing needed windowing
  std::vector<double> factors;  // w_0..w_order, all 1 at strength 0
  double minimumBefore = 0.0;   // minimumOverSphere of the input ("ringing" when < 0)
  double minimumAfter = 0.0;    // minimumOverSphere of applyWindow(input, factors)
  WindowKind family = kAutoWindowFamily;
};

// The weakest window of `family` (Hann, Lanczos or Gaussian; Auto means
// kAutoWindowFamily) whose result is non-negative over the whole sphere in all three
// channels: Sloan 2017's search generalised from three bands to any order. A scan over
// the strength brackets the first non-negative window (Gaussian: lambda doubling from
// 1 / ((L + 1)(L + 2)); Hann, Lanczos: 64 equal steps up to L + 1, so for these
// non-monotone families "weakest" holds to that resolution), a bisection narrows the
// bracket to 1e-3 of the strength, and a final full search (minimumAfter) confirms the
// result, re-bisecting above it should it find what a step missed. Every search also
// restarts Newton from where the earlier ones ended, since minima move continuously with
// the strength. Non-negative means >= -1e-10 times the brightest channel's mean (or the
// rounding bound of the sums where that is larger; window.cpp); minimumAfter is within
// twice that, five times inside the -1e-9 * mean callers may rely on. An input that is already
// non-negative comes back with strength 0 and factors all 1. The strongest windows leave band 0
// only, so a solution exists whenever every channel's mean is positive; otherwise the result is the
// strongest window tried and minimumAfter stays negative. Throws Error(Usage, "--window") for
// family None.
//
// With `floorOfMean` > 0 a value counts as negative only below -floorOfMean times its own
// channel's mean (each channel is searched over its mean; one whose mean is not positive
// keeps the rounding level), so the window is the weakest that keeps every channel at or
// above -floorOfMean of its mean: less blur than full non-negativity for ringing no
// display or shading would notice. minimumBefore and minimumAfter are then of the
// radiance itself. `meanOf`, if given, replaces each channel's mean as what the floor is
// relative to (a lighting model's mean radiance, lights included: quality.h). Throws
// Error(Usage, "--window") for a floor outside [0, 1).
AutoWindowResult autoWindow(const ShRgb& radiance, WindowKind family = kAutoWindowFamily,
                            double floorOfMean = 0.0, const glm::dvec3* meanOf = nullptr);

// ---- The one rule for a lighting model's window (bake, bench, render, the viewer) ------

// The ringing a default bake allows: radiance >= -1 % of the model's mean radiance (per
// channel, the analytic lights included) everywhere.
inline constexpr double kDefaultRingingFloor = 0.01;

// Strength of a window named on a command line or in the viewer: Hann and Lanczos at
// Sloan 2008's width, strength 1 (W = L + 1); the Gaussian at lambda = 0.01, which at
// order 8 (bands 0..8, the auto bake's ceiling) halves band 8 (exp(-0.72)) as Hann at
// strength 1 does band 4; None and Auto (searched, not named) 0.
inline constexpr double kNamedGaussianStrength = 0.01;
double namedWindowStrength(WindowKind kind);

struct ModelWindow {
  std::vector<double> factors;  // w_0..w_order
  double strength = 0.0;
  double minimum = std::numeric_limits<double>::quiet_NaN();  // of the windowed residual; Auto only
};

// The window of a lighting model's residual: for Auto the weakest Gaussian keeping every
// channel >= -ringingFloor of its mean (autoWindow; of `modelMean` when given, the whole
// model's mean radiance); for a named kind its namedWindowStrength; None all ones.
ModelWindow windowFor(WindowKind kind, const ShRgb& residual,
                      double ringingFloor = kDefaultRingingFloor,
                      const glm::dvec3* modelMean = nullptr);

}  // namespace envlight::sh
