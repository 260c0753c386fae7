// Reads a TensorFlow.js graph model (model.json with a GraphDef in proto3 JSON and a
// weights manifest, plus its .bin shards) into plain C++ values: nodes with their
// inputs and attributes, and every Const as a float or int32 tensor (fp16-quantised
// weights widened to fp32). Used by the offline detector converter and its tests only.
// Pure functions; thread-safe.
#ifndef TTR_TOOLS_DETECTOR_TFJS_GRAPH_H_
#define TTR_TOOLS_DETECTOR_TFJS_GRAPH_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "nlohmann/json.hpp"

namespace detector {

// A constant tensor: exactly one of `floats` / `ints` holds prod(shape) values.
struct ConstTensor {
  std::vector<int64_t> shape;  // [] = scalar.
  bool is_float = true;        // Float (widened from fp16 when quantised) or int32.
  std::vector<float> floats;   // Row-major values when is_float.
  std::vector<int32_t> ints;   // Row-major values otherwise.

  int64_t NumElements() const;
};

// One GraphDef node as TF.js stores it.
struct TfNode {
  std::string name;                 // e.g. "PartitionedCall/convolution".
  std::string op;                   // e.g. "Conv2D".
  std::vector<std::string> inputs;  // "node" or "node:k" for output k.
  nlohmann::json attr;              // The node's "attr" object (proto3 JSON).

  // Attribute accessors; return `fallback` when the attribute is absent.
  std::string StringAttr(const std::string& key, const std::string& fallback = "") const;
  std::vector<int64_t> IntListAttr(const std::string& key) const;
  double FloatAttr(const std::string& key, double fallback) const;
  bool BoolAttr(const std::string& key, bool fallback) const;
  int64_t IntAttr(const std::string& key, int64_t fallback) const;
};

struct TfjsGraph {
  std::vector<TfNode> nodes;                     // In file order.
  std::map<std::string, ConstTensor> constants;  // By node name, from the weights manifest.
};

// Reads `model_json` and the weight shards it names (paths relative to its folder).
// Fails with INVALID_ARGUMENT/NOT_FOUND naming the file when anything is missing,
// truncated or of an unsupported dtype.
absl::StatusOr<TfjsGraph> ReadTfjsGraph(const std::string& model_json);

// IEEE half -> float (exposed for tests).
float HalfToFloat(uint16_t h);

// Decodes standard base64 (TF.js stores string attributes that way).
std::string DecodeBase64(const std::string& in);

}  // namespace detector

#endif  // TTR_TOOLS_DETECTOR_TFJS_GRAPH_H_
