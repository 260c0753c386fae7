ttr_cc_library(NAME ttr_common_status SRCS grpc_status.cc
  DEPS gRPC::grpc++ absl::status absl::statusor)
ttr_cc_library(NAME ttr_common_validation SRCS validation.cc
  DEPS ttr_common_proto absl::status absl::strings)
ttr_cc_library(NAME ttr_common_logging SRCS logging.cc DEPS spdlog::spdlog absl::status absl::strings)
ttr_cc_library(NAME ttr_common_flags SRCS flags.cc
  DEPS absl::flags absl::flags_parse absl::flags_usage absl::flags_reflection absl::strings absl::synchronization)
# Server start-up: links gRPC's reflection library (servers only; see clients/).
ttr_cc_library(NAME ttr_common_metrics SRCS metrics.cc
  DEPS prometheus-cpp::core civetweb::civetweb gRPC::grpc++ absl::statusor absl::strings
       absl::synchronization absl::time)
# Tokens files, their grants and the checks handlers (and the console) make with them.
ttr_cc_library(NAME ttr_common_authorization SRCS authorization.cc
  DEPS gRPC::grpc++ absl::status absl::statusor absl::strings)
ttr_cc_library(NAME ttr_common_server SRCS server.cc server_flags.cc
  DEPS ttr_common_authorization ttr_common_metrics ttr_common_flags ttr_common_logging ttr_common_status gRPC::grpc++ gRPC::grpc++_reflection
       absl::flags absl::statusor absl::time)
ttr_cc_library(NAME ttr_common_phrase SRCS phrase.cc phrase_proto.cc DEPS ttr_common_proto)
# JSON Lines datasets and region/scene JSON for the tools and clients (bad lines reported, skipped).
ttr_cc_library(NAME ttr_common_json SRCS json_fields.cc jsonl_reader.cc region_json.cc
  DEPS nlohmann_json::nlohmann_json absl::status absl::statusor absl::strings)
# Bounded thread pool for work that must not run on gRPC's callback threads.
ttr_cc_library(NAME ttr_common_worker_pool SRCS worker_pool.cc DEPS absl::synchronization Threads::Threads)
