#include "clients/commands.h"

namespace clients {
namespace {
std::map<std::string, CommandFn>& Mutable() {
  static auto* commands = new std::map<std::string, CommandFn>();
  return *commands;
}
}  // namespace

bool RegisterCommand(const std::string& name, CommandFn fn) {
  Mutable()[name] = std::move(fn);
  return true;
}
const std::map<std::string, CommandFn>& Commands() { return Mutable(); }

}  // namespace clients
