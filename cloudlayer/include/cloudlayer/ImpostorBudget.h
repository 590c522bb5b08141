#pragma once
// Which stale impostors are captured again this frame (DESIGN.md §2 "Impostors"): a budget by
// pixel cost, resolution^2 per capture (the cost of rendering a capture grows with its texels on
// a fill-bound renderer), so that no frame spikes when many impostors go stale at once. Requests
// are served most urgent first: a cloud with no impostor at all before any stale one (it has
// nothing to draw), then by decreasing urgency (ImpostorDecision::urgency: error / tolerance and
// the like), ties by cloud index. Serving stops at the first request that does not fit in what is
// left of the budget, so that a large urgent capture is not starved by small ones behind it; the
// first request is always served, even when it alone exceeds the budget, so that every frame
// makes progress (a budget below one capture's cost would otherwise serve nothing, ever).
// A stale impostor that is not served is drawn as it is for another frame (one captured at
// another exposure scaled to the new one, ImpostorExposure.h); a cloud with no impostor that is
// not served is drawn as splats that frame (the pass's choice).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace cloudlayer
{

struct ImpostorRequest
{
  std::size_t cloud = 0;   ///< the caller's cloud index
  int resolution = 0;      ///< texture side the capture renders (>= 1)
  double urgency = 0.0;    ///< >= 0 (+infinity allowed), ImpostorDecision::urgency
  bool hasImpostor = true; ///< false: the cloud has nothing to draw yet
};

/// Pixel cost of a capture: resolution^2.
std::uint64_t impostorPixelCost(int resolution);

/// The requests served this frame, as indices into `requests`, in the order they are to be
/// captured (most urgent first). The sum of their pixel costs never exceeds `pixelBudget`, except
/// for the first one served alone (progress). Throws InputError for a resolution < 1 or an
/// urgency that is negative or NaN.
std::vector<std::size_t> chooseImpostorRegenerations(
  std::span<const ImpostorRequest> requests, std::uint64_t pixelBudget);

/// As above, with a budget of its own for the clouds that have no impostor (hasImpostor false):
/// such a cloud not served is drawn as splats, whose fill costs about what its capture would (its
/// particles cover about its projected area, the capture a texture of about that side), every
/// frame until it is served; so the first captures (a scene's first frame, a field coming into
/// view) are better paid at once, up to `firstCaptureBudget`, than as splats for many frames.
/// Served: the clouds without impostor in the order above while their costs fit in
/// firstCaptureBudget (the first always), then the stale ones while theirs fit in pixelBudget
/// (the first stale one always when no first capture was served). Throws as above.
std::vector<std::size_t> chooseImpostorRegenerations(std::span<const ImpostorRequest> requests,
  std::uint64_t pixelBudget, std::uint64_t firstCaptureBudget);

} // namespace cloudlayer
