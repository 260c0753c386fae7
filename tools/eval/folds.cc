#include "tools/eval/folds.h"

#include <algorithm>
#include <map>
#include <set>

namespace eval {

std::vector<int> AssignFolds(const std::vector<int>& scenes, int k, bool by_scene) {
  std::map<int, int> scene_index;  // Sorted distinct scenes -> their rank.
  if (by_scene) {
    for (int s : scenes) {
      if (s >= 0) scene_index.emplace(s, 0);
    }
    int rank = 0;
    for (auto& [scene, index] : scene_index) index = rank++;
  }
  std::vector<int> folds(scenes.size());
  for (size_t i = 0; i < scenes.size(); ++i) {
    const bool has_scene = by_scene && scenes[i] >= 0;
    folds[i] = has_scene ? scene_index[scenes[i]] % k : static_cast<int>(i % k);
  }
  return folds;
}

ExtraSelection SelectExtra(const std::vector<Tokens>& extra, const std::vector<Tokens>& test,
                           const std::vector<Tokens>& train) {
  return SelectExtra(extra, std::vector<int>(extra.size(), -1), test, {}, train);
}

ExtraSelection SelectExtra(const std::vector<Tokens>& extra, const std::vector<int>& extra_scenes,
                           const std::vector<Tokens>& test, const std::vector<int>& test_scenes,
                           const std::vector<Tokens>& train) {
  const std::set<Tokens> test_set(test.begin(), test.end());
  const std::set<Tokens> train_set(train.begin(), train.end());
  std::set<int> scene_set(test_scenes.begin(), test_scenes.end());
  scene_set.erase(-1);
  ExtraSelection out;
  for (size_t i = 0; i < extra.size(); ++i) {
    if (test_set.count(extra[i])) {
      ++out.in_test;
    } else if (scene_set.count(extra_scenes[i])) {
      ++out.in_test_scene;
    } else if (train_set.count(extra[i])) {
      ++out.in_train;
    } else {
      out.keep.push_back(i);
    }
  }
  return out;
}

}  // namespace eval
