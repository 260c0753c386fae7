// The ttr-eval tasks. Each takes the positional arguments after the task name
// (flags are parsed already) and returns the process exit code. One file per
// task: eval_<task>.cc.
#ifndef TTR_TOOLS_EVAL_EVAL_TASKS_H_
#define TTR_TOOLS_EVAL_EVAL_TASKS_H_

#include <functional>
#include <map>
#include <string>

namespace eval {

using TaskFn = std::function<int()>;

// Tasks register themselves here from their own .cc file:
//   const bool kLabelsRegistered = eval::RegisterTask("labels", &RunLabels);
// (a name of its own: ttr-eval compiles as one unity translation unit)
bool RegisterTask(const std::string& name, TaskFn fn);
const std::map<std::string, TaskFn>& Tasks();

}  // namespace eval

#endif  // TTR_TOOLS_EVAL_EVAL_TASKS_H_
