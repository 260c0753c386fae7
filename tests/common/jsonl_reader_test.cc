#include "common/jsonl_reader.h"

#include <fstream>
#include <string>
#include <vector>

#include "common/json_fields.h"
#include "common/region_json.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace common {
namespace {

using ::testing::ElementsAre;

// A reader of {"text": string, "regions": [...]} lines that keeps the texts.
JsonlLineFn KeepTexts(std::vector<std::string>* texts) {
  return [texts](const nlohmann::json& j) -> absl::Status {
    absl::StatusOr<std::string> text = RequiredString(j, "text");
    if (!text.ok()) return text.status();
    absl::StatusOr<std::vector<JsonRegion>> regions = RegionsField(j);
    if (!regions.ok()) return regions.status();
    texts->push_back(*text);
    return absl::OkStatus();
  };
}

std::string Message(const absl::Status& s) { return std::string(s.message()); }

TEST(JsonlReaderTest, KeepsGoodLinesAndReportsEachBadLineOnce) {
  const std::string text =
      "{\"text\": \"a\", \"regions\": []}\n"
      "\n"
      "{\"text\": \"b\", \"regions\": [{\"box\": [1, 2, 3, 4], \"caption\": \"a cup\"}]}\n"
      "{\"text\": \"c\", \"regions\": [}\n"
      "[1, 2]\n"
      "{\"text\": 7, \"regions\": []}\n"
      "{\"text\": \"d\", \"regions\": [{\"box\": [1, 2, 0, 4], \"caption\": \"x\"}]}\n"
      "{\"text\": \"e\", \"regions\": []}\r\n";
  std::vector<std::string> texts;
  const JsonlStats stats = ReadJsonlText("f.jsonl", text, KeepTexts(&texts));
  EXPECT_THAT(texts, ElementsAre("a", "b", "e"));
  EXPECT_EQ(stats.lines, 7);
  EXPECT_EQ(stats.ok, 3);
  EXPECT_EQ(stats.skipped, 4);
  ASSERT_EQ(stats.reports.size(), 4u);
  EXPECT_EQ(stats.reports[0].rfind("f.jsonl:4: json: malformed (parse error at line 1, column ", 0),
            0u)
      << stats.reports[0];
  EXPECT_EQ(stats.reports[1], "f.jsonl:5: json: not an object");
  EXPECT_EQ(stats.reports[2], "f.jsonl:6: text: not a string");
  EXPECT_EQ(stats.reports[3], "f.jsonl:7: regions[0].box: w must be > 0 (got 0)");
}

TEST(JsonlReaderTest, ATypeErrorEscapingTheCallbackIsReportedNotThrown) {
  const JsonlStats stats =
      ReadJsonlText("f.jsonl", "{\"n\": \"seven\"}\n", [](const nlohmann::json& j) {
        (void)j["n"].get<int>();  // Throws type_error: the reader turns it into a report.
        return absl::OkStatus();
      });
  EXPECT_EQ(stats.skipped, 1);
  ASSERT_EQ(stats.reports.size(), 1u);
  EXPECT_EQ(stats.reports[0].rfind("f.jsonl:1: json: [json.exception.type_error.302]", 0), 0u)
      << stats.reports[0];
}

TEST(JsonlReaderTest, ReadsAFileAndFailsOnlyWhenItCannotBeOpened) {
  const std::string path = ::testing::TempDir() + "/jsonl_reader_test.jsonl";
  std::ofstream(path) << "{\"text\": \"a\", \"regions\": []}\n{\"regions\": []}\n";
  std::vector<std::string> texts;
  absl::StatusOr<JsonlStats> stats = ReadJsonl(path, KeepTexts(&texts));
  ASSERT_TRUE(stats.ok()) << stats.status();
  EXPECT_THAT(texts, ElementsAre("a"));
  EXPECT_THAT(stats->reports, ElementsAre(path + ":2: text: missing"));
  std::ostringstream out;
  PrintReports(path, *stats, out);
  EXPECT_EQ(out.str(), path + ":2: text: missing\n" + path + ": 1 of 2 lines read, 1 skipped\n");
  EXPECT_EQ(ReadJsonl("/nonexistent/x.jsonl", KeepTexts(&texts)).status().code(),
            absl::StatusCode::kNotFound);
}

TEST(JsonFieldsTest, NamesTheFieldAndWhy) {
  const nlohmann::json j = nlohmann::json::parse(
      R"({"s": "x", "i": 3, "f": 1.5, "n": "3", "big": 99999999999})");
  EXPECT_EQ(*RequiredString(j, "s"), "x");
  EXPECT_EQ(Message(RequiredString(j, "absent").status()), "absent: missing");
  EXPECT_EQ(Message(RequiredString(j, "i").status()), "i: not a string");
  EXPECT_EQ(*OptionalString(j, "absent", "d"), "d");
  EXPECT_EQ(Message(OptionalString(j, "i").status()), "i: not a string");
  EXPECT_EQ(*OptionalInt(j, "i", 0), 3);
  EXPECT_EQ(*OptionalInt(j, "absent", -1), -1);
  EXPECT_EQ(Message(OptionalInt(j, "f", 0).status()), "f: not an integer");
  EXPECT_EQ(Message(OptionalInt(j, "n", 0).status()), "n: not an integer");
  EXPECT_EQ(Message(OptionalInt(j, "big", 0).status()), "big: out of range");
  EXPECT_EQ(*OptionalNumber(j, "f", 0), 1.5);
  EXPECT_EQ(Message(OptionalNumber(j, "n", 0).status()), "n: not a number");
  EXPECT_EQ(RequiredString(j, "i").status().code(), absl::StatusCode::kInvalidArgument);
}

std::string RegionError(const std::string& region_json) {
  return Message(RegionFromJson(nlohmann::json::parse(region_json), "regions[2]").status());
}

TEST(RegionJsonTest, ReadsARegion) {
  absl::StatusOr<JsonRegion> r = RegionFromJson(
      nlohmann::json::parse(R"({"box": [12, 40.5, 120, 88], "caption": "a cup", "score": 0.91,
                                "region_id": 7})"),
      "r");
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->box.x, 12);
  EXPECT_EQ(r->box.y, 40.5f);
  EXPECT_EQ(r->box.w, 120);
  EXPECT_EQ(r->box.h, 88);
  EXPECT_EQ(r->caption, "a cup");
  EXPECT_FLOAT_EQ(*r->score, 0.91f);
  EXPECT_FALSE(RegionFromJson(nlohmann::json::parse(R"({"box": [0, 0, 1, 1], "caption": ""})"), "r")
                   ->score.has_value());
}

TEST(RegionJsonTest, EachBadRegionHasItsOwnMessage) {
  EXPECT_EQ(RegionError(R"("a cup")"), "regions[2]: not an object");
  EXPECT_EQ(RegionError(R"({"caption": "a"})"), "regions[2].box: missing");
  EXPECT_EQ(RegionError(R"({"box": [1, 2, 3], "caption": "a"})"),
            "regions[2].box: not 4 numbers [x, y, w, h]");
  EXPECT_EQ(RegionError(R"({"box": {"x": 1}, "caption": "a"})"),
            "regions[2].box: not 4 numbers [x, y, w, h]");
  EXPECT_EQ(RegionError(R"({"box": [1, "2", 3, 4], "caption": "a"})"),
            "regions[2].box[1]: not a number");
  EXPECT_EQ(RegionError(R"({"box": [1, 2, 1e39, 4], "caption": "a"})"),
            "regions[2].box[2]: not finite");
  EXPECT_EQ(RegionError(R"({"box": [1, 2, 0, 4], "caption": "a"})"),
            "regions[2].box: w must be > 0 (got 0)");
  EXPECT_EQ(RegionError(R"({"box": [1, 2, 3, -4], "caption": "a"})"),
            "regions[2].box: h must be > 0 (got -4)");
  EXPECT_EQ(RegionError(R"({"box": [1, 2, 3, 4]})"), "regions[2].caption: missing");
  EXPECT_EQ(RegionError(R"({"box": [1, 2, 3, 4], "caption": 3})"),
            "regions[2].caption: not a string");
  EXPECT_EQ(RegionError(R"({"box": [1, 2, 3, 4], "caption": "a", "score": "high"})"),
            "regions[2].score: not a number");
}

TEST(RegionJsonTest, BoxThresholds) {
  // Smallest positive sizes pass, zero fails; negative x/y are allowed (partly off-image).
  EXPECT_TRUE(BoxFromJson(nlohmann::json::parse("[-5, -5, 0.001, 0.001]"), "b").ok());
  EXPECT_EQ(Message(BoxFromJson(nlohmann::json::parse("[0, 0, 0.001, 0]"), "b").status()),
            "b: h must be > 0 (got 0)");
}

TEST(RegionJsonTest, RegionListsAndImageSize) {
  const nlohmann::json scene = nlohmann::json::parse(
      R"({"image": {"width": 640, "height": 480},
          "regions": [{"box": [0, 0, 1, 1], "caption": "a"}, {"box": [0, 0, 1], "caption": "b"}]})");
  EXPECT_EQ(Message(RegionsField(scene).status()), "regions[1].box: not 4 numbers [x, y, w, h]");
  EXPECT_EQ(Message(RegionsField(nlohmann::json::parse("{}")).status()), "regions: missing");
  EXPECT_EQ(Message(RegionsField(nlohmann::json::parse(R"({"regions": {}})")).status()),
            "regions: not an array");
  EXPECT_EQ(ImageSizeField(scene)->width, 640);
  EXPECT_EQ(ImageSizeField(scene)->height, 480);
  EXPECT_EQ(ImageSizeField(nlohmann::json::parse("{}"))->width, 0);
  EXPECT_EQ(Message(ImageSizeField(nlohmann::json::parse(R"({"image": 3})")).status()),
            "image: not an object");
  EXPECT_EQ(Message(ImageSizeField(nlohmann::json::parse(R"({"image": {"width": "640"}})")).status()),
            "image.width: not an integer");
  EXPECT_EQ(Message(ImageSizeField(nlohmann::json::parse(R"({"image": {"height": -1}})")).status()),
            "image.height: out of range (got -1)");
}

}  // namespace
}  // namespace common
