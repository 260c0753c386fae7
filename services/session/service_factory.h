// Builds the session service from its flags. Shared by ttr-session and
// ttr-stack so both binaries take the same flags (each also settable as TTR_<FLAG>).
#ifndef TTR_SERVICES_SESSION_SERVICE_FACTORY_H_
#define TTR_SERVICES_SESSION_SERVICE_FACTORY_H_

#include <memory>

#include "absl/status/statusor.h"
#include "services/session/backends.h"
#include "services/session/session_service.h"

namespace session {

// Builds the service (store, planner map, options) as the flags say. The caller
// connects its backends (in-process channel or BackendAddressesFromFlags()).
// `metrics` (not owned, may be null) receives the conversation's metrics.
absl::StatusOr<std::unique_ptr<SessionServiceImpl>> NewServiceFromFlags(
    common::MetricRegistry* metrics = nullptr);

// --captioning_address, --language_address, --grounding_address, --dialogue_address,
// --backend_tls_ca and --backend_token_file. INVALID_ARGUMENT for an unreadable file
// or a token without TLS.
absl::StatusOr<BackendAddresses> BackendAddressesFromFlags(int max_message_bytes);

}  // namespace session

#endif  // TTR_SERVICES_SESSION_SERVICE_FACTORY_H_
