#include "Plots.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

#include "PlotScript.h" // generated: PLOT_REPORT_PY

namespace sim_demo
{

namespace
{
std::string shellQuote(const std::string& s)
{
  std::string out = "'";
  for (char c : s)
  {
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return out + "'";
}
} // namespace

PlotResult makePlots(const std::string& mode, const std::filesystem::path& json,
  const std::filesystem::path& outDir)
{
  PlotResult result;
  // The script's own output (the PNG names) goes to a file; stdin carries the script.
  const std::filesystem::path listing = outDir / ".plots.txt";
  // Debian's python3 carries python3-matplotlib; another python3 earlier on PATH (pyenv) may not.
  const std::string python =
    std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string command = python + " - " + shellQuote(mode) + " " + shellQuote(json.string()) +
    " " + shellQuote(outDir.string()) + " > " + shellQuote(listing.string()) + " 2>&1";
  FILE* pipe = popen(command.c_str(), "w");
  if (pipe == nullptr)
  {
    result.problem = "cannot start python3";
    return result;
  }
  std::fputs(PLOT_REPORT_PY, pipe);
  const int status = pclose(pipe);
  std::ifstream in(listing);
  std::stringstream text;
  text << in.rdbuf();
  std::error_code ignored;
  std::filesystem::remove(listing, ignored);
  if (status != 0)
  {
    std::string output = text.str();
    const std::size_t lastLine = output.find_last_not_of('\n');
    output = lastLine == std::string::npos ? "" : output.substr(0, lastLine + 1);
    const std::size_t start = output.rfind('\n');
    result.problem = "python3 plotting failed (exit " + std::to_string(WEXITSTATUS(status)) +
      "): " + (start == std::string::npos ? output : output.substr(start + 1)) +
      " (scripts/install-deps.sh installs python3-matplotlib)";
    return result;
  }
  for (std::string line; std::getline(text, line);)
  {
    if (!line.empty())
    {
      result.files.push_back(line);
    }
  }
  return result;
}

} // namespace sim_demo
