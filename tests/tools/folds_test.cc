#include "tools/eval/folds.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace eval {
namespace {

using ::testing::ElementsAre;

TEST(FoldsTest, ByIndexPutsItemIInFoldIModK) {
  EXPECT_THAT(AssignFolds({7, 7, 3, -1, 9}, 2, /*by_scene=*/false), ElementsAre(0, 1, 0, 1, 0));
}

TEST(FoldsTest, BySceneUsesTheRankAmongSortedDistinctScenes) {
  // Distinct scenes 3 < 7 < 9 < 12 have ranks 0..3; with k = 3, scene 12 wraps to fold 0.
  EXPECT_THAT(AssignFolds({7, 7, 3, 12, 9, 3}, 3, /*by_scene=*/true),
              ElementsAre(1, 1, 0, 0, 2, 0));
}

TEST(FoldsTest, ItemsWithoutASceneFallBackToTheirIndex) {
  EXPECT_THAT(AssignFolds({-1, 5, -1, -1, 5}, 2, /*by_scene=*/true), ElementsAre(0, 0, 0, 1, 0));
}

TEST(FoldsTest, OneFoldHoldsEverything) {
  EXPECT_THAT(AssignFolds({4, 2, -1}, 1, /*by_scene=*/true), ElementsAre(0, 0, 0));
}

TEST(FoldsTest, ExtraItemsLeaveOutTestAndTrainingSequences) {
  const std::vector<Tokens> extra = {{"a", "cup"}, {"the", "mug"}, {"a", "Cup"}, {"red", "box"}};
  const ExtraSelection s = SelectExtra(extra, /*test=*/{{"a", "cup"}}, /*train=*/{{"red", "box"}});
  EXPECT_THAT(s.keep, ElementsAre(1, 2));  // Case-sensitive: "a Cup" is another sequence.
  EXPECT_EQ(s.in_test, 1);
  EXPECT_EQ(s.in_train, 1);
}

TEST(FoldsTest, ExtraItemsOfATestSceneAreLeftOut) {
  const std::vector<Tokens> extra = {{"a", "cup"}, {"the", "mug"}, {"a", "bowl"}, {"red", "box"}};
  const ExtraSelection s = SelectExtra(extra, /*extra_scenes=*/{7, 7, -1, 9},
                                       /*test=*/{{"a", "cup"}}, /*test_scenes=*/{7, -1},
                                       /*train=*/{{"red", "box"}});
  EXPECT_THAT(s.keep, ElementsAre(2));  // "the mug" is another caption of test scene 7.
  EXPECT_EQ(s.in_test, 1);
  EXPECT_EQ(s.in_test_scene, 1);
  EXPECT_EQ(s.in_train, 1);
}

}  // namespace
}  // namespace eval
