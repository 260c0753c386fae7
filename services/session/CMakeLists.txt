# Pure library: planner, deployment map, session stores, the Resolve conversation.
ttr_cc_library(NAME session_lib
  SRCS planner.cc plan_proto.cc deployment_map.cc session_store.cc in_memory_session_store.cc
       redis_session_store.cc resolver.cc backends.cc annotation_cache.cc
       session_ids.cc plan_builder.cc response_assembly.cc scene_annotation.cc conversation.cc
       dialogue_requests.cc turn_runner.cc store_health.cc
  DEPS ttr_session_proto ttr_captioning_proto ttr_language_proto ttr_grounding_proto
       ttr_dialogue_proto ttr_common_status ttr_common_validation ttr_common_metrics ttr_common_worker_pool nlohmann_json::nlohmann_json
       PkgConfig::HIREDIS spdlog::spdlog absl::strings absl::statusor absl::synchronization absl::time Threads::Threads)
# gRPC adapter and the flags that build it (shared by ttr-session and ttr-stack).
ttr_cc_library(NAME session_service SRCS session_service.cc service_factory.cc
  DEPS session_lib ttr_common_authorization spdlog::spdlog absl::flags)
ttr_cc_binary(NAME ttr-session SRCS main.cc DEPS session_service session_console_flags ttr_common_server)
add_subdirectory(console)
