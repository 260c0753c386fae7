#include "services/dialogue/question.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "services/dialogue/geometry.h"
#include "services/dialogue/option_labels.h"
#include "lexicon/tokenizer.h"
#include "services/dialogue/text.h"

namespace dialogue {
namespace {

using common::Attribute;
using common::AttributeKind;

// splitmix64: spreads consecutive seeds over the phrasings.
uint64_t Mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

int Phrasing(uint64_t seed, int attempt, int n) {
  return static_cast<int>((Mix(seed) % static_cast<uint64_t>(n) +
                           static_cast<uint64_t>(std::max(attempt, 0))) %
                          static_cast<uint64_t>(n));
}

std::string WithArticle(const std::string& phrase) {
  // A plural-only noun is counted by its count word: "a pair of gray pants".
  const size_t last = phrase.rfind(' ');
  const std::string count = CountWordOf(last == std::string::npos ? phrase : phrase.substr(last + 1));
  if (!count.empty()) return IndefiniteArticle(count) + " " + count + " of " + phrase;
  return IndefiniteArticle(phrase) + " " + phrase;
}

// The words of the argument that modify its head when the annotation found no
// attribute of a known kind ("canvas" in "the canvas awning", "steak" in "the
// steak knife"): what an ANF or AM question says the robot is unsure of.
std::string ModifierWords(const common::AnnotatedPhrase& argument, const std::string& head) {
  std::vector<std::string> words;
  bool kept_previous = false;
  for (const std::string& t : Tokenize(argument.text)) {
    // A possessive stays on the word it belongs to ("grandma" "'s"; a clitic typed
    // apart, "grandma 's", tokenizes as "s").
    const bool possessive = (t == "'s" || t == "s") && kept_previous;
    kept_previous = possessive ||
                    !(IsFunctionWord(t) || IsSpatialPreposition(t) || t == "to" ||
                      t == "for" || t == head || Singular(t) == Singular(head));
    if (kept_previous) words.push_back(possessive ? "'s" : t);
  }
  return lexicon::JoinTokens(words);  // "grandma's", not "grandma 's".
}

std::string NounPhrase(const std::vector<Attribute>& attributes, const std::string& head) {
  std::string attrs = JoinAttributes(attributes);
  return attrs.empty() ? head : attrs + " " + head;
}

// "a, b and c".
std::string JoinList(const std::vector<std::string>& items, const std::string& last_sep) {
  if (items.empty()) return "";
  if (items.size() == 1) return items[0];
  std::vector<std::string> head(items.begin(), items.end() - 1);
  return absl::StrCat(absl::StrJoin(head, ", "), " ", last_sep, " ", items.back());
}

std::string HeadOf(const Candidate& c, const common::AnnotatedPhrase& argument) {
  if (!c.object_head.empty()) return c.object_head;
  if (!argument.object_head.empty()) return argument.object_head;
  return "object";
}

bool HasAttribute(const std::vector<Attribute>& attrs, const std::string& text) {
  for (const Attribute& a : attrs) {
    if (a.text == text) return true;
  }
  return false;
}

bool MatchesAny(const Attribute& wanted, const std::vector<Attribute>& seen) {
  for (const Attribute& s : seen) {
    if (AttributeMatches(wanted.text, s.text)) return true;
  }
  return false;
}

// True when a captioner unsure of the object's name captioned one of the candidate's
// boxes (to the pixel) twice, naming two different kinds of object ("a white cow" and
// "a white horse" on one box): the question then says it only looks like one. One
// region per box, or names of one kind (synonyms, a hypernym: "car" / "vehicle", as
// people's region descriptions of one object often are), say nothing of the sort.
// One pass over the scene with a set of the boxes, and at most kMaxSameBoxReads
// captions read, so scenes of 10,000 regions cost little.
bool NameIsUncertain(const Candidate& c, const std::vector<Region>& scene) {
  constexpr int kMaxSameBoxReads = 64;
  using BoxKey = std::array<long, 4>;
  auto key = [](const Box& b) {
    return BoxKey{std::lround(b.x), std::lround(b.y), std::lround(b.w), std::lround(b.h)};
  };
  std::map<BoxKey, std::vector<std::string>> heads;  // The candidate's boxes -> names on them.
  for (int m : c.region_indices) {
    if (m >= 0 && m < static_cast<int>(scene.size())) heads[key(scene[m].box)];
  }
  if (heads.empty()) return false;
  int reads = 0;
  for (const Region& r : scene) {
    auto it = heads.find(key(r.box));
    if (it == heads.end()) continue;
    const std::string head = Singular(ReadCaption(r.caption)->description.object_head);
    if (head.empty()) continue;
    for (const std::string& other : it->second) {
      if (!SameObject(head, other)) return true;
    }
    it->second.push_back(head);
    if (++reads >= kMaxSameBoxReads) break;
  }
  return false;
}

int FocusCandidate(const std::vector<Candidate>& candidates) {
  for (size_t i = 0; i < candidates.size(); ++i) {
    if (candidates[i].matches_argument) return static_cast<int>(i);
  }
  return 0;
}

absl::Status ValidateInput(const AskInput& input, const AskOptions& options) {
  if (input.state == State::kUnspecified) {
    return absl::InvalidArgumentError("state: must be one of NQ AA IMA AM ANF AOA NF");
  }
  if (static_cast<int>(input.candidates.size()) > options.max_candidates) {
    return absl::InvalidArgumentError(absl::StrCat("candidates: ", input.candidates.size(),
                                                   " exceeds the limit of ",
                                                   options.max_candidates));
  }
  for (size_t i = 0; i < input.candidates.size(); ++i) {
    const Box& b = input.candidates[i].box;
    if (!std::isfinite(b.x) || !std::isfinite(b.y) || !std::isfinite(b.w) ||
        !std::isfinite(b.h) || b.w <= 0 || b.h <= 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("candidates[", i, "].box: must be finite with w > 0 and h > 0"));
    }
  }
  size_t needed = 0;
  if (input.state == State::kAA || input.state == State::kAOA) needed = 2;
  if (input.state == State::kIMA || input.state == State::kAM || input.state == State::kANF) {
    needed = 1;
  }
  if (input.candidates.size() < needed) {
    return absl::InvalidArgumentError(absl::StrCat("candidates: state ", StateName(input.state),
                                                   " needs at least ", needed, ", got ",
                                                   input.candidates.size()));
  }
  return absl::OkStatus();
}

// ---- per-state renderers ----

// "and 2 others" / "and one other"; "or one of the 2 others" / "or one other".
std::string Summary(size_t more, bool question_form) {
  if (more == 1) return "one other";
  return question_form ? absl::StrCat("one of the ", more, " others")
                       : absl::StrCat(more, " others");
}

// The option a "Do you mean ..." question names by its landmark: the first
// with one, or -1.
int LandmarkOption(const OptionNames& names, size_t listed) {
  for (size_t k = 0; k < names.landmark_labels.size() && k < listed; ++k) {
    if (!names.landmark_labels[k].empty()) return static_cast<int>(k);
  }
  return -1;
}

Question RenderAA(const AskInput& in, const AskOptions& options) {
  std::vector<int> set = QuestionCandidates(in.argument, in.candidates);
  const std::string head = in.argument.object_head.empty() ? "object" : in.argument.object_head;
  OptionNames names = NameOptions(in.candidates, set, in.scene_regions, head, options.relations);
  Question q;
  q.state = State::kAA;
  q.expected_answer = AnswerKind::kChoice;
  q.phrasing = Phrasing(in.seed, in.attempt, NumPhrasings(State::kAA));
  const size_t listed_n = std::min(set.size(), static_cast<size_t>(std::max(options.max_listed, 1)));
  const int by_landmark = q.phrasing == 2 ? LandmarkOption(names, listed_n) : -1;
  std::vector<std::string> listed, listed_the;
  for (size_t k = 0; k < set.size(); ++k) {
    std::string label = DropRepeatedWords(static_cast<int>(k) == by_landmark
                                              ? names.landmark_labels[k]
                                              : names.labels[k]);
    q.options.push_back({set[k], label});
    if (k < listed_n) {
      listed.push_back(WithArticle(label));
      listed_the.push_back("the " + label);
    }
  }
  if (set.size() > listed_n) {
    listed.push_back(Summary(set.size() - listed_n, /*question_form=*/false));
    listed_the.push_back(Summary(set.size() - listed_n, /*question_form=*/true));
  }
  switch (q.phrasing) {
    case 0:
      q.text = absl::StrCat("I see ", JoinList(listed, "and"), ". Which one did you mean?");
      break;
    case 1:
      q.text = absl::StrCat("There's ", JoinList(listed, "and"), " here. Which one do you want?");
      break;
    default:
      q.text = absl::StrCat("Do you mean ", JoinList(listed_the, "or"), "?");
      break;
  }
  q.text = DropRepeatedWords(q.text);
  return q;
}

Question RenderAOA(const AskInput& in, const AskOptions& options) {
  std::vector<int> set = QuestionCandidates(in.argument, in.candidates);
  std::vector<Attribute> shared = ShownAttributes(in.candidates[set[0]].attributes);
  std::map<std::string, int> head_count;
  for (int i : set) {
    std::vector<Attribute> keep;
    for (const Attribute& a : shared) {
      if (HasAttribute(in.candidates[i].attributes, a.text)) keep.push_back(a);
    }
    shared = keep;
    ++head_count[HeadOf(in.candidates[i], in.argument)];
  }
  std::string head = HeadOf(in.candidates[set[0]], in.argument);
  for (const auto& [h, n] : head_count) {
    if (n > head_count[head]) head = h;
  }
  std::string noun = NounPhrase(shared, Plural(head));
  // Options left to right, named by position.
  std::vector<int> order = set;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return in.candidates[a].box.center_x() < in.candidates[b].box.center_x();
  });
  std::vector<Box> boxes;
  for (int i : order) boxes.push_back(in.candidates[i].box);
  std::vector<std::string> pos = PositionPhrases(boxes);
  Question q;
  q.state = State::kAOA;
  q.expected_answer = AnswerKind::kChoice;
  q.phrasing = Phrasing(in.seed, in.attempt, NumPhrasings(State::kAOA));
  // Phrasing 2 may place one look-alike by a landmark only it has ("one next to the laptop").
  int by_landmark = -1;
  std::string landmark;
  if (q.phrasing == 2 && order.size() <= 3 && !in.scene_regions.empty()) {
    const std::vector<std::vector<Landmark>> landmarks =
        SetLandmarks(in.candidates, order, in.scene_regions, options.relations);
    for (size_t k = 0; k < order.size() && by_landmark < 0; ++k) {
      landmark = UniqueLandmarkPhrase(landmarks, k);
      if (!landmark.empty()) by_landmark = static_cast<int>(k);
    }
  }
  std::vector<std::string> ones;
  for (size_t k = 0; k < order.size(); ++k) {
    const std::string where = static_cast<int>(k) == by_landmark ? landmark : pos[k];
    q.options.push_back({order[k], "the one " + where});
    ones.push_back("one " + where);
  }
  std::string n = std::to_string(set.size());
  switch (q.phrasing) {
    case 0:
      q.text = absl::StrCat("I see ", n, " ", noun, ". Which one did you mean?");
      break;
    case 1:
      q.text = absl::StrCat("There are ", n, " ", noun, " here. Which one do you want?");
      break;
    default:
      if (set.size() <= 3) {
        q.text = absl::StrCat("I can see ", n, " ", noun, ", ", JoinList(ones, "and"),
                              ". Which one should it be?");
      } else {
        q.text = absl::StrCat("I found ", n, " ", noun, " that look alike. Which one should it be?");
      }
      break;
  }
  return q;
}

Question SingleCandidateQuestion(const AskInput& in, State state) {
  int focus = FocusCandidate(in.candidates);
  Candidate c = in.candidates[focus];
  c.attributes = ShownAttributes(c.attributes);
  std::string head = HeadOf(c, in.argument);
  Question q;
  q.state = state;
  q.expected_answer = AnswerKind::kYesNo;
  q.options.push_back({focus, NounPhrase(c.attributes, head)});
  q.phrasing = Phrasing(in.seed, in.attempt, NumPhrasings(state));
  const std::string looks = NameIsUncertain(c, in.scene_regions) ? "something that looks like " : "";
  const std::string full = looks + WithArticle(NounPhrase(c.attributes, head));
  std::string arg_attr = JoinAttributes(in.argument.attributes);
  if (arg_attr.empty()) arg_attr = ModifierWords(in.argument, head);
  if (state == State::kIMA) {
    const char* kText[] = {"I see %s. Should I continue?", "There is %s here. Is that the one?",
                           "I found %s. Shall I go ahead with it?"};
    std::string t = kText[q.phrasing];
    q.text = t.replace(t.find("%s"), 2, full);
  } else if (state == State::kAM) {
    // The candidate's attributes of the kinds the argument named, and that differ.
    std::vector<Attribute> differing, rest;
    for (const Attribute& a : c.attributes) {
      bool same_kind = false;
      for (const Attribute& w : in.argument.attributes) {
        if (w.kind == a.kind && a.kind != AttributeKind::kUnspecified) same_kind = true;
      }
      (same_kind && !MatchesAny(a, in.argument.attributes) ? differing : rest).push_back(a);
    }
    if (differing.empty()) std::swap(differing, rest);
    std::string seen = JoinAttributes(differing);
    std::string noun = NounPhrase(rest, head);
    switch (q.phrasing) {
      case 0:
        q.text = absl::StrCat("I see ", WithArticle(noun), ", but it's ", seen,
                              ". Should I continue?");
        break;
      case 1:
        q.text = absl::StrCat("The only ", noun, " I can see is ", seen, ". Is that OK?");
        break;
      default:
        q.text = absl::StrCat("I found ", WithArticle(noun), ", but it's ", seen,
                              arg_attr.empty() ? "" : ", not " + arg_attr,
                              ". Should I go ahead?");
        break;
    }
  } else {  // ANF
    switch (q.phrasing) {
      case 0:
        q.text = absl::StrCat("I see ", full, ", but I'm not sure if it's ", arg_attr,
                              ". Should I continue?");
        break;
      case 1:
        q.text = absl::StrCat("There is ", full, " here, but I can't tell if it's ", arg_attr,
                              ". Is that the one?");
        break;
      default:
        q.text = absl::StrCat("I found ", full, "; I can't see whether it's ", arg_attr,
                              ". Should I go ahead?");
        break;
    }
  }
  return q;
}

Question RenderNF(const AskInput& in) {
  const ArgumentNoun arg = NounOfArgument(in.argument);
  const std::string any = arg.possessive ? "your " + arg.noun : "any " + arg.noun;
  Question q;
  q.state = State::kNF;
  q.expected_answer = AnswerKind::kDescription;
  q.phrasing = Phrasing(in.seed, in.attempt, NumPhrasings(State::kNF));
  switch (q.phrasing) {
    case 0: q.text = absl::StrCat("I can't find ", any, ". What should I do?"); break;
    case 1:
      q.text = absl::StrCat("I don't see ", any, " here. What would you like me to do?");
      break;
    default:
      if (arg.possessive) {
        q.text = absl::StrCat("I can't see your ", arg.noun, " anywhere. What should I do instead?");
      } else {
        q.text = absl::StrCat(arg.plural ? "There are no " : "There is no ", arg.noun,
                              " that I can see. What should I do instead?");
      }
      break;
  }
  q.text = DropRepeatedWords(q.text);
  return q;
}

bool TaskTextHas(const std::string& task_text, const std::string& word) {
  for (const std::string& t : Tokenize(task_text)) {
    if (t == word) return true;
  }
  return false;
}

std::string Acknowledgement(const AskInput& in) {
  common::AnnotatedPhrase argument = in.argument;
  if (argument.object_head.empty() && !in.candidates.empty()) {
    argument.object_head = HeadOf(in.candidates[0], in.argument);
  }
  const ArgumentNoun arg = NounOfArgument(argument);
  const std::string the = (arg.possessive ? "your " : "the ") + arg.noun;
  std::string verb;
  switch (in.task) {
    case TaskType::kBringing: verb = "bring " + the; break;
    case TaskType::kTaking: verb = "take " + the; break;
    case TaskType::kPlacing: verb = "place " + the; break;
    case TaskType::kSearching: verb = "find " + the; break;
    case TaskType::kCheckState: verb = "check " + the; break;
    case TaskType::kMotion: verb = "go to " + the; break;
    case TaskType::kChangeState: {
      std::string particle;
      for (const char* p : {"on", "off"}) {
        if (TaskTextHas(in.task_text, p)) particle = p;
      }
      if (TaskTextHas(in.task_text, "open")) {
        verb = "open " + the;
      } else if (TaskTextHas(in.task_text, "close")) {
        verb = "close " + the;
      } else {
        verb = particle.empty() ? "switch " + the : "switch " + particle + " " + the;
      }
      break;
    }
    case TaskType::kUnspecified: verb = "go ahead with " + the; break;
  }
  switch (Phrasing(in.seed, in.attempt, NumPhrasings(State::kNQ))) {
    case 0: return absl::StrCat("OK, I'll ", verb, ".");
    case 1: return absl::StrCat("Sure, I'll ", verb, " now.");
    default: return absl::StrCat("Got it. I'll ", verb, ".");
  }
}

}  // namespace

int NumPhrasings(State state) { return state == State::kUnspecified ? 0 : 3; }

Candidate CompleteCandidate(Candidate candidate) {
  if (candidate.object_head.empty() || candidate.attributes.empty()) {
    const std::shared_ptr<const CaptionReading> r = ReadCaption(candidate.caption);
    if (candidate.object_head.empty()) candidate.object_head = r->description.object_head;
    if (candidate.attributes.empty()) candidate.attributes = r->description.attributes;
  }
  for (Attribute& a : candidate.attributes) {
    if (a.kind == AttributeKind::kUnspecified) a.kind = AttributeKindOf(a.text);
  }
  return candidate;
}

common::AnnotatedPhrase CompleteArgument(common::AnnotatedPhrase argument) {
  if (argument.object_head.empty() || argument.attributes.empty()) {
    Description d = ReadDescription(argument.text);
    if (argument.object_head.empty()) argument.object_head = d.object_head;
    if (argument.attributes.empty()) argument.attributes = d.attributes;
    if (argument.landmark.empty()) argument.landmark = d.landmark;
  }
  for (Attribute& a : argument.attributes) {
    if (a.kind == AttributeKind::kUnspecified) a.kind = AttributeKindOf(a.text);
  }
  return argument;
}

std::vector<int> QuestionCandidates(const common::AnnotatedPhrase& argument,
                                    const std::vector<Candidate>& candidates) {
  std::vector<int> set;
  for (size_t i = 0; i < candidates.size(); ++i) {
    if (candidates[i].matches_argument) set.push_back(static_cast<int>(i));
  }
  if (set.size() < 2) {
    set.resize(candidates.size());
    std::iota(set.begin(), set.end(), 0);
  }
  if (!argument.attributes.empty()) {
    std::vector<int> matching;
    for (int i : set) {
      bool all = true;
      for (const Attribute& w : argument.attributes) {
        if (!MatchesAny(w, candidates[i].attributes)) all = false;
      }
      if (all) matching.push_back(i);
    }
    if (matching.size() >= 2) set = matching;
  }
  return set;
}

absl::StatusOr<AskResult> Ask(const AskInput& raw, const AskOptions& options) {
  absl::Status status = ValidateInput(raw, options);
  if (!status.ok()) return status;
  AskInput in = raw;
  in.argument = CompleteArgument(in.argument);
  for (Candidate& c : in.candidates) c = CompleteCandidate(std::move(c));
  AskResult result;
  switch (in.state) {
    case State::kNQ: result.acknowledgement = Acknowledgement(in); break;
    case State::kAA: result.question = RenderAA(in, options); break;
    case State::kAOA: result.question = RenderAOA(in, options); break;
    case State::kIMA:
    case State::kAM:
    case State::kANF: result.question = SingleCandidateQuestion(in, in.state); break;
    case State::kNF: result.question = RenderNF(in); break;
    case State::kUnspecified: break;
  }
  return result;
}

}  // namespace dialogue
