// ttr-eval: evaluation over DESIGN.md section 4 datasets.
//   ttr-eval labels       --data F [--json]
//   ttr-eval instructions --data F [--json]
//   ttr-eval ambiguity    --data F [--no-hints] [--json]
//   ttr-eval answers      --data F [--json]
//   ttr-eval words        --pairs F [--json]
// Flags shared by tasks (--data, --json, ...) are defined in eval_flags.cc.
#include <cstdio>
#include <string>

#include "common/flags.h"
#include "tools/eval/eval_tasks.h"

namespace eval {

std::map<std::string, TaskFn>& MutableTasks() {
  static auto* tasks = new std::map<std::string, TaskFn>();
  return *tasks;
}
bool RegisterTask(const std::string& name, TaskFn fn) {
  MutableTasks()[name] = std::move(fn);
  return true;
}
const std::map<std::string, TaskFn>& Tasks() { return MutableTasks(); }

}  // namespace eval

int main(int argc, char** argv) {
  // DESIGN.md spells the flag --no-hints; absl flags use underscores.
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--no-hints") argv[i] = const_cast<char*>("--no_hints");
  }
  std::vector<char*> args = common::ParseFlagsWithEnvironment(
      argc, argv, "ttr-eval <labels|instructions|ambiguity|answers|words> --data F [--json]");
  std::string names;
  for (const auto& [name, fn] : eval::Tasks()) names += (names.empty() ? "" : ", ") + name;
  if (args.size() < 2) {
    std::fprintf(stderr, "usage: ttr-eval <task> --data F [--json]; tasks: %s\n", names.c_str());
    return 2;
  }
  auto it = eval::Tasks().find(args[1]);
  if (it == eval::Tasks().end()) {
    std::fprintf(stderr, "ttr-eval: unknown task '%s' (built: %s)\n", args[1], names.c_str());
    return 2;
  }
  return it->second();
}
