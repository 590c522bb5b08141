#include "cloudlayer/ImpostorBudget.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "cloudlayer/ConfigReader.h"
#include "cloudlayer/Errors.h"

namespace cloudlayer
{

std::uint64_t impostorPixelCost(int resolution)
{
  return std::uint64_t(resolution) * std::uint64_t(resolution);
}

std::vector<std::size_t> chooseImpostorRegenerations(
  std::span<const ImpostorRequest> requests, std::uint64_t pixelBudget)
{
  for (std::size_t i = 0; i < requests.size(); ++i)
  {
    if (requests[i].resolution < 1)
    {
      throw InputError("impostor budget: request " + std::to_string(i) +
        ": resolution: expected >= 1, found " + std::to_string(requests[i].resolution));
    }
    if (!(requests[i].urgency >= 0.0))
    {
      throw InputError("impostor budget: request " + std::to_string(i) +
        ": urgency: expected a number >= 0, found " + formatNumber(requests[i].urgency));
    }
  }
  std::vector<std::size_t> order(requests.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const ImpostorRequest& ra = requests[a];
    const ImpostorRequest& rb = requests[b];
    if (ra.hasImpostor != rb.hasImpostor)
    {
      return !ra.hasImpostor; // the one with nothing to draw first
    }
    if (ra.urgency != rb.urgency)
    {
      return ra.urgency > rb.urgency;
    }
    return ra.cloud < rb.cloud || (ra.cloud == rb.cloud && a < b);
  });
  std::vector<std::size_t> served;
  std::uint64_t spent = 0;
  for (const std::size_t i : order)
  {
    const std::uint64_t cost = impostorPixelCost(requests[i].resolution);
    if (!served.empty() && cost > pixelBudget - std::min(spent, pixelBudget))
    {
      break;
    }
    served.push_back(i);
    spent += cost;
  }
  return served;
}

std::vector<std::size_t> chooseImpostorRegenerations(std::span<const ImpostorRequest> requests,
  std::uint64_t pixelBudget, std::uint64_t firstCaptureBudget)
{
  // The order and the checks of the shared budget, then the two groups served apart.
  const std::vector<std::size_t> order =
    chooseImpostorRegenerations(requests, std::numeric_limits<std::uint64_t>::max());
  std::vector<std::size_t> served;
  std::uint64_t spentFirst = 0;
  std::size_t k = 0;
  for (; k < order.size() && !requests[order[k]].hasImpostor; ++k)
  {
    const std::uint64_t cost = impostorPixelCost(requests[order[k]].resolution);
    if (!served.empty() && cost > firstCaptureBudget - std::min(spentFirst, firstCaptureBudget))
    {
      break;
    }
    served.push_back(order[k]);
    spentFirst += cost;
  }
  while (k < order.size() && !requests[order[k]].hasImpostor)
  {
    ++k; // first captures past their budget: not this frame
  }
  const bool progressMade = !served.empty();
  std::uint64_t spent = 0;
  for (; k < order.size(); ++k)
  {
    const std::uint64_t cost = impostorPixelCost(requests[order[k]].resolution);
    if ((progressMade || spent > 0) && cost > pixelBudget - std::min(spent, pixelBudget))
    {
      break;
    }
    served.push_back(order[k]);
    spent += cost;
  }
  return served;
}

} // namespace cloudlayer
