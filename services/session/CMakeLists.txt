ttr_cc_library(NAME session_service SRCS session_service.cc service_factory.cc backends.cc
  DEPS ttr_session_proto ttr_captioning_proto ttr_language_proto ttr_grounding_proto
       ttr_dialogue_proto ttr_common_status ttr_common_validation absl::strings absl::flags)
ttr_cc_binary(NAME ttr-session SRCS main.cc DEPS session_service ttr_common_server)
