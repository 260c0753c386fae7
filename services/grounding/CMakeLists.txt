# Pure algorithm (no generated code except proto_convert), adapter, factory, main.
ttr_cc_library(NAME grounding_lib
  SRCS types.cc lexicon.cc matching.cc similarity.cc describe.cc state.cc clusters.cc identity.cc grounder.cc
       params.cc
  DEPS ttr_common_phrase ttr_lexicon absl::status absl::statusor absl::strings absl::str_format absl::span absl::flat_hash_map
       nlohmann_json::nlohmann_json)
ttr_cc_library(NAME grounding_proto_convert SRCS proto_convert.cc
  DEPS grounding_lib ttr_grounding_proto ttr_common_phrase)
# WordNet-backed lexicon over the language library's thread-safe wrapper.
ttr_cc_library(NAME grounding_wordnet SRCS wordnet_lexicon.cc
  DEPS grounding_lib ttr_wordnet absl::synchronization absl::flat_hash_map)
ttr_cc_library(NAME grounding_service SRCS grounding_service.cc service_factory.cc
  DEPS grounding_lib language_lib grounding_proto_convert grounding_wordnet ttr_grounding_proto ttr_common_phrase ttr_common_metrics
       ttr_common_status ttr_common_validation ttr_common_worker_pool ttr_common_flags absl::strings absl::flags spdlog::spdlog)
ttr_cc_binary(NAME ttr-grounding SRCS main.cc DEPS grounding_service ttr_common_server)
