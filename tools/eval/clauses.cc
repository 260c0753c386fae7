#include "tools/eval/clauses.h"

#include <algorithm>
#include <set>
#include <tuple>

namespace eval {
namespace {

// Imperative verbs that open a new task after "and" or ",": the task verbs of
// the corpora and the kitchen verbs of issue 12. Part of the metric's definition.
const std::set<std::string>& ClauseVerbs() {
  static const auto* verbs = new std::set<std::string>{
      "bring", "take", "grab", "get", "fetch", "carry", "deliver", "hand", "give", "pass",
      "pick", "lift", "retrieve", "put", "place", "set", "lay", "drop", "store", "leave",
      "hang", "stack", "throw", "rest", "go", "move", "walk", "run", "come", "head", "navigate",
      "return", "approach", "reach", "step", "find", "search", "look", "locate", "seek",
      "detect", "spot", "identify", "check", "verify", "ensure", "make", "tell", "see", "turn",
      "switch", "open", "close", "shut", "power", "flip", "empty", "fill", "hold", "keep",
      "cut", "chop", "slice", "peel", "whisk", "stir", "mix", "pour", "wash", "rinse", "wipe",
      "clean", "heat", "boil", "fry", "bake", "cook", "serve", "use", "dry"};
  return *verbs;
}

bool Outside(const std::vector<std::string>& tags, size_t i) { return i < tags.size() && tags[i] == "O"; }

// Length of the boundary marker starting at token i (0 = none): optional ","
// then optional "and", then "then" / "after that" / "after this" / "afterwards";
// or "and"/"," right before a clause verb (the verb itself starts the clause).
int BoundaryAt(const std::vector<std::string>& t, const std::vector<std::string>& tags, size_t i) {
  size_t j = i;
  auto word = [&](size_t k) -> const std::string& {
    static const std::string kNone;
    return k < t.size() && Outside(tags, k) ? t[k] : kNone;
  };
  if (word(j) == ",") ++j;
  if (word(j) == "and") ++j;
  if (word(j) == "then" || word(j) == "afterwards") return static_cast<int>(j + 1 - i);
  if (word(j) == "after" && (word(j + 1) == "that" || word(j + 1) == "this")) {
    return static_cast<int>(j + 2 - i);
  }
  if (j > i && ClauseVerbs().count(word(j)) > 0) return static_cast<int>(j - i);
  return 0;
}

}  // namespace

std::vector<TokenRange> SplitClauses(const std::vector<std::string>& tokens,
                                     const std::vector<std::string>& gold_tags) {
  std::vector<TokenRange> out;
  const int n = static_cast<int>(tokens.size());
  int start = 0;
  for (int i = 0; i < n;) {
    const int marker = i > start ? BoundaryAt(tokens, gold_tags, i) : 0;
    if (marker == 0) {
      ++i;
      continue;
    }
    out.push_back({start, i});
    i += marker;
    start = i;
  }
  if (start < n) out.push_back({start, n});
  return out;
}

ClauseScore ScoreClauses(const std::vector<TokenRange>& clauses, const std::vector<ArgSpan>& gold,
                         const std::vector<ArgSpan>& predicted) {
  // Clause index of a span: the last clause beginning at or before its first token.
  auto clause_of = [&clauses](const ArgSpan& s) {
    int c = 0;
    for (size_t k = 0; k < clauses.size(); ++k) {
      if (clauses[k].begin <= s.begin) c = static_cast<int>(k);
    }
    return c;
  };
  // A span on a boundary word belongs to the clause after it.
  auto clause_of_span = [&](const ArgSpan& s) {
    int c = clause_of(s);
    if (s.begin >= clauses[c].end && c + 1 < static_cast<int>(clauses.size())) ++c;
    return c;
  };
  ClauseScore score;
  if (clauses.empty()) return score;
  std::vector<std::vector<ArgSpan>> g(clauses.size()), p(clauses.size());
  for (const ArgSpan& s : gold) g[clause_of_span(s)].push_back(s);
  for (const ArgSpan& s : predicted) p[clause_of_span(s)].push_back(s);
  auto sorted = [](std::vector<ArgSpan> v) {
    std::sort(v.begin(), v.end(), [](const ArgSpan& a, const ArgSpan& b) {
      return std::tie(a.begin, a.end, a.role) < std::tie(b.begin, b.end, b.role);
    });
    return v;
  };
  for (size_t k = 0; k < clauses.size(); ++k) {
    const bool right = sorted(g[k]) == sorted(p[k]);
    ++score.clauses;
    score.correct += right;
    if (!g[k].empty()) {
      ++score.clauses_with_args;
      score.correct_with_args += right;
    }
  }
  return score;
}

}  // namespace eval
