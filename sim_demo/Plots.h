#pragma once
// Report plots through python3-matplotlib (the script is embedded in sim_demo at build time).
#include <filesystem>
#include <string>
#include <vector>

namespace sim_demo
{

struct PlotResult
{
  std::vector<std::string> files; ///< PNG names written into the output folder
  std::string problem;            ///< why no plot was made (empty on success)
};

/// `mode` is "bench", "run" or "accuracy"; `json` the file the plots are made from; PNGs go to `outDir`.
PlotResult makePlots(const std::string& mode, const std::filesystem::path& json,
  const std::filesystem::path& outDir);

} // namespace sim_demo
