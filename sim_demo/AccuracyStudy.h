#pragma once
// The accuracy-vs-time study behind `sim_demo accuracy` (issue #8 part 1; CONTRACTS.md §1): for
// each setting that trades time for accuracy, one row per value with its time (`ms`), its error
// (`rel_rmse`, CONTRACTS.md §6's definition, against the group's reference; `psnr_db` instead
// for the cloud pass groups, rendered frames against full-resolution splats) and whether it is on
// the group's Pareto front (`pareto`, ParetoFront.h). Each group states its cloud, camera, sun,
// reference and what its `ms` measures (the "settings" array of accuracy.json).
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cloudlayer::vtk
{
class RenderContext;
}

namespace sim_demo
{

/// The GL context's frame (the cloud pass groups' image size; the read-back shadings render into
/// their own framebuffers).
inline constexpr int ACCURACY_FRAME_WIDTH = 480;
inline constexpr int ACCURACY_FRAME_HEIGHT = 270;

struct AccuracyOptions
{
  /// The reduced set (seconds; the cli test): fewer values, smaller clouds and images.
  bool quick = false;
  /// The GL context of the GPU read-back shadings; null when none started (`glMissing` says why).
  cloudlayer::vtk::RenderContext* gl = nullptr;
  std::string glMissing;
  std::function<void(const std::string&)> progress;
};

/// A row's error for the Pareto front, smaller is better: its rel_rmse, or -psnr_db for the rows
/// that carry psnr_db instead (the cloud pass groups; minus, so that the front's order is the
/// same as by PSNR itself and a dB difference stays a dB difference).
double accuracyRowError(const nlohmann::ordered_json& row);

/// Runs every group and returns accuracy.json's content: "rows" (setting, value, ms, rel_rmse,
/// pareto, default, ...), "settings" (one entry per group), "not_measured", "gl", "seconds".
nlohmann::ordered_json runAccuracyStudy(const AccuracyOptions& options);

/// report.md for an accuracy.json: the headline table, one table per group, the defaults and
/// why they sit where they do on the front, and the plots (`plots` beside it; `plotProblem` when
/// none were made).
std::string accuracyReportMarkdown(const nlohmann::ordered_json& study,
  const std::vector<std::string>& plots,
  const std::string& plotProblem);

} // namespace sim_demo
