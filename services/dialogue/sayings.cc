#include "services/dialogue/sayings.h"

#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/types/span.h"

namespace dialogue {
namespace {

constexpr const char* kAskDescription[] = {
    "OK, not that one. What should I look for instead?",
    "All right. Can you describe the one you want?",
    "OK. Which object should I take instead?"};
constexpr const char* kAskDescriptionAgain[] = {
    "Sorry, I didn't get that. Can you describe the object, like \"the blue mug\"?",
    "Sorry, I didn't catch that. Which object do you mean? For example \"the small glass\"."};
constexpr const char* kAskObject[] = {
    "Which object do you mean?",
    "Which object do you mean? You can describe it, like \"the blue mug\"."};

// The fixed sentences: one phrasing each.
const char* Fixed(SayingKind kind) {
  switch (kind) {
    case SayingKind::kNotUnderstood:
      return "Sorry, I didn't understand what to do. Could you say it another way?";
    case SayingKind::kTooManyQuestions:
      return "Sorry, I couldn't work out which one you mean, so I'll stop here.";
    case SayingKind::kDeclined: return "OK, I'll stop here. Tell me if you want something else.";
    case SayingKind::kStopped: return "OK, I'll stop.";
    case SayingKind::kStillUnclear:
      return "Sorry, I still don't understand, so I'll stop here. You can give me the task again.";
    case SayingKind::kCancelled: return "OK, I've cancelled the task.";
    default: return nullptr;
  }
}

absl::Span<const char* const> Phrasings(SayingKind kind) {
  switch (kind) {
    case SayingKind::kAskDescription: return kAskDescription;
    case SayingKind::kAskDescriptionAgain: return kAskDescriptionAgain;
    case SayingKind::kAskObject: return kAskObject;
    default: return {};
  }
}

absl::StatusOr<std::string> WillDo(const SayingInput& in) {
  if (!in.goal.empty()) return absl::StrCat("OK, I'll go ", in.goal, ".");
  if (in.task_text.empty()) return absl::InvalidArgumentError("task_text: needed to say WILL_DO");
  return absl::StrCat("OK, I'll ", absl::AsciiStrToLower(in.task_text), ".");
}

absl::StatusOr<std::string> WillLook(const SayingInput& in) {
  if (in.object.empty()) return absl::InvalidArgumentError("object: needed to say WILL_LOOK");
  const std::string where = !in.area.empty()    ? absl::StrCat(" in the ", in.area)
                            : !in.place.empty() ? absl::StrCat(" ", in.place)
                                                : "";
  return absl::StrCat("OK, I'll look for ", in.object, where, ".");
}

}  // namespace

int PhrasingCount(SayingKind kind) {
  const size_t n = Phrasings(kind).size();
  return n == 0 ? 1 : static_cast<int>(n);
}

absl::StatusOr<Saying> Say(const SayingInput& in) {
  Saying out;
  if (const char* fixed = Fixed(in.kind)) {
    out.text = fixed;
    return out;
  }
  absl::Span<const char* const> phrasings = Phrasings(in.kind);
  if (!phrasings.empty()) {
    out.phrasing = static_cast<int>(in.seed % phrasings.size());
    out.text = phrasings[out.phrasing];
    return out;
  }
  absl::StatusOr<std::string> text;
  switch (in.kind) {
    case SayingKind::kWillDo: text = WillDo(in); break;
    case SayingKind::kWillLook: text = WillLook(in); break;
    case SayingKind::kCannotPlan:
      if (in.reason.empty()) return absl::InvalidArgumentError("reason: needed to say CANNOT_PLAN");
      text = absl::StrCat("Sorry, I can't plan that: ", in.reason, ".");
      break;
    default: return absl::InvalidArgumentError("saying: unknown kind");
  }
  if (!text.ok()) return text.status();
  out.text = *std::move(text);
  return out;
}

}  // namespace dialogue
