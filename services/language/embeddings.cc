#include "services/language/embeddings.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"

namespace language {

absl::StatusOr<std::unique_ptr<Embeddings>> Embeddings::Load(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "r");
  if (f == nullptr) return absl::NotFoundError(absl::StrCat("vectors: cannot open ", path));
  std::unique_ptr<Embeddings> e(new Embeddings());
  char* line = nullptr;
  size_t cap = 0;
  ssize_t len;
  int line_number = 0;
  absl::Status status;
  while ((len = getline(&line, &cap, f)) > 0) {
    ++line_number;
    char* p = line;
    char* end = line + len;
    while (end > p && (end[-1] == '\n' || end[-1] == '\r')) *--end = '\0';
    if (end == p) continue;
    char* space = std::strchr(p, ' ');
    if (space == nullptr) {
      status = absl::InvalidArgumentError(
          absl::StrCat(path, ":", line_number, ": a word with no values"));
      break;
    }
    std::string word(p, space);
    p = space + 1;
    const size_t first_value = e->data_.size();
    int count = 0;
    bool bad = false;
    while (*p != '\0') {
      char* next = nullptr;
      float v = std::strtof(p, &next);
      if (next == p) {
        bad = *p != ' ';
        if (bad) break;
        ++p;
        continue;
      }
      if (!std::isfinite(v)) {
        bad = true;
        break;
      }
      e->data_.push_back(v);
      ++count;
      p = next;
    }
    if (line_number == 1 && count == 1 && !bad) {
      // word2vec header "<count> <dimension>".
      e->data_.resize(first_value);
      continue;
    }
    if (bad || count == 0) {
      status = absl::InvalidArgumentError(
          absl::StrCat(path, ":", line_number, ": malformed or non-finite value"));
      break;
    }
    if (e->dimension_ == 0) e->dimension_ = count;
    if (count != e->dimension_) {
      status = absl::InvalidArgumentError(absl::StrCat(path, ":", line_number, ": ", count,
                                                       " values, expected ", e->dimension_));
      break;
    }
    if (e->index_.contains(word)) {  // First occurrence wins.
      e->data_.resize(first_value);
      continue;
    }
    e->index_.emplace(word, static_cast<int>(e->words_.size()));
    e->words_.push_back(std::move(word));
  }
  std::free(line);
  std::fclose(f);
  if (!status.ok()) return status;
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

}  // namespace language
