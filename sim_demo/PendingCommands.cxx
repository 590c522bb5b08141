// Subcommands whose issue has not landed: their usage is fixed by CONTRACTS.md §1, `--help`
// prints it, and running one says which issue brings it (exit 1), never a fake result.
#include <iostream>
#include <map>

#include "cloudlayer/Errors.h"
#include "Commands.h"

namespace sim_demo
{

namespace
{
struct Pending
{
  std::string usage;
  std::string summary;
  std::string issue;
};

const std::map<std::string, Pending>& pendingCommands()
{
  static const std::map<std::string, Pending> commands{};
  return commands;
}
} // namespace

bool isPendingCommand(const std::string& name)
{
  return pendingCommands().count(name) > 0;
}

int pendingCommand(const std::string& name, const Args& args)
{
  const Pending& p = pendingCommands().at(name);
  for (const std::string& a : args)
  {
    if (a == "--help" || a == "-h")
    {
      std::cout << "usage: " << p.usage << "\n\n" << p.summary << "\n\nNot implemented yet: arrives with issue "
                << p.issue << ".\n";
      return 0;
    }
  }
  throw cloudlayer::RuntimeFailure("sim_demo " + name + ": not implemented yet (issue " + p.issue + ")");
}

} // namespace sim_demo
