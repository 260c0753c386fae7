#include "services/dialogue/clauses.h"

#include "lexicon/wordnet.h"
#include "services/dialogue/text.h"
#include "services/dialogue/word_classes.h"

namespace dialogue {
namespace {

bool IsPossessivePronoun(const std::string& t) {
  return t == "mine" || t == "yours" || t == "his" || t == "hers" || t == "ours" || t == "theirs";
}

bool Breaks(const CueLexicon& cues, const std::string& t) { return IsPunct(t) || cues.IsClauseBreak(t); }

// A token that answers a question by itself: a cue, or a reference to one of
// the offered objects (an attribute, object, "one", position or ordinal word).
bool Answers(const std::vector<std::string>& tokens, size_t i, const CueTags& tags,
             const AnswerContext& ctx, bool cue_counts) {
  const CueLexicon& cues = CueLexicon::Get();
  const std::string& t = tokens[i];
  Position p;
  if (tags.per_token[i] != Cue::kNone) return cue_counts || cues.PositionOf(t, &p);
  return IsAttributeWord(t) || IsObjectWord(ctx, t) || cues.IsOneWord(t) ||
         cues.PositionOf(t, &p) || cues.OrdinalOf(t) != -1;
}

// "i was on the phone", "someone's at the door": a subject at tokens[k], then
// (past auxiliaries and adverbs) a verb that is neither an answer verb, a
// fetch verb nor part of a cue ("i want", "i'll take", "i don't care").
bool PronounStatement(const std::vector<std::string>& tokens, size_t k, size_t end,
                      const CueTags& tags) {
  const CueLexicon& cues = CueLexicon::Get();
  if (!cues.IsSubject(tokens[k])) return false;
  size_t v = k + 1;
  while (v < end && cues.IsVerbAdverb(tokens[v]) && tags.per_token[v] == Cue::kNone) ++v;
  if (v >= end) return false;
  const std::string& verb = tokens[v];
  return tags.per_token[v] == Cue::kNone && !cues.IsAnswerVerb(verb) && !cues.IsFetchVerb(verb);
}

// "the green one, it matches the sofa", "whichever, they both work": after the
// answer, it / they / that / this / those / these and a verb that is no copula
// say why. (Before an answer, "it's the one by the door" is the answer.)
bool OfferStatement(const std::vector<std::string>& tokens, size_t k, size_t end,
                    const CueTags& tags) {
  const CueLexicon& cues = CueLexicon::Get();
  const std::string& t = tokens[k];
  if (t != "it" && t != "they" && t != "that" && t != "this" && t != "those" && t != "these") {
    return false;
  }
  size_t v = k + 1;
  while (v < end && (cues.IsIntensifier(tokens[v]) || tokens[v] == "both" || tokens[v] == "all" ||
                     tokens[v] == "'ll" || tokens[v] == "will" || tokens[v] == "'d" ||
                     tokens[v] == "would" || tokens[v] == "'s" || tokens[v] == "has" ||
                     tokens[v] == "n't" || tokens[v] == "does" || tokens[v] == "do")) {
    ++v;
  }
  if (v >= end || tags.per_token[v] != Cue::kNone) return false;
  const std::string& verb = tokens[v];
  const int mask = WordNetPosMask(verb);
  return (mask & lexicon::kWnVerb) != 0 && !IsAttributeWord(verb) && !cues.IsDeterminer(verb) &&
         cues.RelationOf(verb) == nullptr && !cues.IsOneWord(verb) && !IsSpatialPreposition(verb) &&
         !cues.IsAnswerVerb(verb) && !cues.IsFetchVerb(verb);
}

// Answering "should I continue?" about one object: "it's for the meeting",
// "(no,) that's the corded one" say what the offered object is or is for: a
// comment, not a description of another one.
bool CommentOnOffer(const std::vector<std::string>& tokens, size_t k) {
  const std::string& t = tokens[k];
  const std::string& verb = TokenAt(tokens, k + 1);
  return (t == "it" || t == "that" || t == "this") &&
         (verb == "'s" || verb == "is" || verb == "was");
}

// A noun phrase ("the blue one", "the knife", "wood") whose last word is
// followed by a verb; *start is where the phrase begins.
bool NounStatement(const std::vector<std::string>& tokens, size_t k, const AnswerContext& ctx,
                   size_t begin, size_t* start) {
  const CueLexicon& cues = CueLexicon::Get();
  const std::string& t = tokens[k];
  if (!(cues.IsOneWord(t) || IsObjectWord(ctx, t) || KnownNoun(t) || IsAttributeWord(t)) ||
      IsPossessivePronoun(t)) {
    return false;  // "no, mine is red" describes the one wanted.
  }
  if (!NounThenVerb(tokens, k, ctx)) return false;
  size_t s = k;
  while (s > begin && (cues.IsDeterminer(tokens[s - 1]) || IsAttributeWord(tokens[s - 1]))) --s;
  // "no, the green one is glass" answering about a blue bottle: a copula after
  // an attribute no offered candidate has describes the one wanted.
  const std::string& verb = TokenAt(tokens, k + 1);
  if (verb == "is" || verb == "are" || verb == "'s" || verb == "was" || verb == "were" ||
      verb == "'re") {
    for (size_t j = s; j <= k; ++j) {
      if (!IsAttributeWord(tokens[j])) continue;
      bool offered = false;
      for (int c : ctx.considered) offered |= CandidateMatchesAttribute(ctx, c, tokens[j]);
      if (!offered) return false;
    }
  }
  *start = s;
  return true;
}

}  // namespace

bool NounThenVerb(const std::vector<std::string>& tokens, size_t i, const AnswerContext& ctx) {
  const CueLexicon& cues = CueLexicon::Get();
  const std::string& next = TokenAt(tokens, i + 1);
  const std::string& next2 = TokenAt(tokens, i + 2);
  // "a pencil would be better", "the mallet would do": a preference naming what
  // to bring, not a statement about something else.
  const std::string& next3 = TokenAt(tokens, i + 3);
  if ((next == "would" || next == "'d" || next == "will" || next == "'ll") &&
      (next2 == "do" || next2 == "work" ||
       (next2 == "be" && (next3 == "better" || next3 == "best" || next3 == "fine" ||
                          next3 == "good" || next3 == "great" || next3 == "perfect") &&
        TokenAt(tokens, i + 4) != "off"))) {  // "would be better off": about it.
    return false;
  }
  if (next == "is" || next == "are" || next == "was" || next == "were" || next == "'re" ||
      next == "has" || next == "have" || next == "had" || next == "got" || next == "will" ||
      next == "'ll" || next == "wo" || next == "ca" || next == "can" || next == "should" ||
      next == "would") {
    return true;
  }
  if (next == "'s" && cues.IsOneWord(tokens[i])) return true;  // "the black one's run out".
  if (next == "'s") {  // "the coffee's getting cold", not "the dog's bowl".
    return next2.empty() || IsPunct(next2) || next2 == "not" || next2 == "n't" || next2 == "got" ||
           next2 == "been" || next2 == "gone" || cues.IsDeterminer(next2) ||
           cues.IsIntensifier(next2) ||
           (next2.size() > 4 && next2.compare(next2.size() - 3, 3, "ing") == 0) ||
           (IsAttributeWord(next2) && !cues.IsOneWord(TokenAt(tokens, i + 3)) &&
            !IsObjectWord(ctx, TokenAt(tokens, i + 3)));
  }
  // A word WordNet knows only as a verb ("broke" aside, "left" is a position).
  const int mask = WordNetPosMask(next);
  return mask != 0 && (mask & lexicon::kWnVerb) != 0 && (mask & lexicon::kWnNoun) == 0 &&
         !IsAttributeWord(next) && cues.RelationOf(next) == nullptr && !cues.IsCueWord(next) &&
         !cues.IsFiller(next) && !cues.IsOneWord(next);
}

bool OnlyInStatements(const std::vector<std::string>& tokens, const ClauseMarks& marks,
                      const std::string& word) {
  bool seen = false;
  for (size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i] != word) continue;
    if (!marks.statement[i]) return false;
    seen = true;
  }
  return seen;
}

ClauseMarks MarkClauses(const std::vector<std::string>& tokens, const CueTags& tags,
                        const AnswerContext& ctx) {
  const CueLexicon& cues = CueLexicon::Get();
  ClauseMarks marks;
  marks.statement.assign(tokens.size(), false);
  marks.reason.assign(tokens.size(), false);
  marks.on_offer.assign(tokens.size(), false);
  // On "which one?" only a reference answers; on a yes/no question a cue does.
  const bool cue_counts = ctx.expected != AnswerKind::kChoice;
  bool answered = false;  // Some earlier token answers the question.
  size_t begin = 0;
  while (begin < tokens.size()) {
    size_t end = begin;
    while (end < tokens.size() && !Breaks(cues, tokens[end])) ++end;
    bool lead_in = true;  // Only glue, intensifiers and cues so far in this clause.
    for (size_t k = begin; k < end; ++k) {
      size_t start = k;
      const bool on_offer = lead_in && ctx.expected == AnswerKind::kYesNo && CommentOnOffer(tokens, k);
      const bool pronoun = on_offer || (lead_in && PronounStatement(tokens, k, end, tags));
      const bool noun = !pronoun && answered &&
                        ((lead_in && OfferStatement(tokens, k, end, tags)) ||
                         NounStatement(tokens, k, ctx, begin, &start));
      if (pronoun || noun) {
        // A comment on the offered object is never skipped: where it is still counts.
        const bool reason = !on_offer && (answered || (start > begin && [&] {
          for (size_t j = begin; j < start; ++j) {
            if (Answers(tokens, j, tags, ctx, cue_counts)) return true;
          }
          return false;
        }()));
        for (size_t j = start; j < end; ++j) {
          marks.statement[j] = true;
          marks.reason[j] = reason;
          marks.on_offer[j] = on_offer;
        }
        break;
      }
      const std::string& t = tokens[k];
      if (!(cues.IsGlue(t) || cues.IsIntensifier(t) || tags.per_token[k] != Cue::kNone)) {
        lead_in = false;
      }
    }
    for (size_t k = begin; k < end; ++k) {
      if (!marks.statement[k] && Answers(tokens, k, tags, ctx, cue_counts)) answered = true;
    }
    begin = end + 1;
  }
  return marks;
}

}  // namespace dialogue
