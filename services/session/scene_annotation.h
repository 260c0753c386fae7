// Scene work of a turn: captioning an image, or annotating the captions of the
// regions a robot sent, started as soon as the scene arrives so it overlaps the
// parse; then the GroundRequest's argument and regions with their annotations,
// taken from the session's annotation cache or from Annotate calls in batches
// of at most kMaxPhrasesPerAnnotate. Thread-safe (the cache is shared; each
// turn's work is its own).
//
//   annotator.Start(scene, turn);                  // Caption / Annotate in flight
//   TTR_RETURN_IF_ERROR(annotator.TakeRegions(scene, turn));
//   TTR_RETURN_IF_ERROR(annotator.FillGroundRequest(turn, ground));
#ifndef TTR_SERVICES_SESSION_SCENE_ANNOTATION_H_
#define TTR_SERVICES_SESSION_SCENE_ANNOTATION_H_

#include <memory>
#include <string>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/status/status.h"
#include "common/clock.h"
#include "common/metrics.h"
#include "services/session/annotation_cache.h"
#include "services/session/backends.h"
#include "services/session/downstream_call.h"
#include "ttr/v1/captioning.pb.h"
#include "ttr/v1/grounding.pb.h"
#include "ttr/v1/language.pb.h"

namespace session {

struct Turn;

// Phrases per Annotate call (the language service takes at most 1024).
inline constexpr int kMaxPhrasesPerAnnotate = 1000;
// The scene's captions annotated as it arrives (the rest after the parse) go
// out in this many calls when there are more than kSplitAnnotateOver: the
// language service runs each large call on one of its 2 large-batch threads, so
// one call would leave the second core idle (1,000 cold captions: ~2x faster).
inline constexpr int kEarlyAnnotateCalls = 2;
inline constexpr int kSplitAnnotateOver = 64;

using PendingCaption = PendingCall<ttr::v1::CaptionRequest, ttr::v1::CaptionResponse>;
using PendingAnnotate = PendingCall<ttr::v1::AnnotateRequest, ttr::v1::AnnotateResponse>;

// The scene work a turn starts as soon as it has the scene: Caption for an
// image; for regions the robot's own captioner made, the annotation of their
// captions (nothing to caption).
struct SceneWork {
  std::unique_ptr<PendingCaption> caption;
  std::vector<std::unique_ptr<PendingAnnotate>> annotations;
  // Captions the session's annotation cache already had (held for the turn).
  absl::flat_hash_map<std::string, std::shared_ptr<const ttr::v1::AnnotatedPhrase>> cached;
};

class SceneAnnotator {
 public:
  // `backends` and `clock` (not owned) must outlive the annotator. `max_regions`
  // as ResolverOptions::max_regions.
  // `metrics` (may be null) counts ttr_cache_lookups_total{cache="session_annotation"}.
  SceneAnnotator(const AnnotationCacheOptions& cache, int max_regions, const Backends* backends,
                 common::Clock* clock, common::MetricRegistry* metrics = nullptr);

  // Starts the scene's Caption call (an image) or the annotation of its captions
  // and of the session's description (regions); sets turn.scene.
  void Start(const ttr::v1::Scene& scene, Turn& turn);

  // Stores the scene's regions (the first max_regions of those sent, or what
  // Caption returned) and image size in the session; waits for Caption.
  // REQUIRES: Start ran for this turn.
  absl::Status TakeRegions(const ttr::v1::Scene& scene, Turn& turn);

  // Fills `ground`'s argument (the session's description) and regions (the
  // session's scene regions) with their annotations, calling Annotate for those
  // neither the cache nor the turn has. `ground` lives on the turn's arena.
  absl::Status FillGroundRequest(Turn& turn, ttr::v1::GroundRequest* ground);

 private:
  struct Annotations;
  // The cache's annotation of `text` (nullptr on a miss), counted in
  // ttr_cache_lookups_total{cache="session_annotation"}.
  std::shared_ptr<const ttr::v1::AnnotatedPhrase> Cached(absl::string_view text);
  // Annotations of the description and every caption, waiting for the calls.
  absl::Status Collect(Turn& turn, Annotations* annotations);

  const int max_regions_;
  const Backends* const backends_;
  AnnotationCache cache_;
  common::CacheCounters cache_counters_;
};

}  // namespace session

#endif  // TTR_SERVICES_SESSION_SCENE_ANNOTATION_H_
