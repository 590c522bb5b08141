#pragma once
// When a cloud is shaded over a sequence of sun directions (a simulated day, one direction per
// time step), following the re-shade rule (ReshadeRule.h): shaded at the first direction, then
// again at each direction at least `thresholdDeg` from the one it was last shaded for. What
// `sim_demo accuracy` counts to price the re-shade threshold (issue #8 part 1): the number of
// re-shades over a day and, between them, how stale the shading gets.
#include <cstddef>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace cloudlayer
{

/// The indices into `sunDirections` at which the cloud is shaded, ascending: 0 (the first
/// shading) when there is any direction, then every index where needsReshade(last shaded,
/// current, thresholdDeg) holds. Pure. Throws InputError as needsReshade (a zero or non-finite
/// direction, a threshold outside (0, 180]).
std::vector<std::size_t> reshadeSchedule(std::span<const glm::dvec3> sunDirections,
  double thresholdDeg);

} // namespace cloudlayer
