// Cross-validation folds for ttr-eval: which fold each item tests in (by item
// index, or by scene so that the captions of one scene never straddle a train
// and a test fold), and which items of an extra training file may join a fold's
// training set without leaking its test items. Pure functions; thread-safe.
#ifndef TTR_TOOLS_EVAL_FOLDS_H_
#define TTR_TOOLS_EVAL_FOLDS_H_

#include <string>
#include <vector>

namespace eval {

// The fold of each item, in 0..k-1. By index: item i is in fold i % k. By scene
// (`by_scene`): an item with scene s >= 0 is in fold (index of s among the sorted
// distinct scenes) % k; an item without one (scene < 0) falls back to i % k.
// REQUIRES: k >= 1.
std::vector<int> AssignFolds(const std::vector<int>& scenes, int k, bool by_scene);

using Tokens = std::vector<std::string>;

struct ExtraSelection {
  std::vector<size_t> keep;  // Indices into `extra` to add to the training set.
  int in_test = 0;           // Left out: the token sequence is a test item's.
  int in_train = 0;          // Left out: already in the training set (no double weight).
};

// The items of `extra` that may train a fold whose test items are `test` and
// whose training items (from the data itself) are `train`: every one whose token
// sequence (exact, case-sensitive) is in neither.
ExtraSelection SelectExtra(const std::vector<Tokens>& extra, const std::vector<Tokens>& test,
                           const std::vector<Tokens>& train);

}  // namespace eval

#endif  // TTR_TOOLS_EVAL_FOLDS_H_
