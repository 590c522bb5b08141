#pragma once
// What the cloud pass did in one frame: the counters of CONTRACTS.md §7, under exactly those
// names (the bench's CSV columns and bench.json keys).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <utility>

namespace cloudlayer
{

struct CloudPassCounters
{
  std::uint64_t impostors_drawn = 0;       ///< impostor quads drawn into the frame
  std::uint64_t splat_clouds = 0;          ///< clouds drawn as splats into the frame
  std::uint64_t split_clouds = 0;          ///< clouds split around an object (0 until #7 item 4)
  std::uint64_t impostors_regenerated = 0; ///< impostor captures this frame
  std::uint64_t particles_splatted = 0;    ///< particle quads drawn into the frame (captures not
                                           ///< counted)
  std::uint64_t texture_bytes = 0;         ///< bytes of impostor textures held after the frame
  std::uint64_t sorts = 0;                 ///< back-to-front particle sorts this frame (captures
                                           ///< included)
  std::uint64_t reshades = 0;              ///< shading changes registered since construction
  double cloud_pass_ms = 0.0;              ///< wall time of the pass's cloud work this frame
  double shading_ms = 0.0;                 ///< of which eye-pass colours (splats and captures)
  // Far field (FarFieldImpostors.h); not CONTRACTS.md §7 counters (not in fields()): the
  // shares of the counters above that the far field's sector impostors take.
  std::uint64_t far_field_sectors_drawn = 0; ///< of impostors_drawn: sector impostors drawn
  std::uint64_t far_field_captures = 0;      ///< of impostors_regenerated: sector captures
  std::uint64_t far_field_clouds = 0;        ///< clouds merged into sectors this frame

  /// The counters as (CONTRACTS.md §7 name, value), in the contract's order.
  std::array<std::pair<std::string_view, double>, 10> fields() const;
};

} // namespace cloudlayer
