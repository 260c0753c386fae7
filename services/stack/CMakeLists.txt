ttr_cc_binary(NAME ttr-stack SRCS main.cc local_backends.cc
  DEPS captioning_service language_service grounding_service dialogue_service session_service
       session_console_flags ttr_common_server)
