#include "tools/eval/metrics.h"

#include "gtest/gtest.h"

namespace eval {
namespace {

TEST(MetricsTest, PerClassAndMacroF1) {
  ConfusionCounter c({"AA", "NF"});
  c.Add("AA", "AA");
  c.Add("AA", "NF");
  c.Add("NF", "NF");
  c.Add("NF", "NF");
  auto per = c.PerClass();
  EXPECT_DOUBLE_EQ(per["AA"].precision, 1.0);
  EXPECT_DOUBLE_EQ(per["AA"].recall, 0.5);
  EXPECT_NEAR(per["AA"].f1, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(per["NF"].precision, 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(per["NF"].recall, 1.0);
  EXPECT_EQ(per["NF"].support, 2);
  EXPECT_NEAR(c.MacroF1(), (2.0 / 3.0 + 0.8) / 2, 1e-12);
  EXPECT_DOUBLE_EQ(c.Accuracy(), 0.75);
}

TEST(MetricsTest, JsonHasTheDesignLayout) {
  ConfusionCounter c;
  c.Add("x", "x");
  auto j = ToJson("ambiguity", "f.jsonl", 1, {ReportFrom("ttr", c)});
  EXPECT_EQ(j["task"], "ambiguity");
  EXPECT_EQ(j["systems"][0]["name"], "ttr");
  EXPECT_DOUBLE_EQ(j["systems"][0]["per_class"]["x"]["f1"].get<double>(), 1.0);
}

}  // namespace
}  // namespace eval
