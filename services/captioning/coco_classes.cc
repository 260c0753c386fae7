#include "services/captioning/coco_classes.h"

namespace captioning {
namespace {

constexpr UsualSize S = UsualSize::kSmall;
constexpr UsualSize M = UsualSize::kMedium;
constexpr UsualSize L = UsualSize::kLarge;
constexpr Support N = Support::kNone;
constexpr Support F = Support::kSurface;
constexpr Support R = Support::kRideable;

const CocoClass kClasses[kNumCocoClasses] = {
    {"person", M, N, false},       {"bicycle", M, R, true},       {"car", L, N, true},
    {"motorcycle", M, R, true},    {"airplane", L, N, true},      {"bus", L, N, true},
    {"train", L, N, true},         {"truck", L, N, true},         {"boat", L, N, true},
    {"traffic light", S, N, true}, {"fire hydrant", S, N, true},  {"stop sign", S, N, true},
    {"parking meter", S, N, true}, {"bench", M, F, true},         {"bird", S, N, true},
    {"cat", S, N, true},           {"dog", M, N, true},           {"horse", L, R, true},
    {"sheep", M, N, true},         {"cow", L, N, true},           {"elephant", L, R, true},
    {"bear", L, N, true},          {"zebra", L, N, true},         {"giraffe", L, N, true},
    {"backpack", S, N, true},      {"umbrella", M, N, true},      {"handbag", S, N, true},
    {"tie", S, N, true},           {"suitcase", M, N, true},      {"frisbee", S, N, true},
    {"skis", M, N, true},          {"snowboard", M, N, true},     {"sports ball", S, N, true},
    {"kite", S, N, true},          {"baseball bat", S, N, true},  {"baseball glove", S, N, true},
    {"skateboard", S, N, true},    {"surfboard", M, N, true},     {"tennis racket", S, N, true},
    {"bottle", S, N, true},        {"wine glass", S, N, true},    {"cup", S, N, true},
    {"fork", S, N, true},          {"knife", S, N, true},         {"spoon", S, N, true},
    {"bowl", S, N, true},          {"banana", S, N, true},        {"apple", S, N, true},
    {"sandwich", S, N, true},      {"orange", S, N, true},        {"broccoli", S, N, true},
    {"carrot", S, N, true},        {"hot dog", S, N, true},       {"pizza", S, N, true},
    {"donut", S, N, true},         {"cake", S, N, true},          {"chair", M, F, true},
    {"couch", L, F, true},         {"potted plant", M, N, true},  {"bed", L, F, true},
    {"dining table", L, F, true},  {"toilet", M, N, true},        {"tv", M, N, true},
    {"laptop", S, N, true},        {"mouse", S, N, true},         {"remote", S, N, true},
    {"keyboard", S, N, true},      {"cell phone", S, N, true},    {"microwave", M, N, true},
    {"oven", M, N, true},          {"toaster", S, N, true},       {"sink", M, N, true},
    {"refrigerator", L, N, true},  {"book", S, N, true},          {"clock", S, N, true},
    {"vase", S, N, true},          {"scissors", S, N, true},      {"teddy bear", S, N, true},
    {"hair drier", S, N, true},    {"toothbrush", S, N, true},
};

}  // namespace

const CocoClass& CocoClassAt(int id) { return kClasses[id]; }

int CocoClassId(const std::string& name) {
  for (int i = 0; i < kNumCocoClasses; ++i) {
    if (name == kClasses[i].name) return i;
  }
  return -1;
}

}  // namespace captioning
