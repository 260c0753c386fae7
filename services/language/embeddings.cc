#include "services/language/embeddings.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <charconv>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"

namespace language {

absl::StatusOr<std::unique_ptr<Embeddings>> Embeddings::Load(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return absl::NotFoundError(absl::StrCat("vectors: cannot open ", path));
  // Read the whole file, then parse in place with std::from_chars (no locale,
  // no per-line allocation): ~10 M values load well under a second.
  std::string text;
  if (std::fseek(f, 0, SEEK_END) == 0) {
    const long size = std::ftell(f);
    if (size > 0) text.resize(static_cast<size_t>(size));
    std::fseek(f, 0, SEEK_SET);
    if (!text.empty() && std::fread(text.data(), 1, text.size(), f) != text.size()) {
      std::fclose(f);
      return absl::DataLossError(absl::StrCat("vectors: error reading ", path));
    }
  }
  std::fclose(f);
  std::unique_ptr<Embeddings> e(new Embeddings());
  const char* p = text.data();
  const char* const end = p + text.size();
  int line_number = 0;
  auto bad = [&](const std::string& what) {
    return absl::InvalidArgumentError(absl::StrCat(path, ":", line_number, ": ", what));
  };
  while (p < end) {
    ++line_number;
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', end - p));
    if (eol == nullptr) eol = end;
    const char* line_end = eol;
    if (line_end > p && line_end[-1] == '\r') --line_end;
    const char* space = static_cast<const char*>(std::memchr(p, ' ', line_end - p));
    if (line_end == p) {
      p = eol + 1;
      continue;
    }
    if (space == nullptr) return bad("a word with no values");
    std::string word(p, space);
    const size_t first_value = e->data_.size();
    int count = 0;
    const char* q = space;
    while (q < line_end) {
      while (q < line_end && *q == ' ') ++q;
      if (q == line_end) break;
      float v = 0;
      auto [next, ec] = std::from_chars(q, line_end, v);
      if (ec != std::errc() || !std::isfinite(v) || (next < line_end && *next != ' ')) {
        return bad("malformed or non-finite value");
      }
      e->data_.push_back(v);
      ++count;
      q = next;
    }
    p = eol + 1;
    if (line_number == 1 && count == 1) {  // word2vec header "<count> <dimension>".
      const float dim = e->data_.back();
      e->data_.resize(first_value);
      if (dim >= 1 && dim < 100000) e->data_.reserve(static_cast<size_t>(dim) * 100000);
      continue;
    }
    if (count == 0) return bad("a word with no values");
    if (e->dimension_ == 0) {
      e->dimension_ = count;
      // Rough row count from the file size, to avoid regrowing.
      const size_t line_bytes = static_cast<size_t>(eol - text.data()) + 1;
      e->data_.reserve(text.size() / std::max<size_t>(line_bytes, 1) * count + count);
    }
    if (count != e->dimension_) {
      return bad(absl::StrCat(count, " values, expected ", e->dimension_));
    }
    if (e->index_.contains(word)) {  // First occurrence wins.
      e->data_.resize(first_value);
      continue;
    }
    e->index_.emplace(word, static_cast<int>(e->words_.size()));
    e->words_.push_back(std::move(word));
  }
  if (e->words_.empty()) return absl::InvalidArgumentError(absl::StrCat(path, ": no vectors"));
  e->data_.shrink_to_fit();
  return e;
}

absl::StatusOr<std::unique_ptr<Embeddings>> Embeddings::FromRows(
    int dimension, const std::vector<std::pair<std::string, std::vector<float>>>& rows) {
  if (dimension <= 0) return absl::InvalidArgumentError("dimension: must be positive");
  std::unique_ptr<Embeddings> e(new Embeddings());
  e->dimension_ = dimension;
  for (const auto& [word, values] : rows) {
    if (static_cast<int>(values.size()) != dimension) {
      return absl::InvalidArgumentError(absl::StrCat("row ", word, ": ", values.size(),
                                                     " values, expected ", dimension));
    }
    if (e->index_.contains(word)) continue;
    e->index_.emplace(word, static_cast<int>(e->words_.size()));
    e->words_.push_back(word);
    e->data_.insert(e->data_.end(), values.begin(), values.end());
  }
  return e;
}

const float* Embeddings::Find(absl::string_view word) const {
  if (word.empty()) return nullptr;
  auto it = index_.find(word);
  if (it == index_.end() && word.find(' ') != absl::string_view::npos) {
    it = index_.find(absl::StrReplaceAll(word, {{" ", "_"}}));
  }
  if (it == index_.end()) return nullptr;
  return data_.data() + static_cast<size_t>(it->second) * dimension_;
}

const float* Embeddings::Lookup(absl::string_view surface, absl::string_view lemma) const {
  if (const float* v = Find(surface); v != nullptr) return v;
  if (lemma != surface) return Find(lemma);
  return nullptr;
}

void Embeddings::ClassVectors(
    const std::vector<common::Token>& tokens,
    std::array<std::vector<float>, common::kNumSemanticClasses>* out) const {
  for (auto& v : *out) v.assign(dimension_, 0.0f);
  for (const common::Token& t : tokens) {
    const float* e = Lookup(t.text, t.lemma);
    if (e == nullptr) continue;
    std::vector<float>& v = (*out)[static_cast<int>(t.semantic_class)];
    for (int k = 0; k < dimension_; ++k) v[k] += e[k];
  }
}

float Embeddings::Similarity(absl::string_view a, absl::string_view b) const {
  const float* x = Find(a);
  const float* y = Find(b);
  if (x == nullptr || y == nullptr) return lexicon::kUnknownSimilarity;
  return Cosine(x, y);
}

float Embeddings::Cosine(const float* a, const float* b) const {
  double dot = 0, na = 0, nb = 0;
  for (int i = 0; i < dimension_; ++i) {
    dot += static_cast<double>(a[i]) * b[i];
    na += static_cast<double>(a[i]) * a[i];
    nb += static_cast<double>(b[i]) * b[i];
  }
  if (na == 0 || nb == 0) return 0;
  return static_cast<float>(dot / std::sqrt(na * nb));
}

absl::StatusOr<std::shared_ptr<const Embeddings>> LoadServiceVectors(const std::string& path,
                                                                     const std::string& flag) {
  if (path == "none") return nullptr;
  std::string file = path;
  if (file.empty()) {
    const char* models = std::getenv("TTR_LANGUAGE_MODELS_DIR");
    file = absl::StrCat(models != nullptr && *models != '\0' ? models : "build/models",
                        "/vectors.txt");
  }
  absl::StatusOr<std::unique_ptr<Embeddings>> loaded = Embeddings::Load(file);
  if (!loaded.ok()) {
    return absl::Status(loaded.status().code(),
                        absl::StrCat("--", flag, ": ", loaded.status().message(),
                                     " (the language service's vectors.txt; \"none\" to go "
                                     "without)"));
  }
  return std::shared_ptr<const Embeddings>(*std::move(loaded));
}

}  // namespace language
