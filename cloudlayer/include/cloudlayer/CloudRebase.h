#pragma once
// Cloud rebase: carrying a drawn cloud, and what was cached about it, from one render frame into
// the next when the floating origin re-centres (FloatingOrigin.h's RenderRebase: new = R old + t,
// a rigid motion). Nothing moved in the world, so every cached decision stays valid once its
// points and directions are carried over: an impostor captured from an eye is still the picture
// of the cloud from that eye, the angular error seen from the moved eye is the same angle.
//
// A cloud is drawn as particles in its own frame (metres, float) at an origin (render frame,
// double): its particle centres turn by R about that origin, the origin itself goes through the
// whole rebase. The Gaussian particles are spheres, so their radii do not change.
#include "cloudlayer/Cloud.h"
#include "cloudlayer/FloatingOrigin.h"
#include "cloudlayer/ImpostorRule.h"

namespace cloudlayer
{

/// Particle centres (a cloud's own frame, float) turned by `rebase.rotation` (the translation
/// belongs to the cloud's origin). Radii, tau, albedo and colours are kept. Pure.
Particles rebaseParticles(const Particles& particles, const RenderRebase& rebase);

/// `box` (render frame) in the new frame: centre through the rebase, axes turned. Pure.
OrientedBox rebaseBox(const OrientedBox& box, const RenderRebase& rebase);

/// An impostor capture record in the new frame: eye, near and far points and centre through
/// the rebase; radius, resolution and shading version kept. impostorAngularErrorDeg and
/// impostorParallaxErrorDeg from a rebased eye give the old values (to rounding). Pure.
ImpostorCapture rebaseCapture(const ImpostorCapture& capture, const RenderRebase& rebase);

} // namespace cloudlayer
