// Clauses of a multi-clause instruction, for the per-clause argument accuracy
// of `ttr-eval instructions` (issue 12). Boundaries are read from the tokens and
// the gold tags, only at tokens outside every gold span (tag "O"):
//   1. "then", with a "," and/or "and" just before it (", then", "and then");
//   2. "after that", "after this", "afterwards", likewise;
//   3. "and" or "," directly followed by an imperative verb (kClauseVerbs) that
//      heads a new task ("take the knife and cut the crust").
// Boundary words belong to no clause. A clause is correct when the predicted
// argument spans that start in it equal its gold spans exactly (role, first and
// last token; both may be empty). Pure functions; thread-safe.
#ifndef TTR_TOOLS_EVAL_CLAUSES_H_
#define TTR_TOOLS_EVAL_CLAUSES_H_

#include <string>
#include <vector>

namespace eval {

struct TokenRange {
  int begin = 0, end = 0;  // [begin, end) token indices.
  bool operator==(const TokenRange& o) const { return begin == o.begin && end == o.end; }
};

// The clauses of `tokens` (lowercased by the caller) given the gold BIO `tags`
// (same length), in order; empty clauses are dropped. One clause when no boundary.
std::vector<TokenRange> SplitClauses(const std::vector<std::string>& tokens,
                                     const std::vector<std::string>& gold_tags);

struct ArgSpan {
  std::string role;
  int begin = 0, end = 0;  // [begin, end).
  bool operator==(const ArgSpan& o) const {
    return role == o.role && begin == o.begin && end == o.end;
  }
};

struct ClauseScore {
  int clauses = 0, correct = 0;                    // All clauses.
  int clauses_with_args = 0, correct_with_args = 0;  // Clauses with at least one gold span.
};

// Scores the clauses of one item: each clause gets the gold and predicted spans
// that start inside it (spans starting on a boundary word go to the clause after).
ClauseScore ScoreClauses(const std::vector<TokenRange>& clauses, const std::vector<ArgSpan>& gold,
                         const std::vector<ArgSpan>& predicted);

}  // namespace eval

#endif  // TTR_TOOLS_EVAL_CLAUSES_H_
