#include "CommandLine.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "cloudlayer/Errors.h"
#include "cloudlayer/Suggest.h"

namespace sim_demo
{

using cloudlayer::InputError;

bool ParsedArgs::has(const std::string& name) const
{
  return values.count(name) > 0 || std::find(flags.begin(), flags.end(), name) != flags.end();
}

std::optional<std::string> ParsedArgs::value(const std::string& name) const
{
  const auto it = values.find(name);
  if (it == values.end())
  {
    return std::nullopt;
  }
  return it->second;
}

int ParsedArgs::intValue(const std::string& name, int fallback, int min, int max) const
{
  const std::optional<std::string> text = value(name);
  if (!text)
  {
    return fallback;
  }
  int result = 0;
  const char* first = text->data();
  const char* last = first + text->size();
  const auto [end, ec] = std::from_chars(first, last, result);
  if (ec != std::errc() || end != last || result < min || result > max)
  {
    throw InputError("sim_demo " + command + ": " + name + ": expected an integer in [" +
      std::to_string(min) + ", " + std::to_string(max) + "], found '" + *text + "'");
  }
  return result;
}

std::string rangeText(double min, double max)
{
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "[%g, %g]", min, max);
  return buffer;
}

std::optional<double> ParsedArgs::numberValue(const std::string& name, double min, double max,
  bool required) const
{
  const std::string expected = "expected a number in " + rangeText(min, max);
  const std::optional<std::string> text = value(name);
  if (!text)
  {
    if (required)
    {
      throw InputError("sim_demo " + command + ": " + name + ": " + expected +
        ", found nothing (" + name + " is required)");
    }
    return std::nullopt;
  }
  const char* first = text->data();
  const char* last = first + text->size();
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-')
  {
    ++first;
  }
  double result = 0.0;
  // chars_format::general takes "12.5" and "1e3"; it also takes "nan" and "inf", which the
  // range check refuses.
  const auto [end, ec] = std::from_chars(first, last, result, std::chars_format::general);
  if (ec != std::errc() || end != last || !(result >= min && result <= max))
  {
    throw InputError("sim_demo " + command + ": " + name + ": " + expected + ", found '" + *text + "'");
  }
  return result;
}

std::optional<std::array<double, 3>> ParsedArgs::vectorValue(const std::string& name) const
{
  const std::optional<std::string> text = value(name);
  if (!text)
  {
    return std::nullopt;
  }
  std::array<double, 3> v{};
  const char* p = text->data();
  const char* last = p + text->size();
  bool ok = true;
  for (int i = 0; i < 3 && ok; ++i)
  {
    const auto [end, ec] = std::from_chars(p, last, v[std::size_t(i)], std::chars_format::general);
    ok = ec == std::errc() && std::isfinite(v[std::size_t(i)]) &&
      (i < 2 ? (end != last && *end == ',') : end == last);
    p = end + 1;
  }
  if (!ok)
  {
    throw InputError("sim_demo " + command + ": " + name +
      ": expected X,Y,Z (three finite numbers), found '" + *text + "'");
  }
  return v;
}

std::pair<int, int> ParsedArgs::sizeValue(const std::string& name, std::pair<int, int> fallback) const
{
  const std::optional<std::string> text = value(name);
  if (!text)
  {
    return fallback;
  }
  const std::size_t x = text->find('x');
  int w = 0;
  int h = 0;
  bool ok = x != std::string::npos;
  if (ok)
  {
    const char* p = text->data();
    auto r1 = std::from_chars(p, p + x, w);
    auto r2 = std::from_chars(p + x + 1, p + text->size(), h);
    ok = r1.ec == std::errc() && r1.ptr == p + x && r2.ec == std::errc() &&
      r2.ptr == p + text->size() && w >= 16 && w <= 8192 && h >= 16 && h <= 8192;
  }
  if (!ok)
  {
    throw InputError("sim_demo " + command + ": " + name +
      ": expected WIDTHxHEIGHT with each in [16, 8192], found '" + *text + "'");
  }
  return { w, h };
}

ParsedArgs parseCommandLine(const CommandSpec& spec, const std::vector<std::string>& args)
{
  ParsedArgs parsed;
  parsed.command = spec.name;
  std::vector<std::string> names{ "--help" };
  for (const OptionSpec& o : spec.options)
  {
    names.push_back(o.name);
  }
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    std::string arg = args[i];
    if (arg == "--help" || arg == "-h")
    {
      parsed.flags.push_back("--help");
      continue;
    }
    if (arg.size() > 1 && arg[0] == '-')
    {
      std::optional<std::string> inlineValue;
      if (const std::size_t eq = arg.find('='); eq != std::string::npos)
      {
        inlineValue = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
      }
      const auto it = std::find_if(spec.options.begin(), spec.options.end(),
        [&](const OptionSpec& o) { return o.name == arg; });
      if (it == spec.options.end())
      {
        std::string message = "sim_demo " + spec.name + ": unknown option '" + arg + "'";
        if (auto near = cloudlayer::suggestNearest(arg, names))
        {
          message += " (did you mean '" + *near + "'?)";
        }
        throw InputError(message + "; see sim_demo " + spec.name + " --help");
      }
      if (it->valueName.empty())
      {
        if (inlineValue)
        {
          throw InputError("sim_demo " + spec.name + ": " + arg + " takes no value, found '" +
            *inlineValue + "'");
        }
        parsed.flags.push_back(arg);
        continue;
      }
      if (!inlineValue)
      {
        if (i + 1 >= args.size())
        {
          throw InputError("sim_demo " + spec.name + ": " + arg + ": expected " + it->valueName +
            ", found the end of the command line");
        }
        inlineValue = args[++i];
      }
      parsed.values[arg] = *inlineValue;
      continue;
    }
    if (static_cast<int>(parsed.positionals.size()) >= spec.maxPositionals)
    {
      throw InputError("sim_demo " + spec.name + ": unexpected argument '" + arg + "'" +
        (spec.maxPositionals == 0 ? std::string(" (this command takes no positional argument)")
                                  : " (expected at most one " + spec.positionalName + ")"));
    }
    parsed.positionals.push_back(arg);
  }
  return parsed;
}

std::string helpText(const CommandSpec& spec)
{
  std::ostringstream out;
  out << "usage: " << spec.usage << "\n\n" << spec.summary << "\n";
  if (!spec.options.empty())
  {
    out << "\noptions:\n";
    for (const OptionSpec& o : spec.options)
    {
      std::string left = "  " + o.name + (o.valueName.empty() ? "" : " " + o.valueName);
      if (left.size() < 26)
      {
        left.resize(26, ' ');
      }
      else
      {
        left += "  ";
      }
      out << left << o.help << "\n";
    }
  }
  out << "  --help                  show this help\n";
  return out.str();
}

} // namespace sim_demo
