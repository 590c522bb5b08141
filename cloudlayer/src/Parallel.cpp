#include "cloudlayer/Parallel.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace cloudlayer
{

void parallelFor(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body)
{
  const std::size_t threads =
    std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 64);
  if (count < PARALLEL_MIN_ITEMS || threads == 1)
  {
    body(0, count);
    return;
  }
  const std::size_t chunk = (count + threads - 1) / threads;
  std::vector<std::thread> workers;
  for (std::size_t t = 1; t < threads; ++t)
  {
    const std::size_t begin = std::min(count, t * chunk);
    const std::size_t end = std::min(count, begin + chunk);
    if (begin < end)
    {
      workers.emplace_back(body, begin, end);
    }
  }
  body(0, std::min(count, chunk));
  for (std::thread& w : workers)
  {
    w.join();
  }
}

} // namespace cloudlayer
