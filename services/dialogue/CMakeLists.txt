ttr_cc_library(NAME dialogue_service SRCS dialogue_service.cc service_factory.cc
  DEPS ttr_dialogue_proto ttr_common_status ttr_common_validation)
ttr_cc_binary(NAME ttr-dialogue SRCS main.cc DEPS dialogue_service ttr_common_server)
