ttr_cc_binary(NAME ttr-stack SRCS main.cc
  DEPS captioning_service language_service grounding_service dialogue_service session_service
       ttr_common_server)
