// The converted NanoDet graph against an independent reference: a plain C++
// interpreter of the ORIGINAL TF graph (TF semantics: NCHW data, the explicit
// Transposes, Pad/PadV2, NHWC Conv2D and MaxPool, bias Add, LeakyRelu, ConcatV2) run
// on the raw TF.js weights, compared with OpenCV DNN running the converted ONNX file
// at the same tensors. The interpreter shares only the weight reader with the converter.
#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "opencv2/dnn.hpp"
#include "tests/captioning/test_paths.h"
#include "tools/detector/tfjs_graph.h"
#include "tools/detector/tfjs_to_onnx.h"

namespace {

using detector::ConstTensor;
using detector::TfjsGraph;
using detector::TfNode;

TEST(HalfToFloatTest, WidensKnownValues) {
  EXPECT_EQ(detector::HalfToFloat(0x3c00), 1.0f);
  EXPECT_EQ(detector::HalfToFloat(0xc000), -2.0f);
  EXPECT_EQ(detector::HalfToFloat(0x3555), 0.333251953125f);
  EXPECT_EQ(detector::HalfToFloat(0x0001), std::ldexp(1.0f, -24));  // smallest subnormal
  EXPECT_TRUE(std::isinf(detector::HalfToFloat(0xfc00)));
  EXPECT_LT(detector::HalfToFloat(0xfc00), 0.0f);
}

TEST(DecodeBase64Test, DecodesTfStringAttributes) {
  EXPECT_EQ(detector::DecodeBase64("VkFMSUQ="), "VALID");
  EXPECT_EQ(detector::DecodeBase64("TkhXQw=="), "NHWC");
  EXPECT_EQ(detector::DecodeBase64(""), "");
}

TEST(ReadTfjsGraphTest, MissingFileIsNotFound) {
  auto graph = detector::ReadTfjsGraph("/nonexistent/model.json");
  EXPECT_EQ(graph.status().code(), absl::StatusCode::kNotFound);
}

// A dense float tensor in TF's own layout.
struct Tensor {
  std::vector<int64_t> shape;
  std::vector<float> data;
  int64_t Size() const {
    int64_t n = 1;
    for (int64_t d : shape) n *= d;
    return n;
  }
};

std::vector<int64_t> Strides(const std::vector<int64_t>& shape) {
  std::vector<int64_t> s(shape.size(), 1);
  for (int i = static_cast<int>(shape.size()) - 2; i >= 0; --i) s[i] = s[i + 1] * shape[i + 1];
  return s;
}

// Interprets the TF graph directly, op by op, in TF semantics.
class TfReference {
 public:
  TfReference(const TfjsGraph& graph, Tensor input) : graph_(graph) {
    for (const TfNode& n : graph.nodes) nodes_[n.name] = &n;
    values_["PartitionedCall/input_1"] = std::move(input);
    values_["input_1"] = values_["PartitionedCall/input_1"];
  }

  const Tensor& Eval(const std::string& name) {
    auto it = values_.find(name);
    if (it != values_.end()) return it->second;
    const TfNode& n = *nodes_.at(name);
    Tensor out;
    if (n.op == "Const") {
      const ConstTensor& c = graph_.constants.at(n.name);
      out.shape = c.shape;
      if (c.is_float) {
        out.data = c.floats;
      } else {
        out.data.assign(c.ints.begin(), c.ints.end());
      }
    } else if (n.op == "Placeholder") {
      out = values_.at("input_1");
    } else if (n.op == "Transpose") {
      const Tensor& x = Eval(n.inputs[0]);
      const Tensor& p = Eval(n.inputs[1]);
      const size_t r = x.shape.size();
      out.shape.resize(r);
      for (size_t i = 0; i < r; ++i) out.shape[i] = x.shape[static_cast<size_t>(p.data[i])];
      out.data.resize(x.data.size());
      const auto xs = Strides(x.shape), os = Strides(out.shape);
      std::vector<int64_t> idx(r, 0);
      for (int64_t k = 0; k < out.Size(); ++k) {
        int64_t rem = k, src = 0;
        for (size_t i = 0; i < r; ++i) {
          const int64_t c = rem / os[i];
          rem %= os[i];
          src += c * xs[static_cast<size_t>(p.data[i])];
        }
        out.data[k] = x.data[src];
      }
    } else if (n.op == "Pad" || n.op == "PadV2") {
      const Tensor& x = Eval(n.inputs[0]);
      const Tensor& p = Eval(n.inputs[1]);
      const float value = n.op == "PadV2" ? Eval(n.inputs[2]).data[0] : 0.0f;
      const size_t r = x.shape.size();
      out.shape.resize(r);
      for (size_t i = 0; i < r; ++i) {
        out.shape[i] = x.shape[i] + static_cast<int64_t>(p.data[2 * i] + p.data[2 * i + 1]);
      }
      out.data.assign(out.Size(), value);
      const auto xs = Strides(x.shape), os = Strides(out.shape);
      for (int64_t k = 0; k < x.Size(); ++k) {
        int64_t rem = k, dst = 0;
        for (size_t i = 0; i < r; ++i) {
          const int64_t c = rem / xs[i];
          rem %= xs[i];
          dst += (c + static_cast<int64_t>(p.data[2 * i])) * os[i];
        }
        out.data[dst] = x.data[k];
      }
    } else if (n.op == "Conv2D" || n.op == "MaxPool") {
      const Tensor& x = Eval(n.inputs[0]);  // NHWC, VALID (padding is explicit in this graph)
      EXPECT_EQ(n.StringAttr("data_format"), "NHWC");
      EXPECT_EQ(n.StringAttr("padding"), "VALID");
      const auto strides = n.IntListAttr("strides");
      const int64_t H = x.shape[1], W = x.shape[2], C = x.shape[3], s = strides[1];
      const bool conv = n.op == "Conv2D";
      const Tensor* f = conv ? &Eval(n.inputs[1]) : nullptr;
      const int64_t kh = conv ? f->shape[0] : n.IntListAttr("ksize")[1];
      const int64_t kw = conv ? f->shape[1] : n.IntListAttr("ksize")[2];
      const int64_t O = conv ? f->shape[3] : C;
      const int64_t OH = (H - kh) / s + 1, OW = (W - kw) / s + 1;
      out.shape = {1, OH, OW, O};
      out.data.assign(out.Size(), 0.0f);
      for (int64_t oy = 0; oy < OH; ++oy)
        for (int64_t ox = 0; ox < OW; ++ox)
          for (int64_t o = 0; o < O; ++o) {
            float acc = conv ? 0.0f : -INFINITY;
            for (int64_t a = 0; a < kh; ++a)
              for (int64_t b = 0; b < kw; ++b) {
                const float* px = &x.data[((oy * s + a) * W + (ox * s + b)) * C];
                if (conv) {
                  const float* w = &f->data[(a * kw + b) * C * O];
                  for (int64_t c = 0; c < C; ++c) acc += px[c] * w[c * O + o];
                } else {
                  acc = std::max(acc, px[o]);
                }
              }
            out.data[(oy * OW + ox) * O + o] = acc;
          }
    } else if (n.op == "Add" || n.op == "AddV2") {
      const Tensor& a = Eval(n.inputs[0]);
      const Tensor& b = Eval(n.inputs[1]);
      out = a;
      const int64_t nb = b.Size();
      for (int64_t k = 0; k < out.Size(); ++k) out.data[k] += b.data[k % nb];  // bias on last axis
    } else if (n.op == "LeakyRelu") {
      out = Eval(n.inputs[0]);
      const float alpha = static_cast<float>(n.FloatAttr("alpha", 0.2));
      for (float& v : out.data) v = v < 0 ? alpha * v : v;
    } else if (n.op == "ConcatV2") {
      const int axis = static_cast<int>(Eval(n.inputs.back()).data[0]);
      std::vector<const Tensor*> parts;
      for (size_t i = 0; i + 1 < n.inputs.size(); ++i) parts.push_back(&Eval(n.inputs[i]));
      out.shape = parts[0]->shape;
      out.shape[axis] = 0;
      for (const Tensor* p : parts) out.shape[axis] += p->shape[axis];
      int64_t outer = 1, inner = 1;
      for (int i = 0; i < axis; ++i) outer *= out.shape[i];
      for (size_t i = axis + 1; i < out.shape.size(); ++i) inner *= out.shape[i];
      for (int64_t o = 0; o < outer; ++o)
        for (const Tensor* p : parts) {
          const int64_t len = p->shape[axis] * inner;
          out.data.insert(out.data.end(), p->data.begin() + o * len,
                          p->data.begin() + (o + 1) * len);
        }
    } else {
      ADD_FAILURE() << "reference does not interpret " << n.op;
    }
    return values_[name] = std::move(out);
  }

 private:
  const TfjsGraph& graph_;
  std::map<std::string, const TfNode*> nodes_;
  std::map<std::string, Tensor> values_;
};

// TF NCHW tensor vs OpenCV NCHW blob; returns max abs difference.
float MaxAbsDiff(const Tensor& nchw, const cv::Mat& blob) {
  EXPECT_EQ(static_cast<int64_t>(blob.total()), nchw.Size());
  float worst = 0;
  const float* p = blob.ptr<float>();
  for (int64_t k = 0; k < nchw.Size() && k < static_cast<int64_t>(blob.total()); ++k) {
    worst = std::max(worst, std::abs(nchw.data[k] - p[k]));
  }
  return worst;
}

TEST(ConverterTest, ConvertedGraphMatchesTfReferenceOnTheFirstLayers) {
  absl::StatusOr<TfjsGraph> graph = detector::ReadTfjsGraph(captioning_test::TfjsModelJson());
  ASSERT_TRUE(graph.ok()) << graph.status() << "; " << captioning_test::kSetupHint;
  cv::dnn::Net net = cv::dnn::readNetFromONNX(captioning_test::ModelPath());
  ASSERT_FALSE(net.empty());

  Tensor input;
  input.shape = {1, 3, 416, 416};
  input.data.resize(input.Size());
  std::mt19937 rng(7);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  for (float& v : input.data) v = normal(rng);
  const int sizes[4] = {1, 3, 416, 416};
  cv::Mat blob(4, sizes, CV_32F, input.data.data());

  TfReference reference(*graph, input);
  // Stem conv+LeakyRelu, the MaxPool branch conv, the first CSP concat, and the
  // concat after a stride-2 conv: each is NHWC in TF; the reference sees it through
  // the graph's own Transpose back to NCHW (the next transpose_* after it).
  const std::vector<std::pair<std::string, std::string>> probes = {
      {"onnx_tf_prefix_LeakyRelu_1", "PartitionedCall/onnx_tf_prefix_LeakyRelu_1"},
      {"onnx_tf_prefix_LeakyRelu_4", "PartitionedCall/onnx_tf_prefix_LeakyRelu_4"},
      {"onnx_tf_prefix_Concat_9", "PartitionedCall/onnx_tf_prefix_Concat_9"},
      {"onnx_tf_prefix_Concat_12", "PartitionedCall/onnx_tf_prefix_Concat_12"},
  };
  net.setInput(blob);
  std::vector<cv::String> names;
  for (const auto& p : probes) names.push_back("onnx_node!" + p.first);  // OpenCV 4.6 layer names
  std::vector<cv::Mat> outs;
  net.forward(outs, names);
  ASSERT_EQ(outs.size(), probes.size());
  for (size_t i = 0; i < probes.size(); ++i) {
    const Tensor& ref = reference.Eval(probes[i].second);  // NCHW: LeakyRelu follows a transpose
    ASSERT_EQ(ref.shape.size(), 4u);
    EXPECT_EQ(ref.shape[1], outs[i].size[1]) << probes[i].first;
    float scale = 0;
    for (float v : ref.data) scale = std::max(scale, std::abs(v));
    EXPECT_GT(scale, 0.1f) << probes[i].first << " is all zero";
    const float diff = MaxAbsDiff(ref, outs[i]);
    std::cout << "  " << probes[i].first << ": max |value| " << scale << ", max |diff| " << diff
              << "\n";
    EXPECT_LT(diff, 1e-4f * std::max(1.0f, scale)) << probes[i].first;
  }
}

TEST(ConverterTest, WritesTheExpectedOpMixWithoutTransposesInTheBackbone) {
  absl::StatusOr<TfjsGraph> graph = detector::ReadTfjsGraph(captioning_test::TfjsModelJson());
  ASSERT_TRUE(graph.ok()) << graph.status() << "; " << captioning_test::kSetupHint;
  absl::StatusOr<detector::ConvertedModel> converted = detector::ConvertToOnnx(*graph, {});
  ASSERT_TRUE(converted.ok()) << converted.status();
  EXPECT_EQ(converted->op_counts.at("Conv"), 34);
  EXPECT_EQ(converted->op_counts.at("MaxPool"), 1);
  EXPECT_EQ(converted->op_counts.at("Resize"), 4);
  EXPECT_EQ(converted->op_counts.at("Split"), 3);
  EXPECT_EQ(converted->op_counts.at("Transpose"), 6);  // head outputs only
  EXPECT_EQ(converted->op_counts.count("Pad"), 0u);    // all folded into Conv/MaxPool
  EXPECT_EQ(converted->model.graph().output_size(), 6);
  EXPECT_EQ(converted->model.graph().output(0).name(), "Identity");
}

TEST(ConverterTest, UnsupportedOpIsUnimplementedNamingTheNode) {
  TfjsGraph graph;
  TfNode input{"x", "Placeholder", {}, nlohmann::json::object()};
  input.attr["shape"]["shape"]["dim"] = nlohmann::json::array({{{"size", "1"}}});
  graph.nodes.push_back(input);
  graph.nodes.push_back({"weird", "Cumsum", {"x"}, nlohmann::json::object()});
  graph.nodes.push_back({"Identity", "Identity", {"weird"}, nlohmann::json::object()});
  absl::StatusOr<detector::ConvertedModel> converted = detector::ConvertToOnnx(graph, {});
  EXPECT_EQ(converted.status().code(), absl::StatusCode::kUnimplemented);
  EXPECT_THAT(std::string(converted.status().message()), testing::HasSubstr("weird"));
}

}  // namespace
