ttr_cc_library(NAME ttr_grpc_tools SRCS grpc_tools.cc
  DEPS grpc_health_client_proto grpc_reflection_client_proto ttr_common_status
       absl::statusor absl::strings absl::time)
# ttr-client must not link server code: gRPC's reflection library carries its own
# copy of the reflection proto and would clash with the client copy.
ttr_cc_binary(NAME ttr-client SRCS ttr_client_main.cc commands.cc client_flags.cc
  DEPS ttr_grpc_tools ttr_protos ttr_common_flags)
