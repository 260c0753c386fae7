// Converts a TF.js graph model into an ONNX graph that OpenCV 4.6 DNN imports: one that
// came from PyTorch -> ONNX -> TF (NanoDet: NCHW data with a Transpose around every NHWC
// op), or a native NHWC TF graph (MobileNetV3 CenterNet: its input becomes NCHW; fused
// Conv+BiasAdd(+Relu/Relu6), depthwise convolutions, hard-swish's Mul/Add/Relu6 and
// squeeze-excite's Mean (GlobalAveragePool) and broadcast Mul).
// Every 4-D tensor's layout is tracked so the Transposes disappear (all 4-D tensors are
// NCHW), shape subgraphs (SparseToDense on empty constants) are constant-folded, zero
// Pads fold into Conv pads, PadV2(-inf)+MaxPool into MaxPool pads, bias Adds into Conv,
// SplitV becomes Split, ResizeBilinear becomes Resize (opset 11, by scale factors).
// Resize scales and spatial flattening ([N, C, -1]) keep the graph usable at input
// sizes other than the one it was exported with (multiples of the largest stride).
// Pure; thread-safe.
//
//   absl::StatusOr<detector::TfjsGraph> graph = detector::ReadTfjsGraph("nanodet.json");
//   absl::StatusOr<detector::ConvertedModel> onnx = detector::ConvertToOnnx(*graph, {});
//   onnx->model.SerializeToString(&bytes);
#ifndef TTR_TOOLS_DETECTOR_TFJS_TO_ONNX_H_
#define TTR_TOOLS_DETECTOR_TFJS_TO_ONNX_H_

#include <map>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "tools/detector/onnx_subset.pb.h"
#include "tools/detector/tfjs_graph.h"

namespace detector {

struct ConvertOptions {
  // ONNX opset written: 11 (NanoDet: half-pixel Resize needs >= 11) or 14 (CenterNet:
  // its hard-swish becomes HardSwish, new in 14). A Relu6 outside hard-swish/-sigmoid is
  // Clip: min/max inputs from 11, attributes before (OpenCV 4.6 reads only attributes).
  int opset = 11;
  std::string producer = "ttr-convert-detector";    // ModelProto.producer_name.
  // Strip this prefix from node names (TF.js graphs put everything under it).
  std::string strip_prefix = "PartitionedCall/";
  // Graph outputs ("node" or "node:k"); empty = the Identity nodes nothing consumes, in
  // name order. CenterNet is cut at tower_0/keypoints and tower_0/wh (its own decoding
  // uses TopKV2/GatherV2, which OpenCV cannot run).
  std::vector<std::string> outputs;
};

struct ConvertedModel {
  ttr::onnx::ModelProto model;          // The ONNX model.
  std::map<std::string, int> op_counts;  // ONNX op type -> nodes written.
};

// Converts the graph; outputs are the Identity nodes nothing consumes, in name order.
// Fails with UNIMPLEMENTED naming the node for an op or layout it cannot map.
absl::StatusOr<ConvertedModel> ConvertToOnnx(const TfjsGraph& graph,
                                             const ConvertOptions& options);

}  // namespace detector

#endif  // TTR_TOOLS_DETECTOR_TFJS_TO_ONNX_H_
