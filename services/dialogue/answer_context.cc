#include "services/dialogue/answer_context.h"

#include <cctype>

#include "services/dialogue/cues.h"
#include "services/dialogue/question.h"
#include "services/dialogue/text.h"

namespace dialogue {

AnswerContext MakeContext(const InterpretInput& in) {
  AnswerContext ctx;
  ctx.argument = CompleteArgument(in.argument);
  for (const Candidate& c : in.candidates) ctx.candidates.push_back(CompleteCandidate(c));
  for (const Option& o : in.question.options) {
    if (o.candidate_index >= 0 && o.candidate_index < static_cast<int>(ctx.candidates.size())) {
      ctx.considered.push_back(o.candidate_index);
    }
  }
  if (ctx.considered.empty()) {
    for (size_t i = 0; i < ctx.candidates.size(); ++i) ctx.considered.push_back(static_cast<int>(i));
  }
  for (const Candidate& c : ctx.candidates) {
    std::set<std::string>& words = ctx.caption_words.emplace_back();
    const std::vector<std::string>& caption = ReadCaption(c.caption)->singular_tokens;
    words.insert(caption.begin(), caption.end());
    for (const common::Attribute& a : c.attributes) {
      for (const std::string& w : AttributeWords(a.text)) words.insert(w);
    }
  }
  ctx.expected = in.question.expected_answer;
  ctx.image_width = in.image_width;
  ctx.scene = in.scene_regions;
  ctx.annotated = in.annotated;
  return ctx;
}

const std::string& TokenAt(const std::vector<std::string>& tokens, size_t i) {
  static const std::string* empty = new std::string();
  return i < tokens.size() ? tokens[i] : *empty;
}

bool IsPunct(const std::string& t) {
  return t.size() == 1 && std::ispunct(static_cast<unsigned char>(t[0]));
}

bool IsObjectWord(const AnswerContext& ctx, const std::string& t) {
  if (t.empty()) return false;
  const std::string s = Singular(t);
  if (SameObject(s, ctx.argument.object_head)) return true;
  for (const Candidate& c : ctx.candidates) {
    if (SameObject(s, c.object_head)) return true;
  }
  return false;
}

bool CandidateHasWord(const AnswerContext& ctx, int c, const std::string& word) {
  return ctx.caption_words[c].count(Singular(word)) > 0;
}

bool CandidateMatchesAttribute(const AnswerContext& ctx, int c, const std::string& attr) {
  for (const common::Attribute& a : ctx.candidates[c].attributes) {
    if (AttributeMatches(attr, a.text)) return true;
  }
  for (const std::string& w : AttributeWords(attr)) {
    if (!CandidateHasWord(ctx, c, w)) return false;
  }
  return true;
}

bool PositionalRight(const AnswerContext& ctx, const std::vector<std::string>& tokens, size_t i) {
  const std::string& prev = i > 0 ? tokens[i - 1] : "";
  const std::string& next = i + 1 < tokens.size() ? tokens[i + 1] : "";
  if (ctx.expected == AnswerKind::kChoice && prev != "'s" && prev != "all" && prev != "is" &&
      prev != "that" && next != "," && next != "!") {
    return true;
  }
  return prev == "the" || prev == "far" || prev == "on" || prev == "to" || prev == "at" ||
         next == "side" || next == "hand" || next == "corner" || next == "of" ||
         CueLexicon::Get().IsOneWord(next) ||
         AttributeKindOf(next) != common::AttributeKind::kUnspecified || IsObjectWord(ctx, next);
}

}  // namespace dialogue
