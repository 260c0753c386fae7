# Pure library: question templates and answer interpretation (no protos).
ttr_cc_library(NAME dialogue_lib
  SRCS dialogue_types.cc text.cc geometry.cc question.cc interpret.cc sayings.cc
  DEPS ttr_common_phrase ttr_lexicon absl::status absl::statusor absl::strings)
ttr_cc_library(NAME dialogue_service SRCS dialogue_service.cc proto_convert.cc service_factory.cc
  DEPS dialogue_lib ttr_dialogue_proto ttr_common_status ttr_common_validation ttr_common_phrase
       absl::flags)
ttr_cc_binary(NAME ttr-dialogue SRCS main.cc DEPS dialogue_service ttr_common_server)
