// Options of the Resolve conversation (resolver.h), with their defaults.
#ifndef TTR_SERVICES_SESSION_RESOLVER_OPTIONS_H_
#define TTR_SERVICES_SESSION_RESOLVER_OPTIONS_H_

#include "absl/time/time.h"
#include "common/metrics.h"
#include "services/session/annotation_cache.h"
#include "services/session/planner.h"

namespace session {

struct ResolverOptions {
  // Longest time one downstream call may take (capped by the turn's deadline). Default 5 s.
  absl::Duration backend_timeout = absl::Seconds(5);
  // Questions asked in one conversation before it is aborted. Default 4.
  int max_questions = 4;
  // History entries kept per session (oldest dropped first). Default 32.
  int max_history = 32;
  // Times a turn is recomputed after losing a compare-and-set race. Default 3.
  int max_store_retries = 3;
  // Regions kept of a scene: passed to Caption as max_regions for an image (0 =
  // the captioning server's default), and the first ones kept of a scene sent
  // as regions (0 = all, up to the request limit). Default 0.
  int max_regions = 0;
  // The store's TTL, reported as SessionInfo.expires_unix_ms. Default 30 minutes.
  absl::Duration ttl = absl::Minutes(30);
  PlannerOptions planner;
  // Annotations kept by caption text between turns (annotation_cache.h).
  AnnotationCacheOptions annotation_cache;
  // Where the conversation's metrics are counted (states, questions, outcomes, store
  // errors, turn latency, the annotation cache). Not owned; must outlive the
  // resolver. A dependency riding in the options so the constructors keep their
  // shape; nullptr (default) counts nothing.
  common::MetricRegistry* metrics = nullptr;
};

}  // namespace session

#endif  // TTR_SERVICES_SESSION_RESOLVER_OPTIONS_H_
