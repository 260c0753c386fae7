#include "services/dialogue/references.h"

#include <cctype>
#include <set>

#include "lexicon/lexicon.h"
#include "lexicon/wordnet.h"
#include "services/dialogue/clauses.h"
#include "services/dialogue/text.h"
#include "services/dialogue/word_classes.h"

namespace dialogue {
namespace {

using common::AttributeKind;

// The scan over the reply's tokens, one token at a time.
struct Scan {
  const std::vector<std::string>& tokens;
  const CueTags& tags;
  const AnswerContext& ctx;
  const CueLexicon& cues = CueLexicon::Get();
  References out;
  std::set<std::string> annotated_words;  // Attribute words taken from the annotation.
  bool after_preposition = false;
  bool in_goal = false;  // "bring it to the kitchen": words that say where, not which.
  bool in_predicate = false;  // After "it's", "that one is": a comment on the offered object.
  bool about_offer = false;   // The comment's subject is the offered object ("that one's got").
  ClauseMarks clauses;        // Statements about something else ("i was on the phone").

  const std::string& At(size_t i) const { return TokenAt(tokens, i); }
  bool SideRight(size_t i) const { return tokens[i] == "right" && PositionalRight(ctx, tokens, i); }
};

// True for words the built-in lists give a meaning.
bool KnownToLists(const std::string& w) {
  const CueLexicon& cues = CueLexicon::Get();
  Position p;
  return IsAttributeWord(w) || cues.PositionOf(w, &p) || cues.SizeOf(w, &p) ||
         cues.OrdinalOf(w) != -1 || cues.IsOneWord(w) || cues.IsFiller(w) || w == "left" ||
         w == "right" || cues.IsCueWord(w) || w == "number" || w == "option";
}

// An attribute word the annotation found is a description only where it
// modifies something: "one", an object word or a noun that can name a thing
// follows it ("the mauve one", "mauve cup"), or the reply is that word alone
// with determiners ("mauve", "the mauve?"), or the analyzer gave it a kind. "ugh no", "the usual, thanks"
// describe nothing.
bool ModifiesSomething(const Scan& s, const std::string& word) {
  bool alone = true;
  for (size_t i = 0; i < s.tokens.size(); ++i) {
    const std::string& t = s.tokens[i];
    if (t == word) {
      const std::string& next = s.At(i + 1);
      if (s.cues.IsOneWord(next) || IsObjectWord(s.ctx, next) ||
          (!next.empty() && !IsPunct(next) && !s.cues.IsFiller(next) && !s.cues.IsCueWord(next) &&
           !NamesNoThing(Singular(next)))) {
        return true;
      }
      continue;
    }
    if (!IsPunct(t) && !s.cues.IsDeterminer(t)) alone = false;
  }
  return alone;
}

// The annotation supplements the lists: only attribute words they do not know
// are taken from it, so "big", "left" or "last" keep their geometric reading.
void TakeAnnotatedAttributes(Scan* s) {
  if (!s->ctx.annotated.has_value()) return;
  for (const common::Attribute& a : s->ctx.annotated->attributes) {
    std::vector<std::string> words = AttributeWords(a.text);
    bool unknown = !words.empty();
    for (const std::string& w : words) unknown &= !KnownToLists(w);
    // A kind the analyzer knows (colour, material, ...) is an attribute wherever it stands.
    if (!unknown || (a.kind == AttributeKind::kUnspecified && !ModifiesSomething(*s, words.back())) ||
        OnlyInStatements(s->tokens, s->clauses, words.back())) {
      continue;
    }
    s->out.attributes.push_back(a.text);
    s->annotated_words.insert(words.begin(), words.end());
  }
}

// "second", "2nd from the right", "number 2", "3 one". Advances *i past the
// words it used. False when tokens[*i] is no ordinal.
bool TakeOrdinal(Scan* s, size_t* i) {
  const std::string& t = s->tokens[*i];
  // An ordinal after a content word, or after a verb with a pronoun subject,
  // says when rather than which ("whichever you find first").
  const std::string& prev = *i > 0 ? s->tokens[*i - 1] : "";
  const std::string& prev2 = *i > 1 ? s->tokens[*i - 2] : "";
  const bool after_verb = (prev2 == "you" || prev2 == "i" || prev2 == "we") &&
                          !s->cues.IsDeterminer(prev) && !IsPunct(prev);
  if (after_verb || (!prev.empty() && !IsPunct(prev) && !s->cues.IsDeterminer(prev) &&
                     !s->cues.IsFiller(prev) && !s->cues.IsCueWord(prev) &&
                     !s->cues.IsGlue(prev) && prev != "number" && prev != "option")) {
    return false;
  }
  const std::string& next = s->At(*i + 1);
  int ord = s->cues.OrdinalOf(t);
  if (ord == -1 && (t == "number" || t == "option")) {
    ord = next == "one" ? 0 : s->cues.NumberOf(next);
    if (ord != -1) ++*i;
  } else if (ord == -1 && (next == "one" || next.empty() || IsPunct(next)) &&
             !(prev == "the" && prev2 == "of")) {  // "any of the three": a count.
    ord = s->cues.NumberOf(t);
  }
  if (ord == -1) return false;
  PositionalRef ref{RefKind::kOrdinal};
  ref.ordinal = ord;
  // "second from the right", "the second one from the window".
  const size_t skip = s->cues.IsOneWord(s->At(*i + 1)) ? 1 : 0;
  const std::string& after = s->At(*i + 1 + skip);
  const std::string& after2 = s->At(*i + 2 + skip);
  if (after == "from" && (after2 == "the" || after2 == "left" || after2 == "right")) {
    const std::string& side = after2 == "the" ? s->At(*i + 3 + skip) : after2;
    if (side == "left" || side == "right") {
      ref.from_side = true;
      ref.from_right = side == "right";
      *i += (after2 == "the" ? 3 : 2) + skip;
    } else if (after2 == "the" && !side.empty() && !IsPunct(side) && CanBeLandmark(Singular(side))) {
      ref.from_landmark = Singular(side);  // "second from the window".
      *i += 3 + skip;
    }
  }
  s->out.positional.push_back(ref);
  return true;
}

// A position word ("left", "middle", "the right one"); false otherwise.
bool TakePosition(Scan* s, size_t i) {
  const std::string& t = s->tokens[i];
  // "i left it somewhere": a verb after a subject pronoun.
  const std::string& prev = i > 0 ? s->tokens[i - 1] : "";
  if (t == "left" && (prev == "i" || prev == "you" || prev == "we" || prev == "they" ||
                      prev == "she" || prev == "he")) {
    return true;  // Consumed, no position.
  }

  Position p;
  if (s->SideRight(i)) {
    p = Position::kRight;
  } else if (!s->cues.PositionOf(t, &p)) {
    return false;
  }
  // "my back is killing me", "your front door": a noun after a possessive, no
  // position; a side stays one ("on your left").
  if (IsPossessive(prev) && t != "left" && t != "right" && !s->cues.IsOneWord(s->At(i + 1))) {
    return true;  // Consumed, no position.
  }
  PositionalRef ref{RefKind::kPosition};
  ref.position = p;
  s->out.positional.push_back(ref);
  return true;
}

// A size word no offered candidate has in its caption ("the big one").
bool TakeSize(Scan* s, size_t i) {
  Position p;
  if (!s->cues.SizeOf(s->tokens[i], &p)) return false;
  for (int c : s->ctx.considered) {
    if (CandidateHasWord(s->ctx, c, s->tokens[i])) return false;
  }
  PositionalRef ref{RefKind::kSize};
  ref.position = p;
  s->out.positional.push_back(ref);
  return true;
}

// "the one i use for coffee", "the one that has a lid": a clause after "one"
// that describes the object with at least one content word. A clause made only
// of fillers points back at the request ("the one i meant", "the one you said").
bool RelativeClauseAfter(const Scan& s, size_t i) {
  if (i + 2 >= s.tokens.size() || !s.cues.IsClauseOpener(s.tokens[i + 1]) ||
      IsPunct(s.tokens[i + 2])) {
    return false;
  }
  for (size_t k = i + 2; k < s.tokens.size() && !IsPunct(s.tokens[k]); ++k) {
    const std::string& w = s.tokens[k];
    if (!s.cues.IsFiller(w) && !s.cues.IsClauseOpener(w) && s.tags.per_token[k] == Cue::kNone) {
      return true;
    }
  }
  return false;
}

// A content word: attribute-like modifier of "one", landmark, object, caption
// word, new object or unknown word.
void TakeContentWord(Scan* s, size_t i) {
  const std::string& t = s->tokens[i];
  // "that one's got a flat tyre": a comment, not a description; where it is
  // ("it's beside the table") still says which.
  if (s->about_offer && !s->after_preposition) {
    s->out.unknown_words.push_back(t);
    return;
  }
  // "i was on the phone", "someone spilled juice": a statement names nothing to fetch.
  if (s->clauses.statement[i] && !IsObjectWord(s->ctx, t) &&
      !(s->clauses.on_offer[i] && s->after_preposition)) {
    s->out.unknown_words.push_back(t);
    return;
  }
  const std::string s_word = Singular(t);
  // "the mauve one", "the shiny metal one" (stacked before an attribute and "one").
  const bool before_one = s->cues.IsOneWord(s->At(i + 1)) ||
                          (IsAttributeWord(s->At(i + 1)) && s->cues.IsOneWord(s->At(i + 2)));
  // "my rain jacket", "the travel mug": a noun modifying the object word after
  // it, marked by a determiner, possessive or attribute before it.
  const std::string& prev = i > 0 ? s->tokens[i - 1] : "";
  const bool before_object =
      IsObjectWord(s->ctx, s->At(i + 1)) &&
      (s->cues.IsDeterminer(prev) || IsPossessive(prev) || IsAttributeWord(prev));
  if (!s->after_preposition && (before_one || before_object) && !IsObjectWord(s->ctx, t)) {
    s->out.attributes.push_back(t);
    return;
  }
  if (s->after_preposition) {
    if (s->out.landmarks.empty()) s->out.landmarks.emplace_back();
    s->out.landmarks.back().words.push_back(s_word);
    return;
  }
  if (IsObjectWord(s->ctx, t)) {
    s->out.objects.push_back(s_word);
    return;
  }
  // A word the captions use besides head and attributes ("water" in "a metal water bottle").
  for (int c : s->ctx.considered) {
    if (CandidateHasWord(s->ctx, c, s_word)) {
      s->out.attributes.push_back(s_word);
      return;
    }
  }
  // An unknown word reads as a new object when an attribute marks it as a noun
  // ("a green bottle"), or a determiner does and the word is a noun the lists
  // know ("the mug"); "the weather is nice" names nothing to fetch.
  // A word WordNet knows that names no physical thing ("question", "sec",
  // "cheers") is never a new object, whatever marks it.
  // "the wrong colour", "wrong cup": what is wrong, not what to fetch.
  const std::string& before = i > 0 ? s->tokens[i - 1] : "";
  // A word right after a subject pronoun, perhaps with an adverb, is a verb:
  // "i only drink from the red one", "you keep asking".
  size_t subject = i;
  while (subject > 0 && (s->tokens[subject - 1] == "only" || s->tokens[subject - 1] == "always" ||
                         s->tokens[subject - 1] == "usually" || s->tokens[subject - 1] == "just" ||
                         s->tokens[subject - 1] == "never" || s->tokens[subject - 1] == "really")) {
    --subject;
  }
  const std::string& pronoun = subject > 0 ? s->tokens[subject - 1] : "";
  const bool verb = pronoun == "i" || pronoun == "you" || pronoun == "we" || pronoun == "they";
  const bool no_thing = (!KnownNoun(s_word) && NamesNoThing(s_word)) || NounThenVerb(s->tokens, i, s->ctx) || before == "wrong" ||
                        before == "incorrect" || NamesAttributeKind(s_word) || verb;
  const bool marked = MarkedAsNoun(s->tokens, i, s->ctx.expected);
  // The analyzer's head is a new object only when the word can name a concrete
  // thing: a noun the lists know, one whose first WordNet sense is concrete, or
  // a word WordNet lacks ("no, that's the wrong colour" names none).
  // A word WordNet lacks counts only where a determiner or possessive marks it
  // as a noun ("my airpods"); "not sure tbh", "ugh no" name nothing.
  const bool determined = s->cues.IsDeterminer(before) || IsPossessive(before);
  const bool annotated_head =
      s->ctx.annotated.has_value() && SameObject(s_word, s->ctx.annotated->object_head) &&
      !IsFunctionWord(s_word) &&
      (LexiconNoun(s_word) || WordNetFirstSenseIsThing(s_word) ||
       (WordNetNameable(s_word) == Nameable::kUnknown && determined));
  if (!no_thing && (marked || annotated_head)) {
    s->out.novel_objects.push_back(s_word);
  } else {
    s->out.unknown_words.push_back(t);
  }
}

// Words after the relation and position checks: attributes, "one" and fillers, content.
void TakeWord(Scan* s, size_t i) {
  const std::string& t = s->tokens[i];
  const std::string& next = s->At(i + 1);
  if (s->annotated_words.count(t) && !s->in_predicate) return;
  if (TakeSize(s, i)) return;
  // "that one's dirty", "it is broken": a comment on the offered object, not a
  // description; it counts only when it tells the offered candidates apart.
  if (s->in_predicate && (IsAttributeWord(t) || s->cues.IsOneWord(next) ||
                          s->annotated_words.count(t))) {
    bool some = false;
    for (int c : s->ctx.considered) some |= CandidateMatchesAttribute(s->ctx, c, t);
    if (!some) return;
  }
  if (IsAttributeWord(t) && t != "on" && t != "off" &&
      !(t == "light" && AttributeKindOf(next) != AttributeKind::kColour &&
        !s->cues.IsOneWord(next)) &&
      !s->after_preposition) {
    s->out.attributes.push_back(t);
    return;
  }
  if (s->cues.IsOneWord(t) && RelativeClauseAfter(*s, i)) s->out.clause = true;
  if (t == "one" && i > 0 && (s->cues.IsFetchVerb(s->tokens[i - 1]) ||
                              (i > 1 && s->tokens[i - 1] == "me" &&
                               s->cues.IsFetchVerb(s->tokens[i - 2])))) {
    s->out.fetch_one = true;
  }
  // Intensifiers ("obviously", "definitely") only strengthen: never a noun.
  if (s->cues.IsOneWord(t) || s->cues.IsFiller(t) || s->cues.IsDeterminer(t) ||
      s->cues.IsIntensifier(t)) {
    return;
  }
  if (std::isdigit(static_cast<unsigned char>(t[0]))) return;
  TakeContentWord(s, i);
}

// True when tokens[i] opens a phrase saying where to take the object or what
// it is for: "to", "into", "onto" not linking a relation ("next to") nor a side
// ("to the left"), "for" not after "one", or a relation word right after "it" /
// "them" / "that" ("put it on the table") or after the speaker ("i'm in the
// kitchen").
bool OpensGoal(const Scan& s, size_t i) {
  const std::string& t = s.tokens[i];
  const std::string& prev = i > 0 ? s.tokens[i - 1] : "";
  const std::string& prev2 = i > 1 ? s.tokens[i - 2] : "";
  const bool about_speaker = prev == "'m" || prev == "am" ||
                             ((prev == "'re" || prev == "are") && (prev2 == "we" || prev2 == "you"));
  if (s.cues.RelationOf(t) != nullptr &&
      (prev == "it" || prev == "them" || prev == "that" || about_speaker)) {
    return true;  // "put it on the table", "i'm in the kitchen".
  }
  // "look for a pink cup", "search for the keys": what to find, not what it is for.
  if (t == "for") {
    return !s.cues.IsOneWord(prev) && prev != "look" && prev != "search" && prev != "looking" &&
           prev != "searching" && prev != "check";
  }  // "it's for my coffee", not "the one for tea".
  if (t != "to" && t != "into" && t != "onto") return false;
  if (s.cues.RelationOf(prev) != nullptr) return false;
  size_t k = i + 1;
  while (k < s.tokens.size() && s.cues.IsDeterminer(s.tokens[k])) ++k;
  Position p;
  const std::string& head = s.At(k);
  return !(head == "left" || head == "right" || s.cues.PositionOf(head, &p));
}

// "'s" / "is" / "are" after a pronoun, "that one" or a noun ("it's", "that
// one's", "my hands are") opens a comment: its attributes count only when they
// tell the offered candidates apart; after "the one that" it is a relative
// clause ("the one that's red") and describes.
bool OpensPredicate(const Scan& s, size_t i) {
  const std::string& t = s.tokens[i];
  if (t != "'s" && t != "is" && t != "are" && t != "'re" && t != "was" && t != "looks" &&
      t != "seems") {
    return false;
  }
  const std::string& prev = i > 0 ? s.tokens[i - 1] : "";
  const std::string& prev2 = i > 1 ? s.tokens[i - 2] : "";
  if (prev.empty() || IsPunct(prev)) return false;
  if (prev == "it" || prev == "they" || prev == "those" || prev == "these") return true;
  if (prev == "that" || prev == "this" || prev == "which" || prev == "who") {
    return !s.cues.IsOneWord(prev2);
  }
  if (s.cues.IsOneWord(prev)) return prev2 == "that" || prev2 == "this";
  // After a noun: "my hands are full", "the coffee's getting cold" ("the dog's
  // bowl" opens one too, but only attributes are read as comments). "mine is
  // green" describes the one wanted.
  return !s.cues.IsFiller(prev);
}

// True when tokens[i] opens a comment whose subject is the offered object:
// "that one's got a flat tyre", "it's for the meeting", "that won't cut the
// loaf", "that's the corded one" (it, that, this, they, those, these, "that
// one", then a verb). Its nouns are not what the person wants.
bool OpensCommentOnOffer(const Scan& s, size_t i) {
  const std::string& t = s.tokens[i];
  if (t != "'s" && t != "is" && t != "are" && t != "'re" && t != "was" && t != "has" &&
      t != "have" && t != "'ve" && t != "got" && t != "wo" && t != "will" && t != "'ll" &&
      t != "ca" && t != "can" && t != "does" && t != "doesn" && t != "did" && t != "would") {
    return false;
  }
  const std::string& prev = i > 0 ? s.tokens[i - 1] : "";
  const std::string& prev2 = i > 1 ? s.tokens[i - 2] : "";
  if (prev == "it" || prev == "they" || prev == "those" || prev == "these" || prev == "that" ||
      prev == "this") {
    return true;
  }
  return s.cues.IsOneWord(prev) && (prev2 == "that" || prev2 == "this");
}

// One token of the scan; returns the index of the last token it used.
size_t ScanToken(Scan* s, size_t i) {
  const std::string& t = s->tokens[i];
  if (t == "but" || t == "and") s->in_predicate = s->about_offer = false;
  if (OpensPredicate(*s, i)) s->in_predicate = true;  // Also inside a cue ("that's my").
  if (OpensCommentOnOffer(*s, i)) s->in_predicate = s->about_offer = true;
  if (s->tags.per_token[i] != Cue::kNone && !s->SideRight(i)) return i;
  if (IsPunct(t)) {
    s->after_preposition = false;
    s->in_goal = false;
    s->in_predicate = s->about_offer = false;
    return i;
  }
  if (s->in_predicate && OpensPredicate(*s, i)) return i;
  if (s->in_goal || OpensGoal(*s, i)) {
    s->in_goal = true;
    return i;
  }
  if (TakeOrdinal(s, &i)) return i;
  const RelationWord* relation = s->cues.RelationOf(t);
  if (t == "from" && s->after_preposition && !s->out.landmarks.empty() &&
      s->out.landmarks.back().extreme != 0 && s->out.landmarks.back().words.empty()) {
    return i;  // "furthest from the bottle": one relation.
  }
  if (relation != nullptr && (!s->clauses.statement[i] || s->clauses.on_offer[i]) &&
      IsRelation(s->tokens, i)) {
    s->after_preposition = true;
    LandmarkRef ref;
    ref.relation = relation->relation;
    ref.extreme = relation->extreme;
    ref.feature = t == "with";
    s->out.landmarks.push_back(ref);
    return i;
  }
  const std::string& next = s->At(i + 1);
  if ((t == "far" || t == "furthest" || t == "farthest" || t == "further" || t == "farther") &&
      (next == "left" || next == "right" || next == "leftmost" ||
                     next == "rightmost")) {
    return i;  // "far right", "furthest right" is the rightmost.
  }
  Position p;
  const bool position_word = s->SideRight(i) || s->cues.PositionOf(t, &p);
  if (!position_word && (relation != nullptr || IsSpatialPreposition(t) || t == "to" || t == "of")) {
    return i;  // "on the left", "in the middle", "at the back".
  }
  if (TakePosition(s, i)) return i;
  TakeWord(s, i);
  return i;
}

}  // namespace

// Moves what the last token added to the positive lists into the negated ones.
template <typename T>
void MoveTail(std::vector<T>* from, size_t keep, std::vector<T>* to) {
  for (size_t k = keep; k < from->size(); ++k) to->push_back(std::move((*from)[k]));
  from->resize(keep);
}

References FindReferences(const std::vector<std::string>& tokens, const CueTags& tags,
                          const AnswerContext& ctx) {
  Scan scan{tokens, tags, ctx};
  scan.clauses = MarkClauses(tokens, tags, ctx);
  TakeAnnotatedAttributes(&scan);
  bool negated = false;
  size_t next_negation = 0;
  for (size_t i = 0; i < tokens.size(); ++i) {
    if (next_negation < tags.negations.size() && tags.negations[next_negation] == i) {
      negated = true;
      ++next_negation;
    } else if (IsPunct(tokens[i]) || tokens[i] == "but") {
      negated = false;
    }
    References& out = scan.out;
    const size_t attributes = out.attributes.size(), objects = out.objects.size(),
                 positional = out.positional.size();
    const bool clause = out.clause;
    const size_t landmarks = out.landmarks.size();
    if (scan.clauses.reason[i]) continue;  // "no, the blue one's broken": why, not which.
    i = ScanToken(&scan, i);
    if (!negated) continue;
    // "that's not the one i was thinking of": a denial, not a description.
    if (out.clause && !clause) {
      out.clause = false;
      out.negated_clause = true;
    }
    MoveTail(&out.attributes, attributes, &out.negated_attributes);
    MoveTail(&out.objects, objects, &out.negated_objects);
    MoveTail(&out.positional, positional, &out.negated_positional);
    if (out.landmarks.size() > landmarks) out.landmarks.back().negated = true;
  }
  // A relation phrase with no content word after it names no landmark.
  std::vector<LandmarkRef> kept;
  // Nor one whose words all name no physical thing ("hang on a sec", "in a minute").
  // A landmark names a place or a thing ("at three", "on the weather" do not),
  // or a word of the captions or the scene.
  for (LandmarkRef& l : scan.out.landmarks) {
    bool thing = false;
    for (const std::string& w : l.words) thing |= CanBeLandmark(w) || InScene(ctx, w);
    if (thing) kept.push_back(std::move(l));
  }
  scan.out.landmarks = std::move(kept);
  return scan.out;
}

}  // namespace dialogue
