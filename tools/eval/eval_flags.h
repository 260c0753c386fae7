// Flags shared by the ttr-eval tasks.
#ifndef TTR_TOOLS_EVAL_EVAL_FLAGS_H_
#define TTR_TOOLS_EVAL_EVAL_FLAGS_H_

#include <string>

#include "absl/flags/declare.h"

ABSL_DECLARE_FLAG(std::string, data);
ABSL_DECLARE_FLAG(std::string, pairs);
ABSL_DECLARE_FLAG(bool, json);
ABSL_DECLARE_FLAG(bool, no_hints);
ABSL_DECLARE_FLAG(std::string, models);
ABSL_DECLARE_FLAG(std::string, split);

#endif  // TTR_TOOLS_EVAL_EVAL_FLAGS_H_
