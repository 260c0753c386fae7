#include "services/dialogue/rewrite.h"

#include "absl/strings/str_join.h"
#include "services/dialogue/text.h"

namespace dialogue {
namespace {

// True for the word a description may start with: a determiner, attribute,
// position, ordinal, "one" or any word that is not a filler.
bool StartsContent(const std::string& t) {
  const CueLexicon& cues = CueLexicon::Get();
  if (t == "that" || t == "this" || t == "some") return false;
  Position p;
  return cues.IsDeterminer(t) || AttributeKindOf(t) != common::AttributeKind::kUnspecified ||
         cues.PositionOf(t, &p) || cues.OrdinalOf(t) != -1 || cues.IsOneWord(t) ||
         !cues.IsFiller(t);
}

std::vector<std::string> ContentWords(const std::vector<std::string>& tokens, const CueTags& tags) {
  const CueLexicon& cues = CueLexicon::Get();
  std::vector<std::string> words;
  for (size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    if (IsPunct(t)) continue;
    const Cue cue = tags.per_token[i];
    if ((cue == Cue::kYes || cue == Cue::kNo || cue == Cue::kAny) &&
        !(t == "right" || t == "near" || t == "close")) {
      continue;
    }
    if (words.empty() && !StartsContent(t)) continue;
    words.push_back(t);
  }
  while (!words.empty() && (cues.IsTrailer(words.back()) || IsPunct(words.back()))) {
    words.pop_back();
  }
  return words;
}

}  // namespace

std::string RewriteDescription(const std::vector<std::string>& tokens, const CueTags& tags,
                               const References& refs, const AnswerContext& ctx) {
  const CueLexicon& cues = CueLexicon::Get();
  std::vector<std::string> words = ContentWords(tokens, tags);
  const std::string head = ctx.argument.object_head.empty() ? "one" : ctx.argument.object_head;
  if (refs.objects.empty() && refs.novel_objects.empty()) {
    bool replaced = false;
    for (std::string& w : words) {
      if (cues.IsOneWord(w) && !replaced) {
        w = head;
        replaced = true;
      }
    }
    if (!replaced) {
      // The head goes after the last attribute or position word before a relation.
      size_t at = words.size();
      for (size_t k = 1; k < words.size(); ++k) {
        if (IsSpatialPreposition(words[k])) {
          at = k;
          break;
        }
      }
      words.insert(words.begin() + at, head);
    }
  }
  if (words.empty() || !cues.IsDeterminer(words[0])) words.insert(words.begin(), "the");
  return absl::StrJoin(words, " ");
}

}  // namespace dialogue
