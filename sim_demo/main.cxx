// sim_demo: cloudlayer's command-line program (CONTRACTS.md §1). Exit codes: 0 ok, 2 bad input,
// 1 anything else; an error is one line on stderr.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Suggest.h"
#include "cloudlayer/Version.h"
#include "cloudlayer/vtk/RenderContext.h"

#include "Commands.h"

namespace sim_demo
{
bool isPendingCommand(const std::string& name);
}

namespace
{
const char* USAGE = R"(usage: sim_demo COMMAND [options]

cloudlayer's demo and benchmark program: real-time clouds after Harris & Lastra (2001).

commands:
  run [SCENE] [--out DIR] [--window]   fly a scene's path: frames, CSV, summary.json, report.md
  bench [--suite smoke|standard] [--out DIR]   benchmark suites: bench.json and a report
  shade (--type T --seed N | --particles F)   one cloud: splats vs references (references: #4)
  sun --lat --lon --alt --utc          sun and moon position as JSON
  weather FILE | --metar "REPORT"      validate weather, print cloud layers as JSON
  explain SCENE [--json]               the effect plan of a scene, with the reason for each effect
  accuracy [--out DIR] [--quick]       the accuracy-vs-time study: accuracy.json, report, plots
  view [SCENE]                         interactive window (X)

  sim_demo COMMAND --help   options of a command
  sim_demo --version

Rendering backend: --backend egl|osmesa|x|auto, else CLOUDLAYER_BACKEND, else auto
(EGL, then OSMesa, for headless commands; X for windows).
)";

int dispatch(const std::vector<std::string>& words)
{
  if (words.empty())
  {
    std::cerr << USAGE;
    throw cloudlayer::InputError("sim_demo: expected a command, found nothing");
  }
  const std::string& command = words.front();
  const sim_demo::Args rest(words.begin() + 1, words.end());
  if (command == "--help" || command == "-h" || command == "help")
  {
    std::cout << USAGE;
    return 0;
  }
  if (command == "--version")
  {
    std::cout << "sim_demo (cloudlayer) " << cloudlayer::VERSION << "\n";
    return 0;
  }
  if (command == "run")
  {
    return sim_demo::runCommand(rest);
  }
  if (command == "bench")
  {
    return sim_demo::benchCommand(rest);
  }
  if (command == "view")
  {
    return sim_demo::viewCommand(rest);
  }
  if (command == "shade")
  {
    return sim_demo::shadeCommand(rest);
  }
  if (command == "sun")
  {
    return sim_demo::sunCommand(rest);
  }
  if (command == "weather")
  {
    return sim_demo::weatherCommand(rest);
  }
  if (command == "explain")
  {
    return sim_demo::explainCommand(rest);
  }
  if (command == "accuracy")
  {
    return sim_demo::accuracyCommand(rest);
  }
  if (sim_demo::isPendingCommand(command))
  {
    return sim_demo::pendingCommand(command, rest);
  }
  const std::vector<std::string> known{ "run", "bench", "shade", "sun", "weather", "explain",
    "accuracy", "view", "--help", "--version" };
  std::string message = "sim_demo: unknown command '" + command + "'";
  if (auto near = cloudlayer::suggestNearest(command, known))
  {
    message += " (did you mean '" + *near + "'?)";
  }
  throw cloudlayer::InputError(message + "; see sim_demo --help");
}
} // namespace

int main(int argc, char** argv)
{
  // First, before any GL or VTK object: a process re-executed for OSMesa restores its environment.
  cloudlayer::vtk::initializeProcess();
  try
  {
    return dispatch(std::vector<std::string>(argv + 1, argv + argc));
  }
  catch (const cloudlayer::InputError& e)
  {
    std::cerr << e.what() << "\n";
    return 2;
  }
  catch (const cloudlayer::RuntimeFailure& e)
  {
    std::cerr << e.what() << "\n";
    return 1;
  }
  catch (const std::exception& e)
  {
    std::cerr << "error: " << cloudlayer::escapeForMessage(e.what()) << "\n";
    return 1;
  }
}
