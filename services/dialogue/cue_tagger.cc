#include "services/dialogue/cue_tagger.h"

#include "services/dialogue/text.h"

namespace dialogue {
namespace {

bool IsNegation(const std::string& t) { return t == "not" || t == "n't" || t == "never"; }

// The longest cue phrase starting at tokens[i] (higher priority on equal
// length); nullptr when none. Records a "not" before a reference in `tags`.
const CuePhrase* MatchAt(const std::vector<std::string>& tokens, size_t i,
                         const AnswerContext& ctx, CueTags* tags) {
  const CueLexicon& cues = CueLexicon::Get();
  const std::vector<int>* starting = cues.PhrasesStartingWith(tokens[i]);
  if (starting == nullptr) return nullptr;
  const CuePhrase* best = nullptr;
  for (int index : *starting) {
    const CuePhrase& p = cues.phrases()[index];
    if (i + p.words.size() > tokens.size()) continue;
    bool match = true;
    for (size_t k = 0; k < p.words.size() && match; ++k) match = tokens[i + k] == p.words[k];
    if (!match) continue;
    if (p.words[0] == "right" && PositionalRight(ctx, tokens, i)) continue;
    if (IsNegation(p.words[0]) && p.words.size() == 1 && NegatesReference(tokens, i, ctx)) {
      tags->negated_reference = true;
      if (tags->negations.empty() || tags->negations.back() != i) tags->negations.push_back(i);
      continue;
    }
    if (!best || p.words.size() > best->words.size() ||
        (p.words.size() == best->words.size() && CuePriority(p.cue) > CuePriority(best->cue))) {
      best = &p;
    }
  }
  return best;
}

// Negation scope: a yes within reach of a preceding negation, with only
// intensifiers, fillers or punctuation between, is a no ("isn't fine", "not
// really ok", "not so sure" stays unsure). "not anything" is a stop.
void ApplyNegationScope(const std::vector<std::string>& tokens, CueTags* tags) {
  const CueLexicon& cues = CueLexicon::Get();
  for (auto& [pos, cue] : tags->cues) {
    if (cue != Cue::kAny || tokens[pos] != "anything") continue;
    for (size_t k = pos >= 3 ? pos - 3 : 0; k < pos; ++k) {
      if (tokens[k] == "n't" || tokens[k] == "not") cue = Cue::kAbort;
    }
  }
  for (size_t k = 1; k < tags->cues.size(); ++k) {
    auto& [pos, cue] = tags->cues[k];
    const auto& [prev_pos, prev_cue] = tags->cues[k - 1];
    if (cue != Cue::kYes || prev_cue != Cue::kNo || !IsNegation(tokens[prev_pos])) continue;
    bool in_scope = true;
    for (size_t j = prev_pos + 1; j < pos && in_scope; ++j) {
      in_scope = cues.IsIntensifier(tokens[j]) || cues.IsFiller(tokens[j]);
    }
    if (in_scope && pos - prev_pos <= 3) cue = Cue::kNo;
  }
}

}  // namespace

bool CueTags::Has(Cue c) const {
  for (const auto& [pos, cue] : cues) {
    if (cue == c) return true;
  }
  return false;
}

Cue CueTags::LastYesNo() const {
  Cue last = Cue::kNone;
  for (const auto& [pos, cue] : cues) {
    if (cue == Cue::kYes || cue == Cue::kNo) last = cue;
  }
  return last;
}

bool NegatesReference(const std::vector<std::string>& tokens, size_t i, const AnswerContext& ctx) {
  const CueLexicon& cues = CueLexicon::Get();
  for (size_t k = i + 1; k < tokens.size() && k <= i + 6; ++k) {
    const std::string& t = tokens[k];
    // "not the one on the right": determiners, "one" and the preposition of a position.
    if (cues.IsDeterminer(t) || cues.IsOneWord(t) || t == "on" || t == "in" || t == "at" ||
        t == "to" || t == "far") {
      continue;
    }
    Position p;
    return AttributeKindOf(t) != common::AttributeKind::kUnspecified || cues.PositionOf(t, &p) ||
           cues.OrdinalOf(t) != -1 || IsObjectWord(ctx, t) || cues.SizeOf(t, &p) ||
           (t == "right" && PositionalRight(ctx, tokens, k));
  }
  return false;
}

CueTags TagCues(const std::vector<std::string>& tokens, const AnswerContext& ctx) {
  CueTags tags;
  tags.per_token.assign(tokens.size(), Cue::kNone);
  for (size_t i = 0; i < tokens.size();) {
    const CuePhrase* best = MatchAt(tokens, i, ctx, &tags);
    if (!best) {
      ++i;
      continue;
    }
    for (size_t k = 0; k < best->words.size(); ++k) tags.per_token[i + k] = best->cue;
    tags.cues.push_back({i, best->cue});
    if (tokens[i] == "other" || (i + 1 < tokens.size() && tokens[i + 1] == "other")) {
      tags.other_one = true;
    }
    i += best->words.size();
  }
  ApplyNegationScope(tokens, &tags);
  return tags;
}

}  // namespace dialogue

