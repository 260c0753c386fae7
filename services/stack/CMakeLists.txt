# ttr-stack's direct in-process backends of the session (also linked by their test).
ttr_cc_library(NAME stack_local_backends SRCS local_backends.cc
  DEPS captioning_service language_service grounding_service dialogue_service session_lib)
ttr_cc_binary(NAME ttr-stack SRCS main.cc
  DEPS stack_local_backends captioning_service language_service grounding_service
       dialogue_service session_service session_console_flags ttr_common_server)
