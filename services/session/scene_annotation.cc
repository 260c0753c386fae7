#include "services/session/scene_annotation.h"

#include <algorithm>
#include <vector>

#include "absl/container/flat_hash_set.h"
#include "common/metrics.h"
#include "common/status_macros.h"
#include "services/session/turn.h"

namespace session {
namespace {

// Annotations by phrase text; the phrases live on the turn's arena.
using AnnotationsByText = absl::flat_hash_map<absl::string_view, ttr::v1::AnnotatedPhrase*>;

// Adds an Annotate call's phrases to `by_text`, keyed by the request's strings.
absl::Status CollectAnnotations(const ttr::v1::AnnotateRequest& request,
                                ttr::v1::AnnotateResponse& response, AnnotationsByText* by_text) {
  if (response.phrases_size() != request.phrases_size()) {
    return absl::InternalError(absl::StrCat("language.Annotate: returned ", response.phrases_size(),
                                            " phrases for ", request.phrases_size()));
  }
  for (int i = 0; i < request.phrases_size(); ++i) {
    (*by_text)[request.phrases(i)] = response.mutable_phrases(i);
  }
  return absl::OkStatus();
}

void StartAnnotate(const Backends* backends, PendingAnnotate* call) {
  call->Start(backends->language.get(), &LanguageBackend::Annotate);
}

}  // namespace

// Annotations on the turn's arena (`by_text`: ours to move) and those the
// session's cache holds (`cached`: shared, copied).
struct SceneAnnotator::Annotations {
  AnnotationsByText by_text;
  absl::flat_hash_map<absl::string_view, std::shared_ptr<const ttr::v1::AnnotatedPhrase>> cached;
};

SceneAnnotator::SceneAnnotator(const AnnotationCacheOptions& cache, int max_regions,
                               const Backends* backends, common::Clock* clock,
                               common::MetricRegistry* metrics)
    : max_regions_(max_regions),
      backends_(backends),
      cache_(cache, clock),
      cache_counters_("session_annotation", metrics) {}

std::shared_ptr<const ttr::v1::AnnotatedPhrase> SceneAnnotator::Cached(absl::string_view text) {
  std::shared_ptr<const ttr::v1::AnnotatedPhrase> hit = cache_.Get(text);
  cache_counters_.Record(hit != nullptr);
  return hit;
}

void SceneAnnotator::Start(const ttr::v1::Scene& scene, Turn& t) {
  t.scene = std::make_unique<SceneWork>();
  if (!scene.has_regions()) {  // An image: the captioning service makes the regions.
    t.scene->caption = std::make_unique<PendingCaption>("captioning.Caption", t.deadline, &t.arena);
    ttr::v1::CaptionRequest& caption = t.scene->caption->request();
    *caption.mutable_scene() = scene;
    caption.set_max_regions(max_regions_);
    t.scene->caption->Start(backends_->captioning.get(), &CaptioningBackend::Caption);
    return;
  }
  // Regions from the robot's own captioner need no captioning (DESIGN.md 2).
  if (scene.regions().regions_size() == 0) return;
  // The captions as sent, each distinct one once; FillGroundRequest annotates
  // whatever this misses (captions past the batch limit, a rephrased description).
  std::vector<absl::string_view> texts;
  absl::flat_hash_set<absl::string_view> seen;
  auto want = [&](absl::string_view text) {
    if (text.empty() || !seen.insert(text).second) return;
    std::shared_ptr<const ttr::v1::AnnotatedPhrase> hit = Cached(text);
    if (hit != nullptr) {
      t.scene->cached.emplace(std::string(text), std::move(hit));
    } else if (texts.size() < static_cast<size_t>(kMaxPhrasesPerAnnotate)) {
      texts.push_back(text);
    }
  };
  // An Observe already knows the description (an Instruct learns it from the parse).
  want(t.s.description());
  for (const ttr::v1::Region& r : scene.regions().regions()) want(r.caption());
  if (texts.empty()) return;  // Everything was cached.
  const size_t calls = texts.size() > static_cast<size_t>(kSplitAnnotateOver) ? kEarlyAnnotateCalls : 1;
  const size_t per_call = (texts.size() + calls - 1) / calls;
  for (size_t from = 0; from < texts.size(); from += per_call) {
    auto call = std::make_unique<PendingAnnotate>("language.Annotate", t.deadline, &t.arena);
    ttr::v1::AnnotateRequest& annotate = call->request();
    for (size_t i = from; i < std::min(texts.size(), from + per_call); ++i) {
      annotate.add_phrases(texts[i].data(), texts[i].size());
    }
    StartAnnotate(backends_, call.get());
    t.scene->annotations.push_back(std::move(call));
  }
}

absl::Status SceneAnnotator::TakeRegions(const ttr::v1::Scene& scene, Turn& t) {
  if (t.scene->caption == nullptr) {  // The robot sent regions (at most max_regions kept).
    auto* regions = t.s.mutable_scene_regions()->mutable_regions();
    const auto& given = scene.regions().regions();
    const int keep = max_regions_ > 0 ? std::min(max_regions_, given.size()) : given.size();
    regions->Clear();
    regions->Reserve(keep);
    for (int i = 0; i < keep; ++i) *regions->Add() = given[i];
    if (scene.has_image_size()) {
      *t.s.mutable_image_size() = scene.image_size();
    } else {
      t.s.clear_image_size();
    }
    return absl::OkStatus();
  }
  TTR_RETURN_IF_ERROR(t.scene->caption->Wait());
  ttr::v1::CaptionResponse& response = t.scene->caption->response();
  t.s.mutable_scene_regions()->mutable_regions()->Swap(response.mutable_regions());
  if (response.has_image_size()) {
    *t.s.mutable_image_size() = response.image_size();
  } else if (scene.has_image_size()) {
    *t.s.mutable_image_size() = scene.image_size();
  } else {
    t.s.clear_image_size();
  }
  return absl::OkStatus();
}

absl::Status SceneAnnotator::Collect(Turn& t, Annotations* a) {
  const ttr::v1::StoredSession& s = t.s;
  // The scene's captions annotated when the scene arrived, then the description
  // and whatever those miss, in batches of at most kMaxPhrasesPerAnnotate. The
  // missing batches go out before the early one is waited for, so the
  // description (known only after the parse) overlaps the captions' annotation.
  std::vector<std::unique_ptr<PendingAnnotate>> early;
  if (t.scene != nullptr) early = std::move(t.scene->annotations);
  if (t.description != nullptr && t.description->text() == s.description()) {
    a->by_text.emplace(s.description(), t.description);
  }
  if (t.scene != nullptr) a->cached.insert(t.scene->cached.begin(), t.scene->cached.end());
  for (const auto& call : early) {
    for (const std::string& text : call->request().phrases()) a->by_text.emplace(text, nullptr);
  }
  std::vector<absl::string_view> missing;
  auto need = [&](absl::string_view text) {
    if (a->by_text.contains(text) || a->cached.contains(text)) return;
    std::shared_ptr<const ttr::v1::AnnotatedPhrase> hit = Cached(text);
    if (hit != nullptr) {
      a->cached.emplace(text, std::move(hit));
    } else {
      a->by_text.emplace(text, nullptr);
      missing.push_back(text);
    }
  };
  need(s.description());
  for (const ttr::v1::Region& r : s.scene_regions().regions()) need(r.caption());
  std::vector<std::unique_ptr<PendingAnnotate>> batches;
  for (size_t from = 0; from < missing.size(); from += kMaxPhrasesPerAnnotate) {
    batches.push_back(std::make_unique<PendingAnnotate>("language.Annotate", t.deadline, &t.arena));
    ttr::v1::AnnotateRequest& annotate = batches.back()->request();
    for (size_t i = from; i < std::min(missing.size(), from + kMaxPhrasesPerAnnotate); ++i) {
      annotate.add_phrases(missing[i].data(), missing[i].size());
    }
    StartAnnotate(backends_, batches.back().get());
  }
  for (auto& call : early) batches.push_back(std::move(call));
  for (const auto& batch : batches) {
    TTR_RETURN_IF_ERROR(batch->Wait());
    TTR_RETURN_IF_ERROR(CollectAnnotations(batch->request(), batch->response(), &a->by_text));
    for (int i = 0; i < batch->request().phrases_size(); ++i) {
      cache_.Put(batch->request().phrases(i), batch->response().phrases(i));
    }
  }
  return absl::OkStatus();
}

absl::Status SceneAnnotator::FillGroundRequest(Turn& t, ttr::v1::GroundRequest* ground) {
  Annotations a;
  TTR_RETURN_IF_ERROR(Collect(t, &a));
  // A cached annotation is copied; one of the turn's moves (a swap within the
  // arena) into its first use and is copied from there into any later one (two
  // regions with the same caption).
  absl::flat_hash_set<absl::string_view> moved;
  auto take = [&](absl::string_view text, ttr::v1::AnnotatedPhrase* into) {
    if (auto it = a.cached.find(text); it != a.cached.end()) {
      *into = *it->second;
      return;
    }
    ttr::v1::AnnotatedPhrase*& from = a.by_text[text];
    if (moved.insert(text).second) {
      into->Swap(from);
    } else {
      *into = *from;
    }
    from = into;
  };
  const ttr::v1::StoredSession& s = t.s;
  const auto& regions = s.scene_regions().regions();
  take(s.description(), ground->mutable_argument());
  for (int i = 0; i < regions.size(); ++i) {
    ttr::v1::AnnotatedRegion* r = ground->add_regions();
    *r->mutable_region() = regions[i];
    take(regions[i].caption(), r->mutable_caption());
  }
  if (s.has_image_size()) *ground->mutable_image_size() = s.image_size();
  return absl::OkStatus();
}

}  // namespace session
