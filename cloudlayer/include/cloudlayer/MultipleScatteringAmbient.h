#pragma once
// An approximation of the light scattered many times inside a cloud, which the paper's two passes
// leave out (DESIGN.md §2: side- and back-lit clouds come out far too dark without it):
// Wrenninge's octaves (M. Wrenninge, C. Kulla, V. Lundqvist, "Oz: The Great and Volumetric",
// SIGGRAPH 2013 Talks). As remembered (flagged: from memory, not from the text), the multiply
// scattered radiance is a sum of N single-scattering evaluations ("octaves") in which octave i
// uses the scattering coefficient times b^i, the extinction times a^i and the phase function's
// eccentricity times c^i, with a, b, c in [0, 1]: later octaves see less extinction (light that
// diffused in), contribute less, and are more isotropic. Hillaire (Frostbite, SIGGRAPH 2016
// course) quotes the energy condition with the letters possibly the other way round; the one
// derived here is b <= a (see below).
//
// Here, per particle, for light reaching it through optical depth tau toward the sun (what the
// forward pass's raster or a density map gives), the source toward the eye per unit incident
// sunlight I_0 and per unit particle opacity (1 - T_k) is
//
//   S(tau, theta) = albedo * sum_{i=0}^{N-1} (albedo b)^i exp(-a^i tau) p_i(theta) / (4 pi),
//
// p_i the phase function with its asymmetry g scaled by c^i (Henyey-Greenstein, Cornette-Shanks
// and both lobes of a two-lobe HG; isotropic and Rayleigh are unchanged). The extra albedo^i per
// octave is ours: octave i stands for about i more scattering events, each of which keeps only
// the albedo's share (Wrenninge's clouds have albedo 1, where this is his form). Octave 0 is the
// single-scattering term of the eye pass with I_k = I_0 exp(-tau); higherOrders() returns the
// octaves from 1 on, which is what the shading adds to the two passes (the forward pass already
// accounts for octave 0's light). Unlike Wrenninge's, the path to the eye is attenuated with the
// full extinction (the splats' blending), not with a^i.
//
// Energy: each octave's phase function has mean 1, so the source integrated over all directions
// is albedo * sum (albedo b)^i exp(-a^i tau) <= albedo (1 - (albedo b)^N) / (1 - albedo b). In a
// deep cloud, octave i integrated over depth gives (b / a)^i times octave 0's: with b > a the
// light would grow with every octave added, so b <= a is required.
#include <span>
#include <string>
#include <string_view>

#include "cloudlayer/PhaseFunction.h"

namespace cloudlayer
{

/// How the shading bounds the octaves it adds (EyeScattering.h).
enum class OctaveBound
{
  /// Per particle, octaves 1.. integrated over directions add at most albedo (1 - T) I_0, the
  /// light removed from the sunbeam on the way in: no particle scatters more than albedo I_0.
  LightRemoved,
  /// Only the series' own bound: per particle at most albedo (1 - (albedo b)^N) / (1 - albedo b)
  /// I_0 in all; with b <= a the octaves integrated over a deep medium's depth stay finite, but a
  /// particle near the lit face may scatter more than the sunlight it receives directly (as the
  /// diffuse light inside a real cloud does).
  Series,
};

// Defaults: fitted against the Monte Carlo reference (MonteCarloRenderer.h) by a grid search
// (tests/unit/MultipleScatteringFitTest.cpp: A, B in {0.2 .. 1}, C in {0, .25, .5, .75, 1},
// N in {2, 4, 8, 16}), mean rel_rmse over front-, side- and back-lit views of cumulus_humilis
// seed 1 (48 px, 1024 spp, sun elevation 20 degrees), with the bound that creates no light
// (OctaveBound::LightRemoved): A 1, B 1, C 0, N 8 — every octave as deep as octave 0 and
// isotropic, i.e. an isotropic ambient term that mostly saturates the bound. On seed 2, unseen:
// rel_rmse 0.27 / 0.40 / 0.55 (front / side / back) against 0.76 / 0.88 / 0.69 for the two
// passes alone (the remembered placeholder 0.5 / 0.5 / 0.5 / 8 gave 0.48 / 0.46 / 0.44). Fitting
// on two views and testing on the third gave 0.51 / 0.59 / 0.56: the landscape is flat.
// seriesFitOctaves() below is closer in dense clouds but adds light in thin ones.
struct MultipleScatteringOctaves
{
  /// N, in [1, 32]. With 1 the sum is the single-scattering term alone.
  int octaves = 8;
  /// a: octave i sees optical depth a^i tau, in (0, 1].
  double extinctionScale = 1.0;
  /// b: octave i is weighted b^i, in [0, extinctionScale].
  double contributionScale = 1.0;
  /// c: octave i's asymmetry parameter is g c^i, in [0, 1].
  double eccentricityScale = 0.0;
  OctaveBound bound = OctaveBound::LightRemoved;
};

/// The grid search's best with OctaveBound::Series (same fit as above): A 0.8, B 0.65, C 0.75,
/// N 8. Seed 2, unseen: rel_rmse 0.28 / 0.45 / 0.22; fit on two views, tested on the third:
/// 0.38 / 0.48 / 0.52. Its image holds 0.93-1.15 times the Monte Carlo image's light (the
/// two passes alone 0.12-0.30), and in a thin cloud it creates light (three particles,
/// tests/data/particles/three.csv, 32 px, 256 spp: rel_rmse 1.59 against 0.74 for the two
/// passes; the default 0.73).
MultipleScatteringOctaves seriesFitOctaves();

/// Throws InputError unless every field is in its documented range (NaN fails).
void validateOctaves(const MultipleScatteringOctaves& octaves);

/// "octaves" (the defaults), "octaves_series" (seriesFitOctaves()) or "octaves:A:B:C:N" (extinctionScale, contributionScale,
/// eccentricityScale, octaves), validated; "octaves_series" in place of "octaves" selects
/// OctaveBound::Series. Throws InputError with the expected forms otherwise.
MultipleScatteringOctaves parseOctaves(std::string_view text);

/// The spelling parseOctaves reads back: "octaves[_series]:A:B:C:N" (shortest round-trip numbers).
std::string octavesName(const MultipleScatteringOctaves& octaves);

/// S(tau, theta) above, all octaves. `opticalDepthToSun` >= 0 (negative is clamped to 0),
/// `cosTheta` as in PhaseFunction (dot of the direction sunlight travels with the direction to
/// the eye), `albedo` in [0, 1] (clamped). Per unit I_0 and per unit particle opacity.
double multipleScatteringSource(double opticalDepthToSun,
  double cosTheta,
  double albedo,
  const PhaseFunction& phase,
  const MultipleScatteringOctaves& octaves = {});

/// The octaves from 1 on: what to add to the two passes' shading.
double higherOrderScatteringSource(double opticalDepthToSun,
  double cosTheta,
  double albedo,
  const PhaseFunction& phase,
  const MultipleScatteringOctaves& octaves = {});

/// higherOrderScatteringSource for phase values evaluated once per direction (the eye pass shades
/// three channels and many particles with the same octaves): `phaseOverFourPi[i]` is
/// scaledEccentricity(phase, c^i)(cosTheta) / (4 pi) for i in [0, N). Returns the source and
/// writes its integral over all directions (albedo sum_{i>=1} (albedo b)^i exp(-a^i tau)) to
/// `integral`. The octaves are not validated here (validate once with validateOctaves).
double higherOrderSourceFromPhases(double opticalDepthToSun,
  double albedo,
  std::span<const double> phaseOverFourPi,
  const MultipleScatteringOctaves& octaves,
  double& integral);

/// The phase function with its asymmetry scaled by `factor` in [0, 1] (unchanged for isotropic
/// and Rayleigh).
PhaseFunction scaledEccentricity(const PhaseFunction& phase, double factor);

} // namespace cloudlayer
