ttr_cc_library(NAME captioning_service SRCS captioning_service.cc service_factory.cc
  DEPS ttr_captioning_proto ttr_common_status ttr_common_validation)
ttr_cc_binary(NAME ttr-captioning SRCS main.cc DEPS captioning_service ttr_common_server)
