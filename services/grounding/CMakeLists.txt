ttr_cc_library(NAME grounding_service SRCS grounding_service.cc service_factory.cc
  DEPS ttr_grounding_proto ttr_common_status ttr_common_validation absl::strings)
ttr_cc_binary(NAME ttr-grounding SRCS main.cc DEPS grounding_service ttr_common_server)
