#include "tools/detector/tfjs_graph.h"

#include <cstring>
#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"

namespace detector {

int64_t ConstTensor::NumElements() const {
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  return n;
}

std::string DecodeBase64(const std::string& in) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+' || c == '-') return 62;
    if (c == '/' || c == '_') return 63;
    return -1;
  };
  std::string out;
  int bits = 0;
  uint32_t acc = 0;
  for (char c : in) {
    int v = value(c);
    if (v < 0) continue;  // '=' padding and whitespace
    acc = (acc << 6) | static_cast<uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((acc >> bits) & 0xff));
    }
  }
  return out;
}

float HalfToFloat(uint16_t h) {
  const uint32_t sign = static_cast<uint32_t>(h & 0x8000) << 16;
  uint32_t exponent = (h >> 10) & 0x1f;
  uint32_t mantissa = h & 0x3ff;
  uint32_t bits;
  if (exponent == 0) {
    if (mantissa == 0) {
      bits = sign;
    } else {  // subnormal: normalise
      exponent = 127 - 15 + 1;
      while ((mantissa & 0x400) == 0) {
        mantissa <<= 1;
        --exponent;
      }
      mantissa &= 0x3ff;
      bits = sign | (exponent << 23) | (mantissa << 13);
    }
  } else if (exponent == 0x1f) {
    bits = sign | 0x7f800000u | (mantissa << 13);
  } else {
    bits = sign | ((exponent + 127 - 15) << 23) | (mantissa << 13);
  }
  float f;
  std::memcpy(&f, &bits, sizeof(f));
  return f;
}

std::string TfNode::StringAttr(const std::string& key, const std::string& fallback) const {
  if (!attr.contains(key) || !attr[key].contains("s")) return fallback;
  return DecodeBase64(attr[key]["s"].get<std::string>());
}

std::vector<int64_t> TfNode::IntListAttr(const std::string& key) const {
  std::vector<int64_t> out;
  if (!attr.contains(key) || !attr[key].contains("list") || !attr[key]["list"].contains("i")) {
    return out;
  }
  for (const auto& v : attr[key]["list"]["i"]) {
    out.push_back(v.is_string() ? std::stoll(v.get<std::string>()) : v.get<int64_t>());
  }
  return out;
}

double TfNode::FloatAttr(const std::string& key, double fallback) const {
  if (!attr.contains(key) || !attr[key].contains("f")) return fallback;
  return attr[key]["f"].get<double>();
}

bool TfNode::BoolAttr(const std::string& key, bool fallback) const {
  if (!attr.contains(key) || !attr[key].contains("b")) return fallback;
  return attr[key]["b"].get<bool>();
}

int64_t TfNode::IntAttr(const std::string& key, int64_t fallback) const {
  if (!attr.contains(key) || !attr[key].contains("i")) return fallback;
  const auto& v = attr[key]["i"];
  return v.is_string() ? std::stoll(v.get<std::string>()) : v.get<int64_t>();
}

namespace {

absl::StatusOr<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot open ", path));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace

absl::StatusOr<TfjsGraph> ReadTfjsGraph(const std::string& model_json) {
  absl::StatusOr<std::string> text = ReadFile(model_json);
  if (!text.ok()) return text.status();
  nlohmann::json model = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (model.is_discarded() || !model.is_object() || !model.contains("modelTopology") ||
      !model.contains("weightsManifest")) {
    return absl::InvalidArgumentError(
        absl::StrCat(model_json, ": not a TF.js graph model (modelTopology/weightsManifest)"));
  }
  const std::string dir = model_json.find('/') == std::string::npos
                              ? std::string(".")
                              : model_json.substr(0, model_json.rfind('/'));
  TfjsGraph graph;
  for (const auto& n : model["modelTopology"]["node"]) {
    TfNode node;
    node.name = n.value("name", "");
    node.op = n.value("op", "");
    if (n.contains("input")) {
      for (const auto& i : n["input"]) node.inputs.push_back(i.get<std::string>());
    }
    node.attr = n.contains("attr") ? n["attr"] : nlohmann::json::object();
    graph.nodes.push_back(std::move(node));
  }
  for (const auto& group : model["weightsManifest"]) {
    std::string data;
    for (const auto& p : group["paths"]) {
      absl::StatusOr<std::string> shard = ReadFile(dir + "/" + p.get<std::string>());
      if (!shard.ok()) return shard.status();
      data += *shard;
    }
    size_t offset = 0;
    for (const auto& w : group["weights"]) {
      ConstTensor t;
      for (const auto& d : w["shape"]) t.shape.push_back(d.get<int64_t>());
      const std::string dtype = w.value("dtype", "");
      std::string stored = dtype;
      if (w.contains("quantization")) stored = w["quantization"].value("dtype", "");
      const int64_t n = t.NumElements();
      size_t width = stored == "float16" ? 2 : 4;
      if (stored != "float16" && stored != "float32" && stored != "int32") {
        return absl::InvalidArgumentError(absl::StrCat(model_json, ": weight ",
                                                       w.value("name", ""),
                                                       " has unsupported dtype ", stored));
      }
      if (offset + width * n > data.size()) {
        return absl::InvalidArgumentError(
            absl::StrCat(model_json, ": weight shards are truncated at ", w.value("name", "")));
      }
      const char* p = data.data() + offset;
      if (dtype == "int32") {
        t.is_float = false;
        t.ints.resize(n);
        std::memcpy(t.ints.data(), p, 4 * n);
      } else if (stored == "float16") {
        t.floats.resize(n);
        for (int64_t i = 0; i < n; ++i) {
          uint16_t h;
          std::memcpy(&h, p + 2 * i, 2);
          t.floats[i] = HalfToFloat(h);
        }
      } else if (dtype == "float32") {
        t.floats.resize(n);
        std::memcpy(t.floats.data(), p, 4 * n);
      } else {
        return absl::InvalidArgumentError(absl::StrCat(
            model_json, ": weight ", w.value("name", ""), " has unsupported dtype ", dtype));
      }
      offset += width * n;
      graph.constants[w.value("name", "")] = std::move(t);
    }
    if (offset != data.size()) {
      return absl::InvalidArgumentError(absl::StrCat(model_json, ": weight shards hold ",
                                                     data.size(), " bytes, manifest needs ",
                                                     offset));
    }
  }
  return graph;
}

}  // namespace detector
