#pragma once
// The benchmark harness behind `sim_demo bench` (CONTRACTS.md §6): cases flown with a fixed
// simulation step, warm-up frames excluded, frame time from Render() to glFinish(), flight
// segments, PSNR against a reference case's frames (a stateless splat reference renders only the
// frames that are compared), the cloud pass's counters per case. Cases: the placeholder scene
// (smoke), the standard flyby and the far field (StandardFlybyScene.h), the shading rows.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cloudlayer/Backend.h"
#include "cloudlayer/CloudPassSettings.h"
#include "cloudlayer/FlightSegments.h"

class vtkRenderWindow;

namespace sim_demo
{

/// What a case renders: set up in a window, moved by simulation time.
class BenchScene
{
public:
  virtual ~BenchScene() = default;
  virtual void update(double simTimeS) = 0;
  virtual cloudlayer::FlightSegment segmentAt(double simTimeS) const = 0;
  virtual int clouds() const = 0;
  virtual long long particles() const = 0;
  /// Counters (CONTRACTS.md §7) of the last frame (numbers by name; `reshades` counted since the
  /// scene was made); empty when the scene's pass has none. bench.json gets their means over the
  /// rendered measured frames, and the last `reshades` (the total).
  virtual nlohmann::ordered_json counters() const { return nlohmann::ordered_json::object(); }
  /// Whether the frame holds linear values (exposure x radiance) that PSNR must see sRGB-encoded
  /// (CONTRACTS.md §6: PSNR on 8-bit sRGB); false for a scene drawn in display values.
  virtual bool framesAreLinear() const { return false; }
  /// What bench.json records about the scene (`scene`), or null.
  virtual nlohmann::ordered_json describe() const { return nullptr; }
};

struct BenchCase
{
  std::string name;
  std::optional<std::string> reference; ///< a case earlier in the suite, same size
  double simStepS = 1.0 / 30.0;
  int warmupFrames = 10;
  int measuredFrames = 300;
  int referenceEvery = 10; ///< compare every Nth measured frame with the reference
  /// A stateless reference (direct splats) renders only the frames that are compared, every
  /// referenceEvery-th measured frame (CONTRACTS.md §6); its frame times are of those frames.
  bool renderComparedFramesOnly = false;
  /// A partial run's first measured frame on the path (selectCases); 0 for the suites.
  int firstFrame = 0;
  int multiSamples = 0;
  /// Settings of the cloud pass, for the cases drawn by vtkCloudLayerPass (its defaults unless
  /// a partial run changes them).
  cloudlayer::CloudPassSettings passSettings;
  std::function<std::unique_ptr<BenchScene>(vtkRenderWindow*, const BenchCase&)> makeScene;
};

struct BenchSuite
{
  std::string name;
  int width = 1280;
  int height = 720;
  std::vector<BenchCase> cases;
  /// Particle counts of the `shading` rows (pass 1 on a cumulus mediocris of that size).
  std::vector<std::size_t> shadingParticleCounts;
  /// The counts among those that also get the GPU read-back rows (gl_readback_u8, _f32).
  std::vector<std::size_t> gpuShadingParticleCounts;
  /// Set by selectCases: the measured-frame cap of a partial run (bench.json `max_frames`).
  std::optional<int> maxFrames;
  bool partial = false; ///< selectCases ran: bench.json says `partial: true`
  /// When set, every compared frame (sRGB, as PSNR sees it) is written there as
  /// `<case>_<measured index>.png`, outside the timed part.
  std::optional<std::string> framesDir;
};

/// The `shading` rows of bench.json (CONTRACTS.md §6): per count, `cpu_float` (the CPU path) and,
/// with `gpuBackend` at the counts in `gpuCounts`, `gl_readback_u8` and `gl_readback_f32` (the
/// paper's read-back on the GPU of a context of that backend): the median time of pass 1 over a few runs per count (one run
/// where a run takes seconds), at the default raster and gamma, and `rel_rmse` of the cloud
/// splatted with that shading (the same CPU compositor for every method) against the reference
/// renderer's image (256x256, default framing).
nlohmann::ordered_json runShadingRows(const std::vector<std::size_t>& particleCounts,
  const std::function<void(const std::string&)>& progress,
  const cloudlayer::BackendChoice* gpuBackend = nullptr, const std::vector<std::size_t>& gpuCounts = {});

/// Least-squares slope of log(ms) against log(particles) over the rows of `method`: time grows
/// as particles^slope. NaN with fewer than two counts.
double fittedGrowthExponent(const nlohmann::ordered_json& shadingRows,
  const std::string& method = "cpu_float");

/// The suites by name ("smoke", "standard"); std::nullopt for an unknown name.
std::optional<BenchSuite> makeSuite(const std::string& name);

/// A partial run for timing a few cases (not the suite's contract): only the cases named in
/// `caseNames` (all when empty) and the references they need, each flying at most `maxFrames`
/// measured frames (when set, >= 1) from its frame `firstFrame` (>= 0; clamped to the case's
/// last), without the shading rows unless `withShading`. Throws InputError for a name that is
/// not one of the suite's cases or a bad frame count.
BenchSuite selectCases(const BenchSuite& suite, const std::vector<std::string>& caseNames,
  std::optional<int> maxFrames, int firstFrame, bool withShading);

/// A partial run whose cloud-pass cases use `scale` as CloudPassSettings::nearOffscreenScale
/// (validated: InputError).
void setNearOffscreenScale(BenchSuite& suite, double scale);

/// A partial run whose cloud-pass cases use `metres` as CloudPassSettings::farFieldDistanceM
/// (0: off; validated: InputError).
void setFarFieldDistance(BenchSuite& suite, double metres);

/// Runs every case of `suite` and returns bench.json's content. `progress` gets one line per case.
nlohmann::ordered_json runSuite(const BenchSuite& suite, const cloudlayer::BackendChoice& backend,
  const std::function<void(const std::string&)>& progress);

/// report.md for a bench.json (`plots` are PNG names beside it; `plotProblem` when none).
std::string benchReportMarkdown(const nlohmann::ordered_json& bench,
  const std::vector<std::string>& plots, const std::string& plotProblem);

} // namespace sim_demo
