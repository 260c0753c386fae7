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
  int in_test_scene = 0;     // Left out: another caption of a test scene (scene overload).
};

// The items of `extra` that may train a fold whose test items are `test` and
// whose training items (from the data itself) are `train`: every one whose token
// sequence (exact, case-sensitive) is in neither.
ExtraSelection SelectExtra(const std::vector<Tokens>& extra, const std::vector<Tokens>& test,
                           const std::vector<Tokens>& train);
// The same for scene-split folds: also leaves out every extra item whose scene
// (`extra_scenes[i]` >= 0) is one of `test_scenes`, since another caption of a
// test scene describes the same objects again. Items without a scene (-1) are
// judged by their tokens only. REQUIRES: extra_scenes.size() == extra.size().
ExtraSelection SelectExtra(const std::vector<Tokens>& extra, const std::vector<int>& extra_scenes,
                           const std::vector<Tokens>& test, const std::vector<int>& test_scenes,
                           const std::vector<Tokens>& train);

}  // namespace eval

#endif  // TTR_TOOLS_EVAL_FOLDS_H_
