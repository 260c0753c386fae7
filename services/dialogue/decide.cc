#include "services/dialogue/decide.h"

#include <algorithm>

#include "services/dialogue/asks_back.h"
#include "services/dialogue/criteria.h"
#include "services/dialogue/rewrite.h"
#include "services/dialogue/yes_no.h"
#include "services/dialogue/text.h"

namespace dialogue {
namespace {

using common::Attribute;
using common::AttributeKind;

// True when some candidate's caption names an attribute of that kind.
bool SomeCandidateHasKind(const AnswerContext& ctx, AttributeKind kind) {
  for (const Candidate& c : ctx.candidates) {
    for (const Attribute& a : c.attributes) {
      if (a.kind == kind) return true;
    }
  }
  return false;
}

// An attribute no candidate has, other than one the argument already named.
// When the other words already settle one candidate, an attribute of a kind
// no caption mentions ("the shiny metal one": no caption says how shiny) is a
// detail the captions left out, not a new description; so is a modifier the
// lexicon does not know.
bool NovelAttribute(const References& refs, const AnswerContext& ctx, bool unique) {
  for (const std::string& a : refs.attributes) {
    bool in_argument = false;
    for (const Attribute& w : ctx.argument.attributes) in_argument |= AttributeMatches(a, w.text);
    if (in_argument) continue;
    const AttributeKind kind = AttributeKindOf(a);
    if (unique && (kind == AttributeKind::kUnspecified || !SomeCandidateHasKind(ctx, kind))) continue;
    bool anywhere = false;
    for (size_t c = 0; c < ctx.candidates.size(); ++c) {
      anywhere |= CandidateMatchesAttribute(ctx, static_cast<int>(c), a);
    }
    if (!anywhere) return true;
  }
  return false;
}

// A correction of the request: a no or a correction word ("actually", "i
// meant", "instead").
bool Corrects(const Reading& r) {
  const CueLexicon& cues = CueLexicon::Get();
  if (r.tags.Has(Cue::kNo)) return true;
  for (const std::string& t : r.tokens) {
    if (cues.IsCorrection(t)) return true;
  }
  return false;
}

// "mine is on the desk", "it's in the sink", "they should be by the door": a
// statement of where the wanted object is (a pronoun, then a verb) restates
// the request rather than pointing at an option.
bool StatesWhere(const std::vector<std::string>& tokens) {
  const CueLexicon& cues = CueLexicon::Get();
  size_t i = 0;
  while (i < tokens.size() && (cues.IsGlue(tokens[i]) || IsPunct(tokens[i]))) ++i;
  const std::string& subject = TokenAt(tokens, i);
  const std::string& verb = TokenAt(tokens, i + 1);
  const bool pronoun = cues.IsSubject(subject) || subject == "mine" || subject == "it" ||
                       subject == "they" || subject == "ours" || subject == "hers" ||
                       subject == "his" || subject == "theirs" || subject == "yours";
  return pronoun && (verb == "'s" || verb == "is" || verb == "are" || verb == "'re" ||
                     verb == "was" || verb == "were" || verb == "should" || verb == "must");
}

// A landmark the scene's boxes do not settle but the offered captions do
// ("the one by the sink" beside "a cup in the sink"): answering "which one?"
// without correcting the request, it picks that candidate.
bool PicksByCaption(const Reading& r, const AnswerContext& ctx, bool unique) {
  return unique && ctx.expected == AnswerKind::kChoice && !Corrects(r) && !StatesWhere(r.tokens);
}

// True when every landmark names an object the scene has (a region whose head
// is that object): "the one by the fridge, red lid" with a fridge in view.
bool LandmarksInView(const Reading& r, const AnswerContext& ctx) {
  const std::vector<std::string> heads = RegionHeads(ctx.scene);
  for (const LandmarkRef& l : r.refs.landmarks) {
    bool seen = false;
    for (const std::string& w : l.words) {
      for (const std::string& h : heads) seen |= SameObject(w, h);
    }
    if (!seen) return false;
  }
  return true;
}

// A landmark the offered candidates' captions do not mention and the scene does
// not resolve. When the reply's other words settle one candidate, a landmark
// the scene has is where that candidate stands, not a new description.
bool LandmarkUnmatched(const Reading& r, const AnswerContext& ctx, bool picks) {
  if (r.resolution.landmark_in_scene) return false;
  if (picks && LandmarksInView(r, ctx)) return false;
  for (const LandmarkRef& l : r.refs.landmarks) {
    for (const std::string& w : l.words) {
      bool hit = false;
      for (int c : ctx.considered) hit |= CandidateHasWord(ctx, c, w);
      if (!hit) return true;
    }
  }
  return false;
}

// "the coffee one", "the one my mum gave me", "the one with the lipstick on
// it", "the claw hammer" among hammers: answering "which one?", a phrase
// headed by "one" or the argument's object after a determiner points at one
// of the options. When it settles none, names no new object,
// corrects nothing, restates no request (request_verbs.txt) and names no
// place (one the scene lacks may be where grounding finds it), it is no new
// description to ground again but a pointer the robot cannot follow: unclear,
// so the question is asked again.
bool PointsAtNoOption(const Reading& r, const AnswerContext& ctx, bool unique) {
  if (ctx.expected != AnswerKind::kChoice || unique || !r.refs.novel_objects.empty() ||
      r.refs.AnyNegated() || Corrects(r) || StatesWhere(r.tokens)) {
    return false;
  }
  const CueLexicon& cues = CueLexicon::Get();
  for (const std::string& t : r.tokens) {
    if (cues.IsRequestVerb(t)) return false;  // "bring me the purple one": asked anew.
  }
  // A place ("the one on the windowsill") may be where grounding finds it.
  for (const LandmarkRef& l : r.refs.landmarks) {
    if (!l.feature) return false;
  }
  for (size_t i = 0; i < r.tokens.size(); ++i) {
    const bool head = r.tokens[i] == "one" || r.tokens[i] == "ones" ||
                      SameObject(Singular(r.tokens[i]), ctx.argument.object_head);
    if (!head || TokenAt(r.tokens, i + 1) == "of") continue;
    for (size_t k = i; k > 0 && k + 3 >= i && !IsPunct(r.tokens[k - 1]); --k) {
      const std::string& d = r.tokens[k - 1];
      if (d == "the" || d == "that" || d == "this" || d == "those") return true;
    }
  }
  return false;
}

// The answer names an attribute of the argument that the one offered candidate
// contradicts with another attribute of the same kind (AM).
bool InsistsOnArgument(const References& refs, const AnswerContext& ctx) {
  if (ctx.considered.size() != 1) return false;
  const int c = ctx.considered[0];
  for (const std::string& a : refs.attributes) {
    for (const Attribute& w : ctx.argument.attributes) {
      if (!AttributeMatches(a, w.text) || CandidateMatchesAttribute(ctx, c, a)) continue;
      for (const Attribute& seen : ctx.candidates[c].attributes) {
        if (seen.kind == w.kind && seen.kind != AttributeKind::kUnspecified) return true;
      }
    }
  }
  return false;
}

Interpretation Make(Act act, float confidence, int choice = -1) {
  Interpretation r;
  r.act = act;
  r.confidence = confidence;
  r.choice = choice;
  return r;
}

Interpretation Rephrase(const Reading& r, const AnswerContext& ctx, float confidence, int choice) {
  Interpretation out = Make(Act::kRephrase, confidence, choice);
  out.new_description = RewriteDescription(r.tokens, r.tags, r.refs, ctx);
  return out;
}

// "no, the other one" to a yes/no question about one of exactly two candidates.
int OtherCandidate(const Reading& r, const AnswerContext& ctx) {
  if (!r.tags.other_one || ctx.expected != AnswerKind::kYesNo || ctx.candidates.size() != 2 ||
      ctx.considered.size() != 1) {
    return -1;
  }
  return 1 - ctx.considered[0];
}

// The acts that follow from what the references resolved to; kUnspecified when none.
Interpretation DecideByReference(const Reading& r, const AnswerContext& ctx, float base) {
  const std::vector<int>& s = r.resolution.remaining;
  const bool applied = r.resolution.applied;
  const bool unique = applied && s.size() == 1;
  if (r.refs.AnyNegated()) {
    // What is left once the negated references are taken away: a choice when one remains.
    std::vector<int> rest;
    for (int c : applied ? s : ctx.considered) {
      const auto& ex = r.resolution.excluded;
      if (std::find(ex.begin(), ex.end(), c) == ex.end()) rest.push_back(c);
    }
    if (ctx.expected == AnswerKind::kChoice && rest.size() == 1 && !r.resolution.excluded.empty()) {
      return Make(Act::kSelect, base * 0.9f, rest[0]);
    }
    // "not the one by the laptop" among four: it leaves several, so it picks
    // none; a no to every candidate is a deny.
    // "not the one by the window, the other one" among four: "the other" is no
    // no to all of them.
    if (ctx.expected == AnswerKind::kChoice && rest.size() > 1 && !r.resolution.excluded.empty() &&
        (r.tags.LastYesNo() != Cue::kNo || r.tags.other_one)) {
      return Make(Act::kUnclear, 0.4f);
    }
    return Make(Act::kDeny, base * 0.9f);
  }
  if (!unique) return Make(Act::kUnspecified, 0);
  const Cue yes_no = YesNo(r.tokens, r.tags);
  if (ctx.expected == AnswerKind::kYesNo && yes_no == Cue::kYes) return Make(Act::kAffirm, base);
  if (ctx.expected == AnswerKind::kYesNo && yes_no == Cue::kNo) return Make(Act::kDeny, base);
  // "i can live with red", "blue will have to do": answering "should I
  // continue?" about the one offered object, naming it accepts it.
  if (ctx.expected == AnswerKind::kYesNo && ctx.considered.size() == 1 && s[0] == ctx.considered[0]) {
    return Make(Act::kAffirm, base * 0.9f);
  }
  return Make(Act::kSelect, base, s[0]);
}

// Yes, no, hedge or unclear once no reference settled the answer.
Interpretation DecideByCues(const Reading& r, const AnswerContext& ctx, float base) {
  const float weight = r.resolution.applied ? 0.7f : 1.0f;
  const Cue yes_no = YesNo(r.tokens, r.tags);
  // A bare yes answers no "which one?": it picks none of them ("yeah", "ok").
  if (yes_no == Cue::kYes && ctx.expected == AnswerKind::kChoice) return Make(Act::kUnclear, 0.4f);
  if (yes_no == Cue::kYes && !UnsureAfterYes(r.tags)) return Make(Act::kAffirm, base * weight);
  if (yes_no == Cue::kNo) return Make(Act::kDeny, base * weight);
  // A "not" that negated no reference after all ("not the one i meant") is a no.
  if (yes_no == Cue::kNone && r.tags.negated_reference && !r.refs.AnyNegated()) {
    return Make(Act::kDeny, base * weight * 0.9f);
  }
  if (IsBareHedge(r.tokens, ctx.expected)) return Make(Act::kAffirm, 0.5f);
  if (IsBareIntensifier(r.tokens, ctx.expected)) return Make(Act::kAffirm, base * 0.8f);
  if (IsBareThanks(r.tokens, ctx.expected)) return Make(Act::kAffirm, base * 0.8f);
  return Make(Act::kUnclear, 0.3f);
}

// The reply's references include a noun beyond the argument's object: a
// landmark, another object, or a caption word that is no attribute ("the paint
// can up on the top shelf"; not "the white cup").
bool NamesMoreThanTheArgument(const Reading& r, const AnswerContext& ctx) {
  if (!r.refs.landmarks.empty()) return true;
  for (const std::string& o : r.refs.objects) {
    if (!SameObject(o, ctx.argument.object_head)) return true;
  }
  for (const std::string& a : r.refs.attributes) {
    if (AttributeKindOf(a) == common::AttributeKind::kUnspecified &&
        ctx.argument.text.find(a) == std::string::npos) {
      return true;
    }
  }
  return false;
}

// "oh wait i meant a plastic one", "the red one instead": the reply says what
// the request should have been ("meant", "instead"), not which option it takes
// ("red. no wait, green" corrects only the reply and is a select).
bool RestatesTheRequest(const std::vector<std::string>& tokens) {
  for (const std::string& t : tokens) {
    if (t == "meant" || t == "instead") return true;
  }
  return false;
}

// "then just bring the frying pan", "bring the power bank instead": the reply
// names another object of the scene that the question did not offer; its index
// when exactly one candidate is that object, else -1.
int OtherObjectNamed(const Reading& r, const AnswerContext& ctx) {
  int found = -1;
  for (const std::string& o : r.refs.objects) {
    if (SameObject(o, ctx.argument.object_head)) continue;
    for (size_t c = 0; c < ctx.candidates.size(); ++c) {
      const int ci = static_cast<int>(c);
      if (std::find(ctx.considered.begin(), ctx.considered.end(), ci) != ctx.considered.end()) continue;
      if (!SameObject(o, ctx.candidates[c].object_head)) continue;
      if (found >= 0 && found != ci) return -1;
      found = ci;
    }
  }
  return found;
}

// "any clean one", "any old towel": a don't-care "any" before a condition no
// caption settles (any of them may meet it) and the argument's object or
// "one" picks any of them.
bool AnyWithCondition(const Reading& r, const AnswerContext& ctx) {
  size_t i = 0;
  while (i < r.tokens.size() && CueLexicon::Get().IsGlue(r.tokens[i])) ++i;
  if (TokenAt(r.tokens, i) != "any" || r.tags.per_token[i] != Cue::kAny) return false;
  if (!r.refs.novel_objects.empty() || !r.refs.landmarks.empty()) return false;
  for (size_t k = i + 1; k < r.tokens.size() && k <= i + 3; ++k) {
    const std::string& t = r.tokens[k];
    if (CueLexicon::Get().IsOneWord(t) || SameObject(Singular(t), ctx.argument.object_head)) {
      return k > i + 1;
    }
  }
  return false;
}

// "forget the hammer, bring the toolbox", "just bring the torch, i'll swap them
// myself": an imperative request verb with an object other than the
// argument's drops only the old request; the stop phrase is no abort ("forget
// it, i'll get the mug myself" still is).
bool AsksForAnother(const Reading& r, const AnswerContext& ctx) {
  // An imperative: the verb opens its clause ("forget it, i'll take the bus" and
  // "no need" are no requests).
  bool request = false;
  for (size_t i = 0; i < r.tokens.size(); ++i) {
    const std::string& prev = i > 0 ? r.tokens[i - 1] : ",";
    const bool opens = IsPunct(prev) || prev == "just" || prev == "then" || prev == "and" ||
                       prev == "please";
    request |= opens && CueLexicon::Get().IsRequestVerb(r.tokens[i]) && r.tokens[i] != "need";
  }
  return request && (!r.refs.novel_objects.empty() || OtherObjectNamed(r, ctx) >= 0);
}

// "either, the dog doesnt care", "just grab one, theyre all new": a first
// clause that is only a don't-care ("either", "whichever one", "just grab one")
// answers the question; what follows it says why.
bool OpensWithDontCare(const Reading& r) {
  const CueLexicon& cues = CueLexicon::Get();
  bool any = false;
  size_t i = 0;
  for (; i < r.tokens.size() && !IsPunct(r.tokens[i]); ++i) {
    const std::string& t = r.tokens[i];
    if (r.tags.per_token[i] == Cue::kAny) {
      any = true;
      continue;
    }
    if (cues.IsGlue(t) || cues.IsFiller(t) || cues.IsIntensifier(t) || cues.IsOneWord(t) ||
        cues.IsFetchVerb(t) || t == "me" || t == "just") {
      continue;
    }
    return false;
  }
  const bool fetch_one = r.refs.fetch_one && r.tags.LastYesNo() == Cue::kNone;
  return (any || fetch_one) && i < r.tokens.size() && i + 1 < r.tokens.size();
}

// A question back, or a criterion the robot cannot check ("whichever is
// full"): the confidence of an unclear reading; 0 when the reply is neither.
float UnclearBeforeAnswer(const Reading& r, const AnswerContext& ctx, bool unique, bool novel,
                          bool relation) {
  if (IsCounterQuestion(r.tokens) || AsksAboutTheObject(r.tokens) ||
      (AsksWithAuxiliary(r.tokens) && (!unique || AsksAboutAPronoun(r.tokens)))) {
    return 0.5f;
  }
  // Asking back names nothing to fetch: unclear unless it settles a candidate
  // ("what about the blue one") or describes a new object ("how about the mug").
  // Answering "should I continue?" about one object, naming it settles nothing:
  // "who used it last", "which tap" still ask back.
  if (OpensWithQuestionWord(r.tokens) && (!unique || ctx.expected == AnswerKind::kYesNo) &&
      !novel && !relation && r.tags.LastYesNo() == Cue::kNone) {
    return 0.4f;
  }
  // "whichever is full": a property the references do not settle; a position
  // or size that ties ("whichever's closest" of two as close) leaves any.
  if (ctx.expected == AnswerKind::kChoice && !unique && r.refs.positional.empty() &&
      DontCareCriterion(r.tokens, r.tags) == Criterion::kProperty) {
    return 0.4f;
  }
  return 0;
}

}  // namespace

bool IsBareHedge(const std::vector<std::string>& tokens, AnswerKind expected) {
  if (expected != AnswerKind::kYesNo) return false;
  const CueLexicon& cues = CueLexicon::Get();
  bool leaning = false;
  for (const std::string& t : tokens) {
    if (IsPunct(t) || cues.IsGlue(t)) continue;
    if (!cues.IsHedge(t)) return false;
    leaning = true;
  }
  return leaning;
}

bool IsBareIntensifier(const std::vector<std::string>& tokens, AnswerKind expected) {
  if (expected != AnswerKind::kYesNo || tokens.empty() || tokens.back() == "?") return false;
  const CueLexicon& cues = CueLexicon::Get();
  bool emphatic = false;
  for (const std::string& t : tokens) {
    if (IsPunct(t) || cues.IsGlue(t)) continue;
    if (!cues.IsIntensifier(t)) return false;
    emphatic = true;
  }
  return emphatic;
}

bool IsBareThanks(const std::vector<std::string>& tokens, AnswerKind expected) {
  if (expected != AnswerKind::kYesNo && expected != AnswerKind::kUnspecified) return false;
  if (tokens.empty() || tokens.back() == "?") return false;
  const CueLexicon& cues = CueLexicon::Get();
  bool thanked = false;
  for (const std::string& t : tokens) {
    if (IsPunct(t) || cues.IsGlue(t) || cues.IsIntensifier(t)) continue;
    if (!cues.IsThanks(t)) return false;
    thanked = true;
  }
  return thanked;
}

Interpretation Decide(const Reading& r, const AnswerContext& ctx) {
  const float base = std::max(0.3f, 0.95f - 0.1f * r.corrections);
  const std::vector<int>& s = r.resolution.remaining;
  const bool unique = r.resolution.applied && s.size() == 1;
  const bool novel = !r.refs.novel_objects.empty() || NovelAttribute(r.refs, ctx, unique) ||
                     LandmarkUnmatched(r, ctx, PicksByCaption(r, ctx, unique));
  const bool relation = !r.refs.landmarks.empty() && !r.resolution.landmark_in_scene &&
                        !PicksByCaption(r, ctx, unique);
  if (r.tags.Has(Cue::kAbort) && !AsksForAnother(r, ctx)) return Make(Act::kAbort, base);
  if (const float c = UnclearBeforeAnswer(r, ctx, unique, novel, relation); c > 0) {
    return Make(Act::kUnclear, c);
  }
  if (ctx.expected == AnswerKind::kChoice && !unique && OpensWithDontCare(r) &&
      !RejectsAll(r.tokens, r.tags)) {
    return Make(Act::kAny, base);
  }
  // "its the only wallet in the house so yes": a yes about the offered object
  // whose only unsettled words are where it is describes nothing new.
  const bool yes_about_offer = ctx.expected == AnswerKind::kYesNo &&
                               YesNo(r.tokens, r.tags) == Cue::kYes &&
                               r.refs.novel_objects.empty() && !NovelAttribute(r.refs, ctx, unique);
  if (ctx.expected == AnswerKind::kChoice && !unique && AnyWithCondition(r, ctx)) {
    return Make(Act::kAny, base * 0.9f);
  }
  if (PointsAtNoOption(r, ctx, unique) && (novel || relation || r.refs.clause)) {
    return Make(Act::kUnclear, 0.4f);
  }
  // A clause that only negates a reference ("the one that isn't red") picks by exclusion.
  if (!yes_about_offer && (novel || relation || (r.refs.clause && !unique && !r.refs.AnyNegated()))) {
    return Rephrase(r, ctx, base * 0.9f, unique && !novel ? s[0] : -1);
  }
  if (r.tags.Has(Cue::kAny) && !unique && !RejectsAll(r.tokens, r.tags)) {
    // "ok whatever, that's fine", "whatever, bring it" answering "should I
    // continue?": the don't-care goes with a yes to the one offered object.
    // A don't-care answers "which one?"; to "should I continue?" about one
    // object ("colour doesn't matter", "whatever") it accepts that one.
    if (ctx.expected == AnswerKind::kYesNo && YesNo(r.tokens, r.tags) != Cue::kNo) {
      return Make(Act::kAffirm, base);
    }
    return Make(Act::kAny, base);
  }
  // "just grab one" answering "which one?": any of them.
  if (r.refs.fetch_one && !r.resolution.applied && ctx.expected == AnswerKind::kChoice &&
      r.tags.LastYesNo() == Cue::kNone) {
    return Make(Act::kAny, base * 0.8f);
  }
  // Answering "what should I do?", naming an object or attribute describes what to ground next.
  if (ctx.expected == AnswerKind::kDescription && (r.resolution.applied || r.refs.Any()) &&
      !r.refs.AnyNegated()) {
    return Rephrase(r, ctx, base * 0.9f, unique ? s[0] : -1);
  }
  if (ctx.expected == AnswerKind::kYesNo && r.tags.LastYesNo() != Cue::kYes &&
      InsistsOnArgument(r.refs, ctx)) {
    return Make(Act::kDeny, base * 0.8f);
  }
  const int other = OtherCandidate(r, ctx);
  if (other >= 0) return Make(Act::kSelect, base * 0.8f, other);
  if (r.refs.negated_clause && !unique) return Make(Act::kDeny, base * 0.9f);
  const int named = r.refs.AnyNegated() ? -1 : OtherObjectNamed(r, ctx);
  if (named >= 0) return Rephrase(r, ctx, base * 0.9f, named);
  // "wait sorry, i actually meant the paint can up on the top shelf": a
  // correction restating the request as a noun phrase (an object or a landmark,
  // not just "the red one") that fits one offered candidate.
  if (ctx.expected == AnswerKind::kChoice && unique && Corrects(r) && !r.refs.AnyNegated() &&
      (NamesMoreThanTheArgument(r, ctx) || RestatesTheRequest(r.tokens))) {
    return Rephrase(r, ctx, base * 0.9f, s[0]);
  }
  Interpretation by_reference = DecideByReference(r, ctx, base);
  if (by_reference.act != Act::kUnspecified) return by_reference;
  return DecideByCues(r, ctx, base);
}

}  // namespace dialogue
