// libFuzzer target: any bytes as a METAR report. parseMetar either returns a report that
// weatherFromMetar turns into layers (lowest first, coverage in (0, 1]) or throws InputError
// with a one-line printable message; anything else (another exception, a sanitizer report, a
// broken invariant) is a bug.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "cloudlayer/Metar.h"
#include "FuzzChecks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try
  {
    const cloudlayer::MetarReport report = cloudlayer::parseMetar(text);
    const cloudlayer::Weather weather = cloudlayer::weatherFromMetar(report, 100.0);
    double previous = -1.0;
    for (const cloudlayer::CloudLayer& layer : weather.layers)
    {
      if (!(layer.coverage > 0.0 && layer.coverage <= 1.0))
      {
        std::abort();
      }
      if (layer.base)
      {
        if (layer.base->metres < previous)
        {
          std::abort(); // not lowest first
        }
        previous = layer.base->metres;
      }
      else
      {
        previous = 1e300; // unknown bases come last
      }
    }
  }
  catch (const cloudlayer::InputError& e)
  {
    checkMessage(e.what());
  }
  return 0;
}
