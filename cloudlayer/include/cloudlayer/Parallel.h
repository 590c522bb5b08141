#pragma once
// Work split over the machine's cores for loops whose iterations are independent.
#include <cstddef>
#include <functional>

namespace cloudlayer
{

/// Below this many items a loop runs on the calling thread (threads cost more than they save).
inline constexpr std::size_t PARALLEL_MIN_ITEMS = 16384;

/// Calls `body(begin, end)` on contiguous chunks covering [0, count), on up to
/// std::thread::hardware_concurrency() threads (the caller's included). The chunks are fixed by
/// `count` and the thread count, so results written per item are deterministic.
void parallelFor(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body);

} // namespace cloudlayer
