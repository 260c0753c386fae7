// The converted CenterNet graph against an independent reference: a plain C++
// interpreter of the ORIGINAL TF graph in TF's own NHWC semantics (fused and depthwise
// convolutions with SAME/VALID padding, Relu/Relu6/Sigmoid, scalar and broadcast
// Mul/Add, Mean over H and W, ResizeBilinear without half-pixel centres, ConcatV2) run on
// the raw TF.js weights, compared with OpenCV DNN running <build>/models/centernet.onnx
// on the same random 512 x 512 image at the two outputs it is cut at. The interpreter
// shares only the weight reader with the converter.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "opencv2/dnn.hpp"
#include "tests/captioning/test_paths.h"
#include "tools/detector/tfjs_graph.h"

namespace {

using detector::ConstTensor;
using detector::TfjsGraph;
using detector::TfNode;

struct Nhwc {  // [1, h, w, c] (or a constant of any shape in `data`)
  int64_t h = 1, w = 1, c = 1;
  std::vector<float> data;
  float& At(int64_t y, int64_t x, int64_t k) { return data[(y * w + x) * c + k]; }
  float At(int64_t y, int64_t x, int64_t k) const { return data[(y * w + x) * c + k]; }
};

std::string Base(const std::string& input) { return input.substr(0, input.find(':')); }

class CenterNetReference {
 public:
  CenterNetReference(const TfjsGraph& graph, Nhwc input, bool exact_sixth)
      : graph_(graph), exact_sixth_(exact_sixth) {
    for (const TfNode& n : graph.nodes) nodes_[n.name] = &n;
    values_["tower_0/images"] = std::move(input);
  }

  // The value of a node (memoised).
  const Nhwc& Eval(const std::string& input) {
    const std::string name = Base(input);
    if (auto known = values_.find(name); known != values_.end()) return known->second;
    Nhwc value = Compute(*nodes_.at(name));
    return values_[name] = std::move(value);
  }

 private:
  Nhwc Compute(const TfNode& n) {
    Nhwc out;
    if (n.op == "Const") {
      const ConstTensor& c = graph_.constants.at(n.name);
      out.data = c.is_float ? c.floats : std::vector<float>(c.ints.begin(), c.ints.end());
      out.c = static_cast<int64_t>(out.data.size());
      // The converter writes hard-swish/-sigmoid with exactly 1/6 where the graph has
      // the fp16 constant 0.16663; read it the same way when exact_sixth_ is set.
      if (exact_sixth_ && out.data.size() == 1 && std::abs(6 * out.data[0] - 1) < 1e-3f) {
        out.data[0] = 1.0f / 6.0f;
      }
    } else if (n.op == "_FusedConv2D" || n.op == "Conv2D" || n.op == "DepthwiseConv2dNative" ||
               n.op == "FusedDepthwiseConv2dNative") {
      out = Conv(n);
    } else if (n.op == "Relu" || n.op == "Relu6" || n.op == "Sigmoid" || n.op == "Identity") {
      out = Eval(n.inputs[0]);
      for (float& v : out.data) {
        if (n.op == "Relu") v = std::max(v, 0.0f);
        if (n.op == "Relu6") v = std::min(std::max(v, 0.0f), 6.0f);
        if (n.op == "Sigmoid") v = 1.0f / (1.0f + std::exp(-v));
      }
    } else if (n.op == "Mul" || n.op == "Add" || n.op == "AddV2") {
      const Nhwc& a = Eval(n.inputs[0]);
      const Nhwc& b = Eval(n.inputs[1]);
      const bool a_big = a.data.size() >= b.data.size();
      const Nhwc& big = a_big ? a : b;
      const Nhwc& small = a_big ? b : a;
      out = big;
      for (int64_t y = 0; y < big.h; ++y)
        for (int64_t x = 0; x < big.w; ++x)
          for (int64_t k = 0; k < big.c; ++k) {
            // small: a scalar, [1, 1, 1, C] or the same shape.
            const float s = small.data.size() == 1 ? small.data[0]
                            : small.h == 1 && small.w == 1 ? small.data[k]
                                                           : small.At(y, x, k);
            float& v = out.At(y, x, k);
            v = n.op == "Mul" ? v * s : v + s;
          }
    } else if (n.op == "Mean") {  // over H and W, keep_dims
      const Nhwc& x = Eval(n.inputs[0]);
      out.c = x.c;
      out.data.assign(x.c, 0.0f);
      for (int64_t y = 0; y < x.h; ++y)
        for (int64_t xx = 0; xx < x.w; ++xx)
          for (int64_t k = 0; k < x.c; ++k) out.data[k] += x.At(y, xx, k);
      for (float& v : out.data) v /= static_cast<float>(x.h * x.w);
    } else if (n.op == "ResizeBilinear") {
      out = Resize(Eval(n.inputs[0]), Eval(n.inputs[1]));
    } else if (n.op == "ConcatV2") {  // along channels
      std::vector<const Nhwc*> parts;
      for (size_t i = 0; i + 1 < n.inputs.size(); ++i) parts.push_back(&Eval(n.inputs[i]));
      out.h = parts[0]->h;
      out.w = parts[0]->w;
      out.c = 0;
      for (const Nhwc* p : parts) out.c += p->c;
      out.data.resize(out.h * out.w * out.c);
      for (int64_t y = 0; y < out.h; ++y)
        for (int64_t x = 0; x < out.w; ++x) {
          int64_t k0 = 0;
          for (const Nhwc* p : parts) {
            for (int64_t k = 0; k < p->c; ++k) out.At(y, x, k0 + k) = p->At(y, x, k);
            k0 += p->c;
          }
        }
    } else {
      ADD_FAILURE() << "reference does not interpret " << n.op << " (" << n.name << ")";
    }
    return out;
  }

  // TF Conv2D / DepthwiseConv2dNative in NHWC with SAME or VALID padding, then the fused
  // BiasAdd and activation.
  Nhwc Conv(const TfNode& n) {
    const Nhwc& x = Eval(n.inputs[0]);
    const ConstTensor& f = graph_.constants.at(Base(n.inputs[1]));
    const bool depthwise = n.op.find("Depthwise") != std::string::npos;
    const int64_t kh = f.shape[0], kw = f.shape[1], cin = f.shape[2];
    const int64_t mult = depthwise ? f.shape[3] : 1;
    const int64_t cout = depthwise ? cin * mult : f.shape[3];
    const int64_t s = n.IntListAttr("strides")[1];
    const bool same = n.StringAttr("padding") == "SAME";
    Nhwc out;
    out.h = same ? (x.h + s - 1) / s : (x.h - kh) / s + 1;
    out.w = same ? (x.w + s - 1) / s : (x.w - kw) / s + 1;
    out.c = cout;
    const int64_t pt = same ? std::max<int64_t>(0, (out.h - 1) * s + kh - x.h) / 2 : 0;
    const int64_t pl = same ? std::max<int64_t>(0, (out.w - 1) * s + kw - x.w) / 2 : 0;
    out.data.assign(out.h * out.w * out.c, 0.0f);
    for (int64_t oy = 0; oy < out.h; ++oy)
      for (int64_t ox = 0; ox < out.w; ++ox)
        for (int64_t a = 0; a < kh; ++a) {
          const int64_t iy = oy * s + a - pt;
          if (iy < 0 || iy >= x.h) continue;
          for (int64_t b = 0; b < kw; ++b) {
            const int64_t ix = ox * s + b - pl;
            if (ix < 0 || ix >= x.w) continue;
            const float* px = &x.data[(iy * x.w + ix) * x.c];
            const float* wt = &f.floats[(a * kw + b) * cin * (depthwise ? mult : cout)];
            float* o = &out.data[(oy * out.w + ox) * cout];
            if (depthwise) {
              for (int64_t c = 0; c < cin; ++c)
                for (int64_t m = 0; m < mult; ++m) o[c * mult + m] += px[c] * wt[c * mult + m];
            } else {
              for (int64_t c = 0; c < cin; ++c)
                for (int64_t k = 0; k < cout; ++k) o[k] += px[c] * wt[c * cout + k];
            }
          }
        }
    std::vector<std::string> fused;
    if (n.attr.contains("fused_ops")) {
      for (const auto& e : n.attr["fused_ops"]["list"].value("s", nlohmann::json::array())) {
        fused.push_back(detector::DecodeBase64(e.get<std::string>()));
      }
    }
    for (const std::string& op : fused) {
      const std::vector<float>& bias = graph_.constants.at(Base(n.inputs[2])).floats;
      for (size_t i = 0; i < out.data.size(); ++i) {
        float& v = out.data[i];
        if (op == "BiasAdd") v += bias[i % cout];
        if (op == "Relu") v = std::max(v, 0.0f);
        if (op == "Relu6") v = std::min(std::max(v, 0.0f), 6.0f);
      }
    }
    return out;
  }

  // TF ResizeBilinear, align_corners and half_pixel_centers false: src = dst * in / out.
  static Nhwc Resize(const Nhwc& x, const Nhwc& size) {
    Nhwc out;
    out.h = static_cast<int64_t>(size.data[0]);
    out.w = static_cast<int64_t>(size.data[1]);
    out.c = x.c;
    out.data.resize(out.h * out.w * out.c);
    const float sy = static_cast<float>(x.h) / out.h, sx = static_cast<float>(x.w) / out.w;
    for (int64_t y = 0; y < out.h; ++y) {
      const float fy = y * sy;
      const int64_t y0 = static_cast<int64_t>(fy), y1 = std::min(y0 + 1, x.h - 1);
      const float dy = fy - y0;
      for (int64_t xx = 0; xx < out.w; ++xx) {
        const float fx = xx * sx;
        const int64_t x0 = static_cast<int64_t>(fx), x1 = std::min(x0 + 1, x.w - 1);
        const float dx = fx - x0;
        for (int64_t k = 0; k < x.c; ++k) {
          const float top = x.At(y0, x0, k) * (1 - dx) + x.At(y0, x1, k) * dx;
          const float bottom = x.At(y1, x0, k) * (1 - dx) + x.At(y1, x1, k) * dx;
          out.At(y, xx, k) = top * (1 - dy) + bottom * dy;
        }
      }
    }
    return out;
  }

  const TfjsGraph& graph_;
  const bool exact_sixth_;
  std::map<std::string, const TfNode*> nodes_;
  std::map<std::string, Nhwc> values_;
};

TEST(CenterNetConverterTest, ConvertedGraphMatchesTfReferenceAtBothOutputs) {
  const std::string dir = captioning_test::BuildDir() + "/models/";
  absl::StatusOr<TfjsGraph> graph = detector::ReadTfjsGraph(dir + "centernet-tfjs/centernet.json");
  ASSERT_TRUE(graph.ok()) << graph.status() << "; " << captioning_test::kSetupHint;
  cv::dnn::Net net = cv::dnn::readNetFromONNX(dir + "centernet.onnx");
  ASSERT_FALSE(net.empty());

  // A smooth random image (blocks of 8 px) in 0..255, as the graph takes it.
  Nhwc input;
  input.h = input.w = 512;
  input.c = 3;
  input.data.resize(512 * 512 * 3);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> uniform(0.0f, 255.0f);
  std::vector<float> blocks(64 * 64 * 3);
  for (float& v : blocks) v = uniform(rng);
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x)
      for (int c = 0; c < 3; ++c) input.At(y, x, c) = blocks[((y / 8) * 64 + x / 8) * 3 + c];
  const int sizes[4] = {1, 3, 512, 512};
  cv::Mat blob(4, sizes, CV_32F);
  float* bp = blob.ptr<float>();
  for (int c = 0; c < 3; ++c)
    for (int y = 0; y < 512; ++y)
      for (int x = 0; x < 512; ++x) bp[(c * 512 + y) * 512 + x] = input.At(y, x, c);

  CenterNetReference reference(*graph, input, /*exact_sixth=*/true);
  net.setInput(blob);
  std::vector<cv::Mat> outs;
  net.forward(outs, std::vector<cv::String>{"tower_0/keypoints", "tower_0/wh"});
  ASSERT_EQ(outs.size(), 2u);
  const char* names[2] = {"tower_0/keypoints", "tower_0/wh"};
  for (int i = 0; i < 2; ++i) {
    const Nhwc& ref = reference.Eval(names[i]);
    ASSERT_EQ(static_cast<int64_t>(outs[i].total()), ref.h * ref.w * ref.c) << names[i];
    const float* got = outs[i].ptr<float>();
    float scale = 0, diff = 0;
    for (size_t k = 0; k < ref.data.size(); ++k) {
      scale = std::max(scale, std::abs(ref.data[k]));
      diff = std::max(diff, std::abs(ref.data[k] - got[k]));
    }
    std::cout << "  " << names[i] << " [1, " << ref.h << ", " << ref.w << ", " << ref.c
              << "]: max |value| " << scale << ", max |diff| " << diff << "\n";
    EXPECT_GT(scale, 1e-3f) << names[i] << " is all zero";
    EXPECT_LT(diff, 1e-3f * scale) << names[i];
  }
}

}  // namespace
