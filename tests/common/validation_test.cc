#include "common/validation.h"

#include <string>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace common {
namespace {

using ::testing::HasSubstr;

TEST(ValidationTest, RobotIdRejectsEmptyNamingTheField) {
  absl::Status s = ValidateRobotId("robot_id", "");
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(s.message()), HasSubstr("robot_id"));
}

TEST(ValidationTest, RobotIdLimitIsSixtyFourBytes) {
  EXPECT_TRUE(ValidateRobotId("robot_id", std::string(64, 'r')).ok());
  absl::Status s = ValidateRobotId("robot_id", std::string(65, 'r'));
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(s.message()), HasSubstr("64"));
}

TEST(ValidationTest, RobotIdRejectsSpacesAndSlashes) {
  EXPECT_EQ(ValidateRobotId("robot_id", "robot 1").code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(ValidateRobotId("robot_id", "a/b").code(), absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(ValidateRobotId("robot_id", "tiago-2.kitchen_A").ok());
}

TEST(ValidationTest, TextLimitIsExactBytes) {
  EXPECT_TRUE(ValidateText("text", std::string(2000, 'a'), 2000).ok());
  absl::Status s = ValidateText("instruct.instruction", std::string(1 << 20, 'a'), 2000);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(s.message()), HasSubstr("instruct.instruction"));
  EXPECT_THAT(std::string(s.message()), HasSubstr("2000"));
}

TEST(ValidationTest, TextRejectsInvalidUtf8) {
  EXPECT_EQ(ValidateText("text", "bring the \xff cup", 100).code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(ValidateText("text", "\xc0\xaf", 100).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(ValidateText("text", "\xed\xa0\x80", 100).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(ValidateText("text", "caf\xc3", 100).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(ValidateText("text", "bring the caf\xc3\xa9 cup \xf0\x9f\x98\x80", 100).ok());
}

TEST(ValidationTest, TextRejectsEmptyBlankAndControlCharacters) {
  EXPECT_EQ(ValidateText("text", "", 100).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(ValidateText("text", "   ", 100).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(ValidateText("text", "", 100, /*allow_empty=*/true).ok());
  absl::Status s = ValidateText("text", std::string("a\0b", 3), 100);
  EXPECT_THAT(std::string(s.message()), HasSubstr("control character 0x00"));
}

TEST(ValidationTest, BoxNeedsFinitePositiveSize) {
  ttr::v1::Box box;
  box.set_w(10);
  box.set_h(10);
  EXPECT_TRUE(ValidateBox("box", box).ok());
  box.set_w(0);
  EXPECT_EQ(ValidateBox("box", box).code(), absl::StatusCode::kInvalidArgument);
  box.set_w(-5);
  EXPECT_EQ(ValidateBox("box", box).code(), absl::StatusCode::kInvalidArgument);
  box.set_w(std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(ValidateBox("box", box).code(), absl::StatusCode::kInvalidArgument);
}

TEST(ValidationTest, RegionsCountLimitAndNaNScore) {
  google::protobuf::RepeatedPtrField<ttr::v1::Region> regions;
  ttr::v1::Region* r = regions.Add();
  r->mutable_box()->set_w(5);
  r->mutable_box()->set_h(5);
  r->set_caption("a red cup");
  r->set_score(std::numeric_limits<float>::infinity());  // Unbounded logits are fine.
  EXPECT_TRUE(ValidateRegions("regions", regions).ok());
  r->set_score(std::numeric_limits<float>::quiet_NaN());
  absl::Status s = ValidateRegions("regions", regions);
  EXPECT_THAT(std::string(s.message()), HasSubstr("regions[0].score"));
  Limits limits;
  limits.max_regions = 0;
  r->set_score(1);
  s = ValidateRegions("regions", regions, limits);
  EXPECT_THAT(std::string(s.message()), HasSubstr("exceeds the limit of 0"));
}

TEST(ValidationTest, SceneNeedsContent) {
  ttr::v1::Scene scene;
  EXPECT_EQ(ValidateScene("scene", scene).code(), absl::StatusCode::kInvalidArgument);
  scene.set_image(std::string(9 << 20, 'x'));
  EXPECT_THAT(std::string(ValidateScene("scene", scene).message()), HasSubstr("scene.image"));
}

}  // namespace
}  // namespace common
