// ttr-stack's session backends: the captioning, language, grounding and
// dialogue handlers of the same process called directly, with the RPCs'
// request and response messages, so a turn neither serialises its messages nor
// changes thread for them (a large Annotate, Ground or Ask still runs on its
// service's large-work thread, as over gRPC). Each call keeps the RPC's
// contract: the deadline (DEADLINE_EXCEEDED once it passed, as a gRPC client
// sees it), cancellation (the handler's Stop sees CallContext::Cancel) and the
// handler's status, named by the caller (downstream_call.h). The services must
// outlive the backends; a null one leaves its backend unconnected. Each call
// is counted in `metrics` (may be null) as the server counts its RPC
// (ttr_rpc_requests_total, ttr_rpc_latency_seconds), so dashboards read alike.
#ifndef TTR_SERVICES_STACK_LOCAL_BACKENDS_H_
#define TTR_SERVICES_STACK_LOCAL_BACKENDS_H_

#include "common/metrics.h"
#include "services/captioning/captioning_service.h"
#include "services/dialogue/dialogue_service.h"
#include "services/grounding/grounding_service.h"
#include "services/language/language_service.h"
#include "services/session/backends.h"

namespace stack {

session::Backends LocalBackends(captioning::CaptioningServiceImpl* captioning,
                                language::LanguageServiceImpl* language,
                                grounding::GroundingServiceImpl* grounding,
                                dialogue::DialogueServiceImpl* dialogue,
                                common::MetricRegistry* metrics = nullptr);

}  // namespace stack

#endif  // TTR_SERVICES_STACK_LOCAL_BACKENDS_H_
