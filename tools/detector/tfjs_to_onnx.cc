#include "tools/detector/tfjs_to_onnx.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <utility>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"
#include "absl/strings/str_join.h"

namespace detector {
namespace {

using ttr::onnx::AttributeProto;
using ttr::onnx::NodeProto;
using ttr::onnx::TensorProto;

// What a TF tensor is during conversion: a folded constant, or a runtime ONNX tensor
// whose axes may be permuted relative to the TF view (TF axis i = ONNX axis perm[i]),
// possibly with a pending constant pad (in ONNX axis order) not yet materialised.
struct Value {
  bool is_const = false;
  ConstTensor constant;
  std::string onnx;               // ONNX tensor name.
  std::vector<int64_t> shape;     // ONNX-layout shape (before any pending pad).
  std::vector<int> perm;          // TF axis i -> ONNX axis perm[i].
  bool has_pad = false;
  std::vector<int64_t> pad_begin, pad_end;  // ONNX axis order.
  float pad_value = 0.0f;
  int conv_node = -1;  // Index of the ONNX Conv that produced it (bias not yet set).
};

std::vector<int> IdentityPerm(size_t rank) {
  std::vector<int> p(rank);
  for (size_t i = 0; i < rank; ++i) p[i] = static_cast<int>(i);
  return p;
}

bool IsIdentity(const std::vector<int>& p) { return p == IdentityPerm(p.size()); }

class Converter {
 public:
  Converter(const TfjsGraph& graph, const ConvertOptions& options)
      : graph_(graph), options_(options) {
    for (size_t i = 0; i < graph.nodes.size(); ++i) {
      by_name_[graph.nodes[i].name] = i;
      for (const std::string& in : graph.nodes[i].inputs) ++uses_[BaseName(in)];
    }
  }

  absl::StatusOr<ConvertedModel> Run() {
    auto* g = result_.model.mutable_graph();
    g->set_name("converted");
    result_.model.set_ir_version(6);
    result_.model.set_producer_name(options_.producer);
    auto* opset = result_.model.add_opset_import();
    opset->set_domain("");
    opset->set_version(options_.opset);
    std::vector<std::string> outputs = options_.outputs;
    if (outputs.empty()) {
      for (const TfNode& n : graph_.nodes) {
        if (n.op == "Identity" && uses_[n.name] == 0) outputs.push_back(n.name);
      }
      std::sort(outputs.begin(), outputs.end());
    }
    for (const std::string& name : outputs) {
      if (!by_name_.count(BaseName(name))) {
        return absl::InvalidArgumentError("requested output " + name + " is not in the graph");
      }
    }
    if (outputs.empty()) return absl::InvalidArgumentError("graph has no Identity outputs");
    for (const std::string& name : outputs) {
      absl::StatusOr<const Value*> v = Eval(name);
      if (!v.ok()) return v.status();
      auto* out = g->add_output();
      out->set_name((*v)->onnx);
      SetType(out, (*v)->shape);
    }
    return std::move(result_);
  }

 private:
  static std::string BaseName(const std::string& input) {
    size_t colon = input.find(':');
    return colon == std::string::npos ? input : input.substr(0, colon);
  }

  std::string OnnxName(const std::string& tf_name) const {
    std::string s = tf_name;
    if (!options_.strip_prefix.empty() && absl::StartsWith(s, options_.strip_prefix)) {
      s = s.substr(options_.strip_prefix.size());
    }
    return absl::StrReplaceAll(s, {{":", "_out"}});
  }

  static void SetType(ttr::onnx::ValueInfoProto* info, const std::vector<int64_t>& shape) {
    auto* t = info->mutable_type()->mutable_tensor_type();
    t->set_elem_type(TensorProto::FLOAT);
    for (int64_t d : shape) t->mutable_shape()->add_dim()->set_dim_value(d);
  }

  NodeProto* AddNode(const std::string& op, const std::vector<std::string>& inputs,
                     const std::string& output, const std::vector<int64_t>& out_shape) {
    NodeProto* node = result_.model.mutable_graph()->add_node();
    node->set_op_type(op);
    node->set_name(output);
    for (const std::string& i : inputs) node->add_input(i);
    node->add_output(output);
    ++result_.op_counts[op];
    auto* info = result_.model.mutable_graph()->add_value_info();
    info->set_name(output);
    SetType(info, out_shape);
    return node;
  }

  static void AddInts(NodeProto* node, const std::string& name, const std::vector<int64_t>& v) {
    AttributeProto* a = node->add_attribute();
    a->set_name(name);
    a->set_type(AttributeProto::INTS);
    for (int64_t x : v) a->add_ints(x);
  }
  static void AddInt(NodeProto* node, const std::string& name, int64_t v) {
    AttributeProto* a = node->add_attribute();
    a->set_name(name);
    a->set_type(AttributeProto::INT);
    a->set_i(v);
  }
  static void AddFloat(NodeProto* node, const std::string& name, float v) {
    AttributeProto* a = node->add_attribute();
    a->set_name(name);
    a->set_type(AttributeProto::FLOAT);
    a->set_f(v);
  }
  static void AddString(NodeProto* node, const std::string& name, const std::string& v) {
    AttributeProto* a = node->add_attribute();
    a->set_name(name);
    a->set_type(AttributeProto::STRING);
    a->set_s(v);
  }

  std::string AddFloatInit(const std::string& name, const std::vector<int64_t>& dims,
                           const std::vector<float>& values) {
    TensorProto* t = result_.model.mutable_graph()->add_initializer();
    t->set_name(name);
    t->set_data_type(TensorProto::FLOAT);
    for (int64_t d : dims) t->add_dims(d);
    t->set_raw_data(std::string(reinterpret_cast<const char*>(values.data()),
                                values.size() * sizeof(float)));
    return name;
  }
  std::string AddInt64Init(const std::string& name, const std::vector<int64_t>& values) {
    TensorProto* t = result_.model.mutable_graph()->add_initializer();
    t->set_name(name);
    t->set_data_type(TensorProto::INT64);
    t->add_dims(static_cast<int64_t>(values.size()));
    t->set_raw_data(std::string(reinterpret_cast<const char*>(values.data()),
                                values.size() * sizeof(int64_t)));
    return name;
  }

  absl::Status Unsupported(const TfNode& n, const std::string& why) {
    return absl::UnimplementedError(absl::StrCat("node ", n.name, " (", n.op, "): ", why));
  }

  // Emits whatever is needed so that `v` has no pending pad.
  absl::StatusOr<Value> Materialise(const Value& v, const std::string& base) {
    if (!v.has_pad) return v;
    Value out = v;
    std::vector<int64_t> pads = v.pad_begin;
    pads.insert(pads.end(), v.pad_end.begin(), v.pad_end.end());
    for (size_t i = 0; i < out.shape.size(); ++i) out.shape[i] += v.pad_begin[i] + v.pad_end[i];
    std::string pads_name = AddInt64Init(base + "/pads", pads);
    std::string value_name = AddFloatInit(base + "/pad_value", {}, {v.pad_value});
    NodeProto* node = AddNode("Pad", {v.onnx, pads_name, value_name}, base + "/pad", out.shape);
    AddString(node, "mode", "constant");
    out.onnx = base + "/pad";
    out.has_pad = false;
    out.conv_node = -1;
    return out;
  }

  // Emits a Transpose so that `v`'s TF view equals ONNX layout permuted by `target`.
  Value ToPerm(const Value& v, const std::vector<int>& target, const std::string& out_name) {
    // ONNX data D has TF view T with T axis i = D axis v.perm[i]. Want new data D' with
    // D' axis target[i] = T axis i, i.e. D' axis j = D axis v.perm[inv_target[j]].
    std::vector<int> inv(target.size());
    for (size_t i = 0; i < target.size(); ++i) inv[target[i]] = static_cast<int>(i);
    std::vector<int64_t> order(target.size()), shape(target.size());
    for (size_t j = 0; j < target.size(); ++j) {
      order[j] = v.perm[inv[j]];
      shape[j] = v.shape[order[j]];
    }
    NodeProto* node = AddNode("Transpose", {v.onnx}, out_name, shape);
    AddInts(node, "perm", order);
    Value out;
    out.onnx = out_name;
    out.shape = shape;
    out.perm = target;
    return out;
  }

  absl::StatusOr<const ConstTensor*> ConstInput(const TfNode& n, size_t i) {
    if (i >= n.inputs.size()) return Unsupported(n, absl::StrCat("missing input ", i));
    absl::StatusOr<const Value*> v = Eval(n.inputs[i]);
    if (!v.ok()) return v.status();
    if (!(*v)->is_const) return Unsupported(n, absl::StrCat("input ", i, " is not constant"));
    return &(*v)->constant;
  }

  static std::vector<int64_t> AsInts(const ConstTensor& t) {
    std::vector<int64_t> out;
    if (t.is_float) {
      for (float f : t.floats) out.push_back(static_cast<int64_t>(f));
    } else {
      for (int32_t i : t.ints) out.push_back(i);
    }
    return out;
  }

  absl::StatusOr<const Value*> Eval(const std::string& input) {
    auto found = values_.find(input);
    if (found != values_.end()) return &found->second;
    const std::string base = BaseName(input);
    auto node_it = by_name_.find(base);
    if (node_it == by_name_.end()) return absl::InvalidArgumentError("unknown tensor " + input);
    if (!in_progress_.insert(base).second) return absl::InvalidArgumentError("cycle at " + base);
    absl::Status s = EvalNode(graph_.nodes[node_it->second]);
    in_progress_.erase(base);
    if (!s.ok()) return s;
    found = values_.find(input);
    if (found == values_.end()) return absl::InvalidArgumentError("no value for " + input);
    return &found->second;
  }

  static bool IsFusedOrDepthwiseConv(const std::string& op) {
    return op == "_FusedConv2D" || op == "FusedDepthwiseConv2dNative" ||
           op == "DepthwiseConv2dNative";
  }

  // An Add of a runtime tensor and a one-element constant (hard-swish's x + 3).
  bool IsScalarAdd(const TfNode& n) {
    if ((n.op != "Add" && n.op != "AddV2") || n.inputs.size() != 2) return false;
    for (size_t i = 0; i < 2; ++i) {
      auto c = graph_.constants.find(BaseName(n.inputs[i]));
      if (c != graph_.constants.end() && c->second.is_float && c->second.NumElements() == 1) {
        return true;
      }
    }
    return false;
  }

  // True when some consumer of `name` is a 4-D op that states data_format NHWC.
  bool FeedsNhwcOp(const std::string& name) const {
    for (const TfNode& c : graph_.nodes) {
      if (c.inputs.empty() || BaseName(c.inputs[0]) != name) continue;
      if (c.attr.contains("data_format") && c.StringAttr("data_format", "") == "NHWC") return true;
    }
    return false;
  }

  // Emits a one-input element-wise node on `x` (pending pad materialised first).
  // With `pool_hw` the output's H and W are 1 (GlobalAveragePool).
  absl::StatusOr<Value> Unary(const std::string& op, const Value& x0, const std::string& name,
                              bool pool_hw = false) {
    auto m = Materialise(x0, name + "/in");
    if (!m.ok()) return m.status();
    Value out = *std::move(m);
    if (pool_hw) out.shape[2] = out.shape[3] = 1;
    std::vector<std::string> inputs = {out.onnx};
    // Relu6. Clip takes min and max as inputs from opset 11 and as attributes before;
    // OpenCV 4.6 reads only the attributes, so a graph with Relu6 is written at opset 10.
    if (op == "Clip" && options_.opset >= 11) {
      inputs.push_back(AddFloatInit(name + "/min", {}, {0.0f}));
      inputs.push_back(AddFloatInit(name + "/max", {}, {6.0f}));
    }
    NodeProto* node = AddNode(op, inputs, name, out.shape);
    if (op == "Clip" && options_.opset < 11) {
      AddFloat(node, "min", 0.0f);
      AddFloat(node, "max", 6.0f);
    }
    out.onnx = name;
    out.conv_node = -1;
    return out;
  }

  // _FusedConv2D / FusedDepthwiseConv2dNative: the bias (input 2) goes on the Conv just
  // written, then the fused activation (Relu, Relu6) follows as its own node.
  absl::Status ApplyFusedOps(const TfNode& n, Value* out) {
    std::vector<std::string> ops;
    if (n.attr.contains("fused_ops") && n.attr["fused_ops"].contains("list")) {
      for (const auto& s : n.attr["fused_ops"]["list"].value("s", nlohmann::json::array())) {
        ops.push_back(DecodeBase64(s.get<std::string>()));
      }
    }
    if (ops.empty()) return absl::OkStatus();  // plain DepthwiseConv2dNative
    if (ops[0] != "BiasAdd" || ops.size() > 2) return Unsupported(n, "fused ops");
    auto bias = ConstInput(n, 2);
    if (!bias.ok()) return bias.status();
    if (!(*bias)->is_float || (*bias)->NumElements() != out->shape[1]) {
      return Unsupported(n, "fused bias size");
    }
    NodeProto* conv = result_.model.mutable_graph()->mutable_node(out->conv_node);
    conv->add_input(AddFloatInit(conv->output(0) + "/bias", {out->shape[1]}, (*bias)->floats));
    out->conv_node = -1;
    if (ops.size() == 1) return absl::OkStatus();
    if (ops[1] != "Relu" && ops[1] != "Relu6") return Unsupported(n, "fused " + ops[1]);
    const std::string act = ops[1] == "Relu" ? "Relu" : "Clip";
    auto v = Unary(act, *out, out->onnx + "/" + ops[1]);
    if (!v.ok()) return v.status();
    *out = *std::move(v);
    return absl::OkStatus();
  }

  const TfNode* NodeOf(const std::string& input) const {
    auto it = by_name_.find(BaseName(input));
    return it == by_name_.end() ? nullptr : &graph_.nodes[it->second];
  }

  // The value of a one-element float constant input, else NaN.
  float ScalarConst(const std::string& input) const {
    auto c = graph_.constants.find(BaseName(input));
    if (c == graph_.constants.end() || !c->second.is_float || c->second.floats.size() != 1) {
      return std::numeric_limits<float>::quiet_NaN();
    }
    return c->second.floats[0];
  }

  // The x of Relu6(x + 3) when `input` is such a node, else "".
  std::string Relu6OfXPlus3(const std::string& input) const {
    const TfNode* r = NodeOf(input);
    if (r == nullptr || r->op != "Relu6" || r->inputs.size() != 1) return "";
    const TfNode* add = NodeOf(r->inputs[0]);
    if (add == nullptr || (add->op != "Add" && add->op != "AddV2") || add->inputs.size() != 2) {
      return "";
    }
    for (int i = 0; i < 2; ++i) {
      if (ScalarConst(add->inputs[i]) == 3.0f) return add->inputs[1 - i];
    }
    return "";
  }

  static bool IsOneSixth(float c) { return std::fabs(6.0f * c - 1.0f) < 1e-3f; }

  // MobileNetV3's hard-swish x * Relu6(x + 3) * (1/6), written Mul(Mul(1/6, x),
  // Relu6(x + 3)), and hard-sigmoid Relu6(x + 3) * (1/6): the TF graph node that is x,
  // and the op ("HardSwish" / "HardSigmoid"), or "" when `n` is neither. OpenCV 4.6
  // runs both as single layers (its ONNX Clip takes no min/max inputs).
  std::pair<std::string, std::string> HardActivation(const TfNode& n) const {
    if (n.op != "Mul" || n.inputs.size() != 2) return {"", ""};
    for (int i = 0; i < 2; ++i) {
      const std::string x = Relu6OfXPlus3(n.inputs[i]);
      if (x.empty()) continue;
      const std::string& other = n.inputs[1 - i];
      if (IsOneSixth(ScalarConst(other))) return {"HardSigmoid", x};
      const TfNode* m = NodeOf(other);
      if (m == nullptr || m->op != "Mul" || m->inputs.size() != 2) continue;
      for (int k = 0; k < 2; ++k) {
        if (BaseName(m->inputs[k]) == BaseName(x) && IsOneSixth(ScalarConst(m->inputs[1 - k]))) {
          return {"HardSwish", x};
        }
      }
    }
    return {"", ""};
  }

  // The MobileNetV3 ops: hard-swish and hard-sigmoid (above), Relu6, Mul (by a scalar, or
  // of two tensors where one may be [N, C, 1, 1], squeeze-excite's scale), Mean over H
  // and W (keep_dims), Add of a scalar.
  absl::StatusOr<Value> EvalMobileNetOp(const TfNode& n, const std::string& name) {
    const auto [hard_op, hard_x] = HardActivation(n);
    if (!hard_op.empty()) {
      auto x = Eval(hard_x);
      if (!x.ok()) return x.status();
      if ((*x)->is_const) return Unsupported(n, "constant input");
      auto v = Unary(hard_op, **x, name);
      if (!v.ok()) return v.status();
      if (hard_op == "HardSigmoid") {  // ONNX's default alpha is 0.2
        NodeProto* node = result_.model.mutable_graph()->mutable_node(
            result_.model.graph().node_size() - 1);
        AddFloat(node, "alpha", 1.0f / 6.0f);
        AddFloat(node, "beta", 0.5f);
      }
      return v;
    }
    auto a = Eval(n.inputs.at(0));
    if (!a.ok()) return a.status();
    if (n.op == "Relu6") return Unary("Clip", **a, name);
    auto b = Eval(n.inputs.at(1));
    if (!b.ok()) return b.status();
    if (n.op == "Mean") {
      if ((*a)->is_const || !(*b)->is_const || !n.BoolAttr("keep_dims", false)) {
        return Unsupported(n, "only a runtime mean with keep_dims");
      }
      std::vector<int64_t> axes = AsInts((*b)->constant);
      std::set<int> onnx_axes;
      for (int64_t ax : axes) onnx_axes.insert((*a)->perm.at(ax < 0 ? ax + 4 : ax));
      if ((*a)->perm.size() != 4 || onnx_axes != std::set<int>{2, 3}) {
        return Unsupported(n, "mean over axes other than H, W");
      }
      return Unary("GlobalAveragePool", **a, name, /*pool_hw=*/true);
    }
    const Value* x = (*a)->is_const ? *b : *a;
    const Value* y = (*a)->is_const ? *a : *b;
    if (x->is_const) return Unsupported(n, "constant inputs");
    auto xm = Materialise(*x, name + "/a");
    if (!xm.ok()) return xm.status();
    Value out = *std::move(xm);
    std::string other;
    if (y->is_const) {
      if (!y->constant.is_float || y->constant.NumElements() != 1) {
        return Unsupported(n, "only a scalar constant operand");
      }
      other = AddFloatInit(name + "/scalar", {}, y->constant.floats);
    } else {
      auto ym = Materialise(*y, name + "/b");
      if (!ym.ok()) return ym.status();
      Value yv = *std::move(ym);
      if (yv.perm != out.perm) yv = ToPerm(yv, out.perm, name + "/b_layout");
      if (yv.shape.size() != out.shape.size()) return Unsupported(n, "rank mismatch");
      // The broadcast operand ([N, C, 1, 1]) first: OpenCV 4.6 gives a Mul of
      // [N, C, 1, 1] and [N, C, H, W] the first operand's shape otherwise (measured).
      int64_t x_size = 1, y_size = 1;
      std::vector<int64_t> full(out.shape.size());
      for (size_t i = 0; i < out.shape.size(); ++i) {
        x_size *= out.shape[i];
        y_size *= yv.shape[i];
        full[i] = std::max(out.shape[i], yv.shape[i]);
      }
      if (y_size < x_size) std::swap(out, yv);
      out.shape = full;
      other = yv.onnx;
    }
    AddNode(n.op == "Mul" ? "Mul" : "Add", {out.onnx, other}, name, out.shape);
    out.onnx = name;
    out.conv_node = -1;
    return out;
  }

  absl::Status EvalNode(const TfNode& n) {
    std::vector<const Value*> in;
    // Runtime inputs are evaluated lazily by each case (so constants fold first).
    auto input = [&](size_t i) -> absl::StatusOr<const Value*> {
      if (i >= n.inputs.size()) return Unsupported(n, absl::StrCat("missing input ", i));
      return Eval(n.inputs[i]);
    };
    const std::string out_name = OnnxName(n.name);
    Value out;
    if (n.op == "Relu6" || n.op == "Mul" || n.op == "Mean" || IsScalarAdd(n)) {
      absl::StatusOr<Value> v = EvalMobileNetOp(n, out_name);
      if (!v.ok()) return v.status();
      out = *std::move(v);
    } else if (n.op == "Const") {
      auto c = graph_.constants.find(n.name);
      if (c == graph_.constants.end()) return Unsupported(n, "constant not in weights manifest");
      out.is_const = true;
      out.constant = c->second;
    } else if (n.op == "Placeholder") {
      out.onnx = out_name;
      if (n.attr.contains("shape") && n.attr["shape"].contains("shape")) {
        for (const auto& d : n.attr["shape"]["shape"]["dim"]) {
          out.shape.push_back(std::stoll(d.value("size", "-1")));
        }
      }
      out.perm = IdentityPerm(out.shape.size());
      if (FeedsNhwcOp(n.name) && out.shape.size() == 4) {
        // A native NHWC graph: the ONNX input is NCHW (what blobFromImage makes), seen
        // by the TF ops through the permutation.
        out.shape = {out.shape[0], out.shape[3], out.shape[1], out.shape[2]};
        out.perm = {0, 2, 3, 1};
      }
      auto* info = result_.model.mutable_graph()->add_input();
      info->set_name(out_name);
      SetType(info, out.shape);
    } else if (n.op == "SparseToDense") {
      auto so1 = ConstInput(n, 0);
      if (!so1.ok()) return so1.status();
      const ConstTensor* indices = *std::move(so1);
      auto so2 = ConstInput(n, 1);
      if (!so2.ok()) return so2.status();
      const ConstTensor* shape = *std::move(so2);
      auto so3 = ConstInput(n, 2);
      if (!so3.ok()) return so3.status();
      const ConstTensor* vals = *std::move(so3);
      auto so4 = ConstInput(n, 3);
      if (!so4.ok()) return so4.status();
      const ConstTensor* deflt = *std::move(so4);
      std::vector<int64_t> dims = AsInts(*shape);
      if (dims.size() != 1) return Unsupported(n, "only 1-D SparseToDense folds");
      out.is_const = true;
      out.constant.is_float = deflt->is_float;
      out.constant.shape = dims;
      std::vector<int64_t> idx = AsInts(*indices);
      if (deflt->is_float) {
        out.constant.floats.assign(dims[0], deflt->floats.empty() ? 0.f : deflt->floats[0]);
      } else {
        out.constant.ints.assign(dims[0], deflt->ints.empty() ? 0 : deflt->ints[0]);
      }
      for (size_t k = 0; k < idx.size(); ++k) {
        if (idx[k] < 0 || idx[k] >= dims[0]) return Unsupported(n, "index out of range");
        size_t vk = vals->NumElements() == 1 ? 0 : k;
        if (deflt->is_float) {
          out.constant.floats[idx[k]] = vals->floats.at(vk);
        } else {
          out.constant.ints[idx[k]] = vals->ints.at(vk);
        }
      }
    } else if (n.op == "Add" || n.op == "AddV2") {
      auto so5 = input(0);
      if (!so5.ok()) return so5.status();
      const Value* a = *std::move(so5);
      auto so6 = input(1);
      if (!so6.ok()) return so6.status();
      const Value* b = *std::move(so6);
      if (a->is_const && b->is_const) {
        if (a->constant.is_float != b->constant.is_float ||
            a->constant.NumElements() != b->constant.NumElements()) {
          return Unsupported(n, "constant add needs equal shapes");
        }
        out.is_const = true;
        out.constant = a->constant;
        for (size_t i = 0; i < out.constant.floats.size(); ++i) {
          out.constant.floats[i] += b->constant.floats[i];
        }
        for (size_t i = 0; i < out.constant.ints.size(); ++i) {
          out.constant.ints[i] += b->constant.ints[i];
        }
      } else if (a->is_const || b->is_const) {
        const Value* x = a->is_const ? b : a;
        const ConstTensor& bias = a->is_const ? a->constant : b->constant;
        // A bias over the TF view's last axis; fold into the Conv that made x.
        const int channel_axis = x->perm.empty() ? -1 : x->perm.back();
        if (x->conv_node < 0 || uses_[BaseName(n.inputs[a->is_const ? 1 : 0])] != 1 ||
            channel_axis != 1 || !bias.is_float || bias.NumElements() != x->shape[1]) {
          return Unsupported(n, "constant add that is not a Conv bias");
        }
        NodeProto* conv = result_.model.mutable_graph()->mutable_node(x->conv_node);
        conv->add_input(AddFloatInit(conv->output(0) + "/bias", {x->shape[1]}, bias.floats));
        out = *x;
        out.conv_node = -1;
      } else {
        auto so7 = Materialise(*a, out_name + "/a");
        if (!so7.ok()) return so7.status();
        Value x = *std::move(so7);
        auto so8 = Materialise(*b, out_name + "/b");
        if (!so8.ok()) return so8.status();
        Value y = *std::move(so8);
        if (x.perm != y.perm) y = ToPerm(y, x.perm, out_name + "/b_layout");
        if (x.shape != y.shape) return Unsupported(n, "broadcasting add");
        AddNode("Add", {x.onnx, y.onnx}, out_name, x.shape);
        out = x;
        out.onnx = out_name;
        out.conv_node = -1;
      }
    } else if (n.op == "Transpose") {
      auto so9 = input(0);
      if (!so9.ok()) return so9.status();
      const Value* x = *std::move(so9);
      auto so10 = ConstInput(n, 1);
      if (!so10.ok()) return so10.status();
      const ConstTensor* p = *std::move(so10);
      if (x->is_const) return Unsupported(n, "constant transpose");
      std::vector<int64_t> perm = AsInts(*p);
      if (perm.size() != x->perm.size()) return Unsupported(n, "rank mismatch");
      out = *x;
      for (size_t i = 0; i < perm.size(); ++i) out.perm[i] = x->perm[perm[i]];
      // A Conv output seen through a Transpose may still take its bias.
    } else if (n.op == "Pad" || n.op == "PadV2") {
      auto so11 = input(0);
      if (!so11.ok()) return so11.status();
      const Value* x = *std::move(so11);
      auto so12 = ConstInput(n, 1);
      if (!so12.ok()) return so12.status();
      const ConstTensor* p = *std::move(so12);
      float value = 0.f;
      if (n.op == "PadV2") {
        auto so13 = ConstInput(n, 2);
        if (!so13.ok()) return so13.status();
        const ConstTensor* c = *std::move(so13);
        if (!c->is_float || c->floats.size() != 1) return Unsupported(n, "pad value");
        value = c->floats[0];
      }
      std::vector<int64_t> pads = AsInts(*p);
      if (x->is_const || pads.size() != 2 * x->perm.size()) return Unsupported(n, "pad shape");
      auto so14 = Materialise(*x, out_name + "/in");
      if (!so14.ok()) return so14.status();
      out = *std::move(so14);
      out.has_pad = true;
      out.pad_value = value;
      out.pad_begin.assign(x->perm.size(), 0);
      out.pad_end.assign(x->perm.size(), 0);
      for (size_t i = 0; i < x->perm.size(); ++i) {
        out.pad_begin[x->perm[i]] = pads[2 * i];
        out.pad_end[x->perm[i]] = pads[2 * i + 1];
      }
      out.conv_node = -1;
    } else if (n.op == "Conv2D" || n.op == "MaxPool" || IsFusedOrDepthwiseConv(n.op)) {
      const bool is_conv = n.op != "MaxPool";
      const bool depthwise = absl::StrContains(n.op, "Depthwise");
      auto so15 = input(0);
      if (!so15.ok()) return so15.status();
      const Value* x = *std::move(so15);
      const std::string format = n.StringAttr("data_format", "NHWC");
      const std::vector<int> want = format == "NHWC" ? std::vector<int>{0, 2, 3, 1}
                                                     : std::vector<int>{0, 1, 2, 3};
      if (x->is_const || x->perm != want) return Unsupported(n, "input layout");
      const int hi = format == "NHWC" ? 1 : 2;
      std::vector<int64_t> strides = n.IntListAttr("strides");
      std::vector<int64_t> dil = n.IntListAttr("dilations");
      if (dil.empty()) dil = {1, 1, 1, 1};
      int64_t kh, kw, cout;
      const ConstTensor* filter = nullptr;
      if (is_conv) {
        auto so16 = ConstInput(n, 1);
        if (!so16.ok()) return so16.status();
        filter = *std::move(so16);
        if (filter->shape.size() != 4) return Unsupported(n, "filter rank");
        kh = filter->shape[0];
        kw = filter->shape[1];
        // Depthwise [kh, kw, cin, mult]: output channel c * mult + m, one group per input.
        cout = depthwise ? filter->shape[2] * filter->shape[3] : filter->shape[3];
      } else {
        std::vector<int64_t> k = n.IntListAttr("ksize");
        kh = k.at(hi);
        kw = k.at(hi + 1);
        cout = x->shape[1];
      }
      std::vector<int64_t> pads = {0, 0, 0, 0};  // ONNX order: top, left, bottom, right
      if (x->has_pad) {
        if (x->pad_begin[0] || x->pad_end[0] || x->pad_begin[1] || x->pad_end[1]) {
          return Unsupported(n, "padding over batch or channels");
        }
        const bool ok_value = is_conv ? x->pad_value == 0.f
                                               : x->pad_value <= -1e30f;
        if (!ok_value) return Unsupported(n, "pad value does not fold");
        pads = {x->pad_begin[2], x->pad_begin[3], x->pad_end[2], x->pad_end[3]};
      }
      const int64_t sh = strides.at(hi), sw = strides.at(hi + 1);
      const int64_t dh = dil.at(hi), dw = dil.at(hi + 1);
      const int64_t h = x->shape[2], w = x->shape[3];
      const std::string padding = n.StringAttr("padding", "VALID");
      if (padding == "SAME") {
        const int64_t oh = (h + sh - 1) / sh, ow = (w + sw - 1) / sw;
        const int64_t ph = std::max<int64_t>(0, (oh - 1) * sh + (kh - 1) * dh + 1 - h);
        const int64_t pw = std::max<int64_t>(0, (ow - 1) * sw + (kw - 1) * dw + 1 - w);
        pads = {pads[0] + ph / 2, pads[1] + pw / 2, pads[2] + ph - ph / 2, pads[3] + pw - pw / 2};
      } else if (padding != "VALID") {
        return Unsupported(n, "padding " + padding);
      }
      const int64_t oh = (h + pads[0] + pads[2] - dh * (kh - 1) - 1) / sh + 1;
      const int64_t ow = (w + pads[1] + pads[3] - dw * (kw - 1) - 1) / sw + 1;
      out.onnx = out_name;
      out.shape = {x->shape[0], cout, oh, ow};
      out.perm = want;
      if (is_conv) {
        // A depthwise filter read as [kh, kw, 1, cin * mult] has the same memory order.
        const int64_t cin_g = depthwise ? 1 : filter->shape[2];
        if (cin_g <= 0 || x->shape[1] % cin_g != 0) return Unsupported(n, "channel groups");
        const int64_t group = x->shape[1] / cin_g;
        std::vector<float> oihw(filter->floats.size());
        for (int64_t a = 0; a < kh; ++a)
          for (int64_t b = 0; b < kw; ++b)
            for (int64_t c = 0; c < cin_g; ++c)
              for (int64_t o = 0; o < cout; ++o)
                oihw[((o * cin_g + c) * kh + a) * kw + b] =
                    filter->floats[((a * kw + b) * cin_g + c) * cout + o];
        std::string wname = AddFloatInit(out_name + "/weight", {cout, cin_g, kh, kw}, oihw);
        NodeProto* node = AddNode("Conv", {x->onnx, wname}, out_name, out.shape);
        AddInts(node, "kernel_shape", {kh, kw});
        AddInts(node, "strides", {sh, sw});
        AddInts(node, "dilations", {dh, dw});
        AddInts(node, "pads", pads);
        AddInt(node, "group", group);
        out.conv_node = result_.model.graph().node_size() - 1;
        if (IsFusedOrDepthwiseConv(n.op)) {
          absl::Status fused = ApplyFusedOps(n, &out);
          if (!fused.ok()) return fused;
        }
      } else {
        NodeProto* node = AddNode("MaxPool", {x->onnx}, out_name, out.shape);
        AddInts(node, "kernel_shape", {kh, kw});
        AddInts(node, "strides", {sh, sw});
        AddInts(node, "pads", pads);
      }
    } else if (n.op == "LeakyRelu" || n.op == "Sigmoid" || n.op == "Relu") {
      auto so17 = input(0);
      if (!so17.ok()) return so17.status();
      const Value* x0 = *std::move(so17);
      if (x0->is_const) return Unsupported(n, "constant input");
      auto so18 = Materialise(*x0, out_name + "/in");
      if (!so18.ok()) return so18.status();
      Value x = *std::move(so18);
      const std::string op = n.op;
      NodeProto* node = AddNode(op, {x.onnx}, out_name, x.shape);
      if (op == "LeakyRelu") AddFloat(node, "alpha", static_cast<float>(n.FloatAttr("alpha", 0.2)));
      out = x;
      out.onnx = out_name;
      out.conv_node = -1;
    } else if (n.op == "ConcatV2") {
      const size_t count = n.inputs.size() - 1;
      auto so19 = ConstInput(n, count);
      if (!so19.ok()) return so19.status();
      const ConstTensor* axis_t = *std::move(so19);
      std::vector<Value> parts;
      for (size_t i = 0; i < count; ++i) {
        auto so20 = input(i);
        if (!so20.ok()) return so20.status();
        const Value* v = *std::move(so20);
        if (v->is_const) return Unsupported(n, "constant concat input");
        auto so21 = Materialise(*v, absl::StrCat(out_name, "/in", i));
        if (!so21.ok()) return so21.status();
        Value m = *std::move(so21);
        if (!parts.empty() && m.perm != parts[0].perm) {
          m = ToPerm(m, parts[0].perm, absl::StrCat(out_name, "/layout", i));
        }
        parts.push_back(std::move(m));
      }
      int64_t axis = AsInts(*axis_t).at(0);
      if (axis < 0) axis += static_cast<int64_t>(parts[0].perm.size());
      const int onnx_axis = parts[0].perm.at(axis);
      out = parts[0];
      out.onnx = out_name;
      out.conv_node = -1;
      out.shape[onnx_axis] = 0;
      std::vector<std::string> names;
      for (const Value& p : parts) {
        out.shape[onnx_axis] += p.shape[onnx_axis];
        names.push_back(p.onnx);
      }
      NodeProto* node = AddNode("Concat", names, out_name, out.shape);
      AddInt(node, "axis", onnx_axis);
    } else if (n.op == "ResizeBilinear") {
      auto so22 = input(0);
      if (!so22.ok()) return so22.status();
      const Value* x0 = *std::move(so22);
      auto so23 = ConstInput(n, 1);
      if (!so23.ok()) return so23.status();
      const ConstTensor* size = *std::move(so23);
      if (x0->is_const || x0->perm != std::vector<int>{0, 2, 3, 1}) {
        return Unsupported(n, "input layout");
      }
      auto so24 = Materialise(*x0, out_name + "/in");
      if (!so24.ok()) return so24.status();
      Value x = *std::move(so24);
      std::vector<int64_t> hw = AsInts(*size);
      out = x;
      out.onnx = out_name;
      out.conv_node = -1;
      out.shape = {x.shape[0], x.shape[1], hw.at(0), hw.at(1)};
      // Scales rather than fixed sizes, so the graph runs at other input sizes too.
      const bool half = n.BoolAttr("half_pixel_centers", false);
      const bool corners = n.BoolAttr("align_corners", false);
      if (options_.opset < 11 && (half || corners)) {
        return Unsupported(n, "half-pixel or corner-aligned resize needs opset 11");
      }
      std::vector<std::string> resize_inputs = {x.onnx};
      if (options_.opset >= 11) resize_inputs.push_back(AddFloatInit(out_name + "/roi", {0}, {}));
      resize_inputs.push_back(AddFloatInit(
          out_name + "/scales", {4},
          {1.0f, 1.0f, static_cast<float>(hw.at(0)) / static_cast<float>(x.shape[2]),
           static_cast<float>(hw.at(1)) / static_cast<float>(x.shape[3])}));
      NodeProto* node = AddNode("Resize", resize_inputs, out_name, out.shape);
      AddString(node, "mode", "linear");
      if (options_.opset >= 11) {  // opset 10's Resize is asymmetric, with no attribute
        AddString(node, "coordinate_transformation_mode",
                  corners ? "align_corners" : (half ? "half_pixel" : "asymmetric"));
      }
    } else if (n.op == "SplitV") {
      auto so25 = input(0);
      if (!so25.ok()) return so25.status();
      const Value* x0 = *std::move(so25);
      auto so26 = ConstInput(n, 1);
      if (!so26.ok()) return so26.status();
      const ConstTensor* sizes_t = *std::move(so26);
      auto so27 = ConstInput(n, 2);
      if (!so27.ok()) return so27.status();
      const ConstTensor* dim_t = *std::move(so27);
      if (x0->is_const) return Unsupported(n, "constant input");
      auto so28 = Materialise(*x0, out_name + "/in");
      if (!so28.ok()) return so28.status();
      Value x = *std::move(so28);
      std::vector<int64_t> sizes = AsInts(*sizes_t);
      int64_t dim = AsInts(*dim_t).at(0);
      if (dim < 0) dim += static_cast<int64_t>(x.perm.size());
      const int axis = x.perm.at(dim);
      int64_t known = 0, unknown = -1;
      for (size_t i = 0; i < sizes.size(); ++i) {
        if (sizes[i] < 0) unknown = static_cast<int64_t>(i); else known += sizes[i];
      }
      if (unknown >= 0) sizes[unknown] = x.shape[axis] - known;
      NodeProto* node = result_.model.mutable_graph()->add_node();
      node->set_op_type("Split");
      node->set_name(out_name);
      node->add_input(x.onnx);
      ++result_.op_counts["Split"];
      AddInt(node, "axis", axis);
      AddInts(node, "split", sizes);
      for (size_t i = 0; i < sizes.size(); ++i) {
        Value part = x;
        part.conv_node = -1;
        part.onnx = i == 0 ? out_name : absl::StrCat(out_name, "_out", i);
        part.shape[axis] = sizes[i];
        node->add_output(part.onnx);
        auto* info = result_.model.mutable_graph()->add_value_info();
        info->set_name(part.onnx);
        SetType(info, part.shape);
        values_[i == 0 ? n.name : absl::StrCat(n.name, ":", i)] = part;
      }
      if (!values_.count(n.name + ":0")) values_[n.name + ":0"] = values_[n.name];
      return absl::OkStatus();
    } else if (n.op == "Reshape") {
      auto so29 = input(0);
      if (!so29.ok()) return so29.status();
      const Value* x0 = *std::move(so29);
      auto so30 = ConstInput(n, 1);
      if (!so30.ok()) return so30.status();
      const ConstTensor* shape_t = *std::move(so30);
      if (x0->is_const) return Unsupported(n, "constant input");
      auto so31 = Materialise(*x0, out_name + "/in");
      if (!so31.ok()) return so31.status();
      Value x = *std::move(so31);
      if (!IsIdentity(x.perm)) x = ToPerm(x, IdentityPerm(x.perm.size()), out_name + "/layout");
      std::vector<int64_t> shape = AsInts(*shape_t);
      int64_t total = 1, known = 1;
      for (int64_t d : x.shape) total *= d;
      for (int64_t d : shape) if (d > 0) known *= d;
      for (int64_t& d : shape) if (d < 0) d = total / known;
      // Flattening NCHW's spatial axes: write [N, C, -1] so other input sizes work.
      std::vector<int64_t> written = shape;
      if (x.shape.size() == 4 && shape.size() == 3 && shape[0] == x.shape[0] &&
          shape[1] == x.shape[1] && shape[2] == x.shape[2] * x.shape[3]) {
        written[2] = -1;
      }
      std::string shape_name = AddInt64Init(out_name + "/shape", written);
      AddNode("Reshape", {x.onnx, shape_name}, out_name, shape);
      out.onnx = out_name;
      out.shape = shape;
      out.perm = IdentityPerm(shape.size());
    } else if (n.op == "Identity") {
      auto so32 = input(0);
      if (!so32.ok()) return so32.status();
      const Value* x0 = *std::move(so32);
      if (x0->is_const) {
        out = *x0;
      } else {
        auto so33 = Materialise(*x0, out_name + "/in");
        if (!so33.ok()) return so33.status();
        Value x = *std::move(so33);
        // Always a real node, so the graph output carries this node's name.
        out = ToPerm(x, IdentityPerm(x.perm.size()), out_name);
      }
    } else {
      return Unsupported(n, "op not supported");
    }
    values_[n.name] = out;
    values_[n.name + ":0"] = out;
    return absl::OkStatus();
  }

  const TfjsGraph& graph_;
  const ConvertOptions& options_;
  std::map<std::string, size_t> by_name_;
  std::map<std::string, int> uses_;
  std::map<std::string, Value> values_;
  std::set<std::string> in_progress_;
  ConvertedModel result_;
};

}  // namespace

absl::StatusOr<ConvertedModel> ConvertToOnnx(const TfjsGraph& graph,
                                             const ConvertOptions& options) {
  return Converter(graph, options).Run();
}

}  // namespace detector
