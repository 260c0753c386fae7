ttr_cc_library(NAME language_service SRCS language_service.cc service_factory.cc
  DEPS ttr_language_proto ttr_common_status ttr_common_validation absl::strings)
ttr_cc_binary(NAME ttr-language SRCS main.cc DEPS language_service ttr_common_server)
