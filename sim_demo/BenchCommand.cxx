// `sim_demo bench [--suite smoke|standard] [--out DIR]`: DIR/bench.json (CONTRACTS.md §6),
// DIR/report.md and its plots.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cloudlayer/Errors.h"

#include "BenchHarness.h"
#include "Commands.h"
#include "FrameIO.h"
#include "Plots.h"

namespace sim_demo
{

namespace fs = std::filesystem;

int benchCommand(const Args& args)
{
  const CommandSpec spec{ "bench", "sim_demo bench [--suite smoke|standard] [--out DIR]",
    "Run a benchmark suite headless and write DIR/bench.json, DIR/report.md and plots.\n"
    "smoke finishes within a minute (part of the tests); standard within 10 minutes.",
    { { "--suite", "NAME", "smoke|standard (default standard)" },
      { "--out", "DIR", "output folder (default out/bench-<suite>)" },
      { "--cases", "A,B", "partial run for timing: only these cases (and their references), no shading rows" },
      { "--max-frames", "N", "partial run for timing: at most N measured frames a case" },
      { "--first-frame", "N", "partial run for timing: start at frame N of each case's flight" },
      { "--save-frames", "", "also write every compared frame to DIR/frames/CASE_INDEX.png" },
      { "--near-offscreen-scale", "S", "partial run: the cloud pass's near offscreen scale (1, 0.5, 0.25)" },
      { "--far-field-distance", "M", "partial run: the cloud pass's far-field distance in metres (0 = off)" },
      backendOption() },
    0, "" };
  const ParsedArgs parsed = parseCommandLine(spec, args);
  if (parsed.has("--help"))
  {
    std::cout << helpText(spec);
    return 0;
  }
  const std::string suiteName = parsed.value("--suite").value_or("standard");
  std::optional<BenchSuite> suite = makeSuite(suiteName);
  if (!suite)
  {
    throw cloudlayer::InputError(
      "sim_demo bench: --suite: expected smoke or standard, found '" + suiteName + "'");
  }
  if (parsed.has("--cases") || parsed.has("--max-frames") || parsed.has("--first-frame"))
  {
    std::vector<std::string> names;
    std::stringstream list(parsed.value("--cases").value_or(""));
    for (std::string name; std::getline(list, name, ',');)
    {
      names.push_back(name);
    }
    std::optional<int> maxFrames;
    if (parsed.has("--max-frames"))
    {
      maxFrames = parsed.intValue("--max-frames", 0, 1, 100000);
    }
    suite = selectCases(*suite, names, maxFrames, parsed.intValue("--first-frame", 0, 0, 100000), false);
  }
  if (parsed.has("--near-offscreen-scale"))
  {
    setNearOffscreenScale(*suite, *parsed.numberValue("--near-offscreen-scale", 0.0, 1.0, true));
  }
  if (parsed.has("--far-field-distance"))
  {
    setFarFieldDistance(*suite, *parsed.numberValue("--far-field-distance", 0.0, 1.0e6, true));
  }
  const fs::path out = parsed.value("--out").value_or("out/bench-" + suiteName);
  const cloudlayer::BackendChoice backend = chooseBackend(parsed, false);
  makeDirectories(out);
  if (parsed.has("--save-frames"))
  {
    makeDirectories(out / "frames");
    suite->framesDir = (out / "frames").string();
  }

  const auto bench = runSuite(*suite, backend,
    [](const std::string& line) { std::cout << "sim_demo bench: " << line << std::endl; });
  writeText((out / "bench.json").string(), bench.dump(2) + "\n");
  const PlotResult plots = makePlots("bench", out / "bench.json", out);
  if (!plots.problem.empty())
  {
    std::cerr << "warning: " << plots.problem << "\n";
  }
  writeText((out / "report.md").string(), benchReportMarkdown(bench, plots.files, plots.problem));
  std::cout << "sim_demo bench: " << suiteName << " suite on " << bench["renderer"].get<std::string>()
            << " in " << bench["suite_seconds"].get<double>() << " s -> " << (out / "bench.json").string()
            << "\n";
  return 0;
}

} // namespace sim_demo
