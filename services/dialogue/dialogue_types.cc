#include "services/dialogue/dialogue_types.h"

namespace dialogue {
namespace {

constexpr const char* kStateNames[] = {"", "NQ", "AA", "IMA", "AM", "ANF", "AOA", "NF"};
constexpr const char* kActNames[] = {"",    "affirm",   "deny",  "select",
                                     "any", "rephrase", "abort", "unclear"};

}  // namespace

const char* StateName(State state) { return kStateNames[static_cast<int>(state)]; }

bool ParseState(const std::string& name, State* out) {
  for (int i = 1; i < 8; ++i) {
    if (name == kStateNames[i]) {
      *out = static_cast<State>(i);
      return true;
    }
  }
  return false;
}

const char* ActName(Act act) { return kActNames[static_cast<int>(act)]; }

bool ParseAct(const std::string& name, Act* out) {
  for (int i = 1; i < 8; ++i) {
    if (name == kActNames[i]) {
      *out = static_cast<Act>(i);
      return true;
    }
  }
  return false;
}

}  // namespace dialogue
