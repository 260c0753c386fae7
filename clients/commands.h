// Subcommands of ttr-client beyond health/services/wait. Each lives in its own
// clients/cmd_<name>.cc, listed in the ttr-client SRCS, and registers itself:
//   static const bool kRegistered = clients::RegisterCommand("caption", &RunCaption);
// The function gets the positional arguments (args[0] = program, args[1] = command);
// flags (--address and the command's own) are parsed already.
#ifndef TTR_CLIENTS_COMMANDS_H_
#define TTR_CLIENTS_COMMANDS_H_

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "absl/flags/declare.h"

ABSL_DECLARE_FLAG(std::string, address);  // clients/client_flags.cc

namespace clients {

using CommandFn = std::function<int(const std::vector<char*>& args)>;
bool RegisterCommand(const std::string& name, CommandFn fn);
const std::map<std::string, CommandFn>& Commands();

}  // namespace clients

#endif  // TTR_CLIENTS_COMMANDS_H_
