// Converts a TF.js graph model that came from PyTorch -> ONNX -> TF (NCHW data with a
// Transpose around every NHWC op) back into an ONNX graph that OpenCV 4.6 DNN imports.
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

#include "absl/status/statusor.h"
#include "tools/detector/onnx_subset.pb.h"
#include "tools/detector/tfjs_graph.h"

namespace detector {

struct ConvertOptions {
  int opset = 11;                                   // ONNX opset written (Resize needs >= 11).
  std::string producer = "ttr-convert-detector";    // ModelProto.producer_name.
  // Strip this prefix from node names (TF.js graphs put everything under it).
  std::string strip_prefix = "PartitionedCall/";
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
