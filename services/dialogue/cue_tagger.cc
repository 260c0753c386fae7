#include "services/dialogue/cue_tagger.h"

#include "services/dialogue/references.h"
#include "services/dialogue/text.h"

namespace dialogue {
namespace {

bool IsNegation(const std::string& t) { return t == "not" || t == "n't" || t == "never"; }

// A token standing for a phrase's word: the word itself, another pronoun for
// the offered object opening the phrase ("it'll do" as "that'll do"; not
// inside it: "leave that one" is not "leave it"), or the full or contracted
// form of an auxiliary ("that would do" as "that'd do").
bool SameCueWord(const std::string& word, const std::string& token, bool opening = true) {
  if (word == token) return true;
  auto group = [opening](const std::string& w) {
    if (opening && (w == "that" || w == "it" || w == "this")) return 1;
    if (w == "'ll" || w == "will") return 2;
    if (w == "'d" || w == "would") return 3;
    return 0;
  };
  return group(word) != 0 && group(word) == group(token);
}

// Tokens phrase `p` covers from tokens[i], letting intensifiers and hedges sit
// inside it ("don't really care", "doesn't actually matter", "that's probably
// it"); 0 when it does not match.
size_t Covers(const CuePhrase& p, const std::vector<std::string>& tokens, size_t i) {
  const CueLexicon& cues = CueLexicon::Get();
  size_t t = i;
  for (size_t k = 0; k < p.words.size(); ++k, ++t) {
    while (k > 0 && t < tokens.size() && !SameCueWord(p.words[k], tokens[t], false) &&
           (cues.IsIntensifier(tokens[t]) || cues.IsHedge(tokens[t]))) {
      ++t;
    }
    if (t >= tokens.size() || !SameCueWord(p.words[k], tokens[t], k == 0)) return 0;
  }
  return t - i;
}

// "leave it by the door", "drop it there": a stop phrase ending in "it" that
// goes on to say where is a placement, not a stop.
bool PlacesIt(const CuePhrase& p, const std::vector<std::string>& tokens, size_t end) {
  if (p.cue != Cue::kAbort || p.words.back() != "it" || end >= tokens.size()) return false;
  const std::string& next = tokens[end];
  return next == "there" || next == "here" || CueLexicon::Get().RelationOf(next) != nullptr;
}

// The longest cue phrase starting at tokens[i] (higher priority on equal
// length) and the tokens it covers; nullptr when none. Records a "not" before
// a reference in `tags`.
const CuePhrase* MatchAt(const std::vector<std::string>& tokens, size_t i,
                         const AnswerContext& ctx, CueTags* tags, size_t* covered) {
  const CueLexicon& cues = CueLexicon::Get();
  std::vector<int> starting;
  for (const char* first : {"that", "it", "this"}) {
    if (!SameCueWord(first, tokens[i])) continue;
    const std::vector<int>* more = cues.PhrasesStartingWith(first);
    if (more != nullptr) starting.insert(starting.end(), more->begin(), more->end());
  }
  if (starting.empty()) {
    const std::vector<int>* own = cues.PhrasesStartingWith(tokens[i]);
    if (own == nullptr) return nullptr;
    starting = *own;
  }
  const CuePhrase* best = nullptr;
  for (int index : starting) {
    const CuePhrase& p = cues.phrases()[index];
    const size_t n = Covers(p, tokens, i);
    if (n == 0 || PlacesIt(p, tokens, i + n)) continue;
    if (p.words[0] == "right" && PositionalRight(ctx, tokens, i)) continue;
    // "right now", "right away", "right there": an adverb, not agreement.
    if (p.words.size() == 1 && p.words[0] == "right" && i + 1 < tokens.size() &&
        (tokens[i + 1] == "now" || tokens[i + 1] == "away" || tokens[i + 1] == "there" ||
         tokens[i + 1] == "here")) {
      continue;
    }
    // "that one's dirty", "this one is broken": the subject of a comment, not a yes.
    if (p.cue == Cue::kYes && p.words.size() == 2 && CueLexicon::Get().IsOneWord(p.words[1]) &&
        i + n < tokens.size() &&
        (tokens[i + n] == "'s" || tokens[i + n] == "is" || tokens[i + n] == "was" ||
         tokens[i + n] == "looks" || tokens[i + n] == "seems" || tokens[i + n] == "has")) {
      continue;
    }
    if (IsNegation(p.words[0]) && p.words.size() == 1 && NegatesReference(tokens, i, ctx)) {
      tags->negated_reference = true;
      if (tags->negations.empty() || tags->negations.back() != i) tags->negations.push_back(i);
      continue;
    }
    if (!best || n > *covered || (n == *covered && CuePriority(p.cue) > CuePriority(best->cue))) {
      best = &p;
      *covered = n;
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
    // "not the one i was thinking of": "one" and a relative clause.
    if (cues.IsOneWord(t) && k + 1 < tokens.size()) {
      const std::string& n = tokens[k + 1];
      if (n == "i" || n == "you" || n == "we" || n == "he" || n == "she" || n == "they" ||
          n == "that" || n == "which" || n == "who") {
        return true;
      }
    }
    if (IsRelation(tokens, k)) return true;  // "not the one by the lamp", "isn't on the plate".
    // "not the one on the right": determiners, "one" and the preposition of a position.
    if (cues.IsDeterminer(t) || cues.IsOneWord(t) || t == "on" || t == "in" || t == "at" ||
        t == "to" || t == "far") {
      continue;
    }
    Position p;
    // Also a word only the captions use ("not the spiral" for a spiral notebook).
    bool caption_word = false;
    for (int c : ctx.considered) caption_word |= CandidateHasWord(ctx, c, Singular(t));
    return AttributeKindOf(t) != common::AttributeKind::kUnspecified || cues.PositionOf(t, &p) ||
           cues.OrdinalOf(t) != -1 || IsObjectWord(ctx, t) || cues.SizeOf(t, &p) || caption_word ||
           (t == "right" && PositionalRight(ctx, tokens, k));
  }
  return false;
}

CueTags TagCues(const std::vector<std::string>& tokens, const AnswerContext& ctx) {
  CueTags tags;
  tags.per_token.assign(tokens.size(), Cue::kNone);
  for (size_t i = 0; i < tokens.size();) {
    size_t covered = 0;
    const CuePhrase* best = MatchAt(tokens, i, ctx, &tags, &covered);
    if (!best) {
      ++i;
      continue;
    }
    for (size_t k = 0; k < covered; ++k) tags.per_token[i + k] = best->cue;
    tags.cues.push_back({i, best->cue});
    if (tokens[i] == "other" || (i + 1 < tokens.size() && tokens[i + 1] == "other")) {
      tags.other_one = true;
    }
    i += covered;
  }
  ApplyNegationScope(tokens, &tags);
  return tags;
}

}  // namespace dialogue

