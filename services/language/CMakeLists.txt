# Pure library: tokenizer, WordNet wrapper, attribute lexicon, CRF, features,
# embeddings and the analyzer (no gRPC).
ttr_cc_library(NAME language_lib
  SRCS tokenizer.cc wordnet.cc attribute_lexicon.cc embeddings.cc crf.cc features.cc analyzer.cc corpus.cc
  DEPS ttr_common_phrase ttr_common_status wordnet::wordnet PkgConfig::LINKGRAMMAR Eigen3::Eigen
       absl::status absl::statusor absl::strings absl::synchronization absl::flat_hash_map
       absl::flat_hash_set nlohmann_json::nlohmann_json)
ttr_cc_library(NAME language_service SRCS language_service.cc service_factory.cc
  DEPS ttr_language_proto ttr_common_status ttr_common_validation absl::strings)
ttr_cc_binary(NAME ttr-language SRCS main.cc DEPS language_service ttr_common_server)
