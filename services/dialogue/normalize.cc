#include "services/dialogue/normalize.h"

#include <cctype>
#include <cstdlib>
#include <map>
#include <set>

#include "services/dialogue/cues.h"
#include "services/dialogue/text.h"

namespace dialogue {
namespace {

struct BaseTargets {
  std::vector<Target> list;
  std::set<std::string> words;
};

// The fixed targets: cue words and typo_targets.txt (rank 1), known words and
// fillers (rank 2). Built once.
const BaseTargets& GetBaseTargets() {
  static const BaseTargets* base = [] {
    const CueLexicon& cues = CueLexicon::Get();
    std::map<std::string, int> rank;
    auto add = [&](const std::string& w, int r) {
      auto it = rank.find(w);
      if (it == rank.end() || it->second > r) rank[w] = r;
    };
    for (const CuePhrase& p : cues.phrases()) {
      for (const std::string& w : p.words) {
        if (w.size() >= 2 && std::isalpha(static_cast<unsigned char>(w[0]))) add(w, 1);
      }
    }
    for (const std::string& w : cues.typo_targets()) add(w, 1);
    for (const std::string& w : cues.RelationWords()) {
      if (w.size() >= 3) add(w, 1);
    }
    for (const std::string& w : cues.known_words()) add(w, 2);
    for (const std::string& w : cues.fillers()) {
      if (w.size() >= 3) add(w, 2);
    }
    auto* b = new BaseTargets();
    for (const auto& [w, r] : rank) b->list.push_back({w, r});
    return b;
  }();
  return *base;
}

bool KnownBase(const std::string& w) {
  const CueLexicon& cues = CueLexicon::Get();
  static const std::set<std::string>* words = [] {
    auto* s = new std::set<std::string>();
    for (const Target& t : GetBaseTargets().list) s->insert(t.first);
    return s;
  }();
  return words->count(w) || cues.IsKnownWord(w) || cues.IsFiller(w) || cues.IsIntensifier(w);
}

// Ranking key of a short-word slip; -1 when `cand` cannot be its correction.
int ShortSlipKey(const std::string& t, const std::string& cand, int rank) {
  if (CueLexicon::Get().IsShortWord(t)) return -1;
  // A three-letter word with a vowel may only have lost one letter ("blu" -> "blue").
  if (t.find_first_of("aeiou") != std::string::npos && (t.size() != 3 || cand.size() != 4)) {
    return -1;
  }
  const int len_diff = static_cast<int>(cand.size()) - static_cast<int>(t.size());
  if (rank > 1 || cand[0] != t[0] || len_diff <= 0 || len_diff > 2) return -1;
  size_t k = 0;
  for (char ch : cand) k += k < t.size() && ch == t[k];
  if (k != t.size()) return -1;
  return rank * 100 + len_diff * 10;  // Scene words first for short slips.
}

int EditKey(const std::string& t, const std::string& cand, int rank) {
  // People rarely mistype the first letter: "weather" is not "leather". Only
  // this scene's own words may be reached that way.
  if (cand[0] != t[0] && rank > 0) return -1;
  const int allowed = AllowedEdits(t.size());
  if (std::abs(static_cast<int>(cand.size()) - static_cast<int>(t.size())) > allowed) return -1;
  const int d = EditDistance(t, cand);
  if (d > allowed) return -1;
  // On a tie a dropped letter ("nevr" -> "never") beats a changed one ("near").
  size_t k = 0;
  for (char ch : cand) k += k < t.size() && ch == t[k];
  return d * 100 + rank * 10 + (k == t.size() ? 0 : 2) + (cand[0] == t[0] ? 0 : 1);
}

// Splits "whiteone" into "white" + "one" when the head is a word in play.
bool SplitGluedOne(const std::string& t, const std::set<std::string>& scene,
                   std::vector<std::string>* out) {
  const CueLexicon& cues = CueLexicon::Get();
  for (const std::string one : {"ones", "one"}) {
    if (t.size() < one.size() + 3 || t.compare(t.size() - one.size(), one.size(), one) != 0) {
      continue;
    }
    const std::string head = t.substr(0, t.size() - one.size());
    Position p;
    if (scene.count(head) || AttributeKindOf(head) != common::AttributeKind::kUnspecified ||
        cues.PositionOf(head, &p) || cues.OrdinalOf(head) != -1 || head == "right") {
      out->push_back(head);
      out->push_back(one);
      return true;
    }
  }
  return false;
}

// An unknown word whose doubled letter, once single, is a known word: "noo" ->
// "no", "okk" -> "ok" (runs of three are CollapseRuns' job).
std::string UndoubleIfUnknown(const std::string& t, const std::set<std::string>& scene) {
  if (t.size() < 3 || scene.count(t) || KnownBase(t)) return t;
  for (size_t i = 1; i < t.size(); ++i) {
    if (t[i] != t[i - 1]) continue;
    std::string single = t.substr(0, i) + t.substr(i + 1);
    if (scene.count(single) || KnownBase(single)) return single;
  }
  return t;
}

}  // namespace

std::vector<std::string> RawTokens(const AnswerContext& ctx, const std::string& answer) {
  if (ctx.annotated.has_value() && !ctx.annotated->tokens.empty()) {
    std::vector<std::string> raw;
    for (const common::Token& t : ctx.annotated->tokens) raw.push_back(t.text);
    return raw;
  }
  return Tokenize(answer);
}

std::string CollapseRuns(const std::string& t) {
  std::string out;
  for (size_t i = 0; i < t.size(); ++i) {
    size_t j = i;
    while (j < t.size() && t[j] == t[i]) ++j;
    out.append(j - i >= 3 ? 1 : j - i, t[i]);
    i = j - 1;
  }
  return out;
}

std::string CorrectTypo(const std::string& t, const std::vector<Target>& scene) {
  std::string best;
  int best_key = 1 << 30;
  for (const std::vector<Target>* list : {&scene, &GetBaseTargets().list}) {
    for (const auto& [cand, rank] : *list) {
      const int key = t.size() <= 3 ? ShortSlipKey(t, cand, rank) : EditKey(t, cand, rank);
      if (key >= 0 && key < best_key) {
        best_key = key;
        best = cand;
      }
    }
  }
  return best;
}

NormalizedAnswer Normalize(const std::vector<std::string>& raw, const AnswerContext& ctx,
                           bool correct_typos) {
  std::vector<Target> targets;
  std::set<std::string> scene;
  auto add_scene = [&](const std::string& text) {
    for (const std::string& t : ReadCaption(text)->description.tokens) {
      if (t.size() >= 3 && !IsFunctionWord(t) && scene.insert(t).second) targets.push_back({t, 0});
    }
  };
  for (const Candidate& c : ctx.candidates) add_scene(c.caption);
  add_scene(ctx.argument.text);
  NormalizedAnswer out;
  for (const std::string& token : raw) {
    std::string t = CollapseRuns(token);
    if (SplitGluedOne(t, scene, &out.tokens)) continue;
    t = UndoubleIfUnknown(t, scene);
    const bool skip = t.empty() || IsPunct(t) || scene.count(t) || KnownBase(t) ||
                      KnownBase(Singular(t)) || scene.count(Singular(t)) ||
                      std::isdigit(static_cast<unsigned char>(t[0]));
    if (correct_typos && !skip) {
      std::string best = CorrectTypo(t, targets);
      // A common real word is no slip for another word outside the scene:
      // "ask my wife" is not "wine", "getting cold" not "could", "a bunch" not
      // "a bench" (toward a scene word it still may be: "cpu" -> "cup"; a rare
      // word may be a slip: "lave it" -> "leave").
      if (!best.empty() && t.size() >= 4 && !scene.count(best) &&
          (WordNetSenseCount(t) >= 4 || (WordNetNameable(t) == Nameable::kThing &&
                                         WordNetNameable(best) == Nameable::kThing))) {
        best.clear();
      }
      if (!best.empty()) {
        ++out.corrections;
        for (const std::string& piece : Tokenize(best)) out.tokens.push_back(piece);
        continue;
      }
    }
    out.tokens.push_back(t);
  }
  out.tokens = KeepSelfCorrection(std::move(out.tokens));
  return out;
}

std::vector<std::string> KeepSelfCorrection(std::vector<std::string> tokens) {
  const CueLexicon& cues = CueLexicon::Get();
  size_t keep_from = 0;
  for (size_t i = 0; i + 1 < tokens.size(); ++i) {
    const std::string& a = tokens[i];
    const std::string& b = tokens[i + 1];
    size_t marker = 0;
    if ((a == "no" && b == "wait") || (a == "wait" && b == "no") || (a == "i" && b == "mean") ||
        (a == "or" && b == "rather")) {
      marker = 2;
    }
    if (marker == 0) continue;
    // Something said before the marker that it takes back ("the white one").
    bool content = false;
    for (size_t k = keep_from; k < i; ++k) {
      const std::string& t = tokens[k];
      content |= !IsPunct(t) && !cues.IsFiller(t) && !cues.IsCueWord(t) && !cues.IsGlue(t) &&
                 !cues.IsDeterminer(t) && !cues.IsOneWord(t);
    }
    size_t after = i + marker;
    while (after < tokens.size() && IsPunct(tokens[after])) ++after;
    if (content && after < tokens.size()) keep_from = after;
  }
  if (keep_from == 0) return tokens;
  return std::vector<std::string>(tokens.begin() + keep_from, tokens.end());
}

}  // namespace dialogue
