# Pure library: tokenizer, WordNet wrapper, attribute lexicon, CRF, features,
# embeddings, corpora and the analyzer (no gRPC).
ttr_cc_library(NAME language_lib
  SRCS embeddings.cc crf.cc features.cc class_features.cc analyzer.cc
       corpus.cc swi_params.cc
  DEPS ttr_common_phrase ttr_common_status ttr_lexicon ttr_wordnet PkgConfig::LINKGRAMMAR Eigen3::Eigen
       absl::status absl::statusor absl::strings absl::synchronization absl::flat_hash_map
       absl::flat_hash_set nlohmann_json::nlohmann_json)
# gRPC adapter and the factory shared by ttr-language and ttr-stack.
ttr_cc_library(NAME language_proto_convert SRCS proto_convert.cc
  DEPS language_lib ttr_language_proto ttr_common_phrase)
ttr_cc_library(NAME language_service SRCS language_service.cc service_factory.cc
  DEPS language_lib language_proto_convert ttr_language_proto ttr_common_status ttr_common_validation ttr_common_phrase ttr_common_metrics
       ttr_common_worker_pool absl::flags absl::strings spdlog::spdlog)
ttr_cc_binary(NAME ttr-language SRCS main.cc DEPS language_service ttr_common_server)
