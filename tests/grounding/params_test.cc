// The params file: parsing, validation and the committed default file.
#include "services/grounding/params.h"

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace grounding {
namespace {

using ::testing::HasSubstr;

constexpr char kValid[] = R"({"alpha": 0.4, "beta": 0.6,
  "weights": {"object": 1, "attribute": 0.5, "spatial_landmark": 0.1, "other": 0},
  "variants": {"meteor": {"alpha": 0.2, "beta": 0.5,
    "weights": {"object": 1, "attribute": 1, "spatial_landmark": 1, "other": 1}}}})";

TEST(ParamsTest, ParsesTopLevelAndVariants) {
  auto p = ParseParams(kValid);
  ASSERT_TRUE(p.ok()) << p.status();
  const GroundingParams& ttr = (*p)[static_cast<int>(Variant::kTtr)];
  EXPECT_FLOAT_EQ(ttr.alpha, 0.4f);
  EXPECT_FLOAT_EQ(ttr.beta, 0.6f);
  EXPECT_FLOAT_EQ(ttr.weights[1], 0.5f);
  EXPECT_FLOAT_EQ((*p)[static_cast<int>(Variant::kSwi)].alpha, 0.4f);  // Falls back to the top.
  EXPECT_FLOAT_EQ((*p)[static_cast<int>(Variant::kMeteor)].alpha, 0.2f);
}

TEST(ParamsTest, RejectsMissingOrOutOfRangeValues) {
  auto missing = ParseParams(R"({"alpha": 0.4, "weights": {}})");
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(missing.status().message(), HasSubstr("beta"));
  auto beta = ParseParams(R"({"alpha": 0.4, "beta": 1.5, "weights": {}})");
  EXPECT_THAT(beta.status().message(), HasSubstr("outside [0, 1]"));
  auto weight = ParseParams(R"({"alpha": 0.4, "beta": 0.5, "weights": {"object": 1}})");
  EXPECT_THAT(weight.status().message(), HasSubstr("weights.attribute"));
  auto variant = ParseParams(R"({"alpha": 0.4, "beta": 0.5,
    "weights": {"object": 1, "attribute": 1, "spatial_landmark": 1, "other": 1},
    "variants": {"bert": {}}})");
  EXPECT_THAT(variant.status().message(), HasSubstr("unknown variant"));
  EXPECT_EQ(ParseParams("{not json").status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(ParamsTest, RoundTripsThroughJson) {
  auto p = ParseParams(kValid);
  ASSERT_TRUE(p.ok());
  auto again = ParseParams(ParamsToJson(*p));
  ASSERT_TRUE(again.ok()) << again.status();
  for (Variant v : kAllVariants) {
    EXPECT_FLOAT_EQ((*again)[static_cast<int>(v)].alpha, (*p)[static_cast<int>(v)].alpha);
    EXPECT_EQ((*again)[static_cast<int>(v)].weights, (*p)[static_cast<int>(v)].weights);
  }
}

TEST(ParamsTest, CommittedDefaultFileLoads) {
  auto p = LoadParams("data/params/grounding.json");
  ASSERT_TRUE(p.ok()) << p.status();
  EXPECT_EQ(LoadParams("no/such/file.json").status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace grounding
