# The shared lexicon: word lists from data/lexicon/ compiled in (re-run on edit),
# the tokenizer, and the thread-safe WordNet wrapper (its own library).
set(TTR_LEXICON_LISTS attributes colour_modifiers connectors synonyms hypernyms plurals
    contractions function_words spatial_words group_words determiners close_colours
    position_words)
set(TTR_LEXICON_FILES)
foreach(list ${TTR_LEXICON_LISTS})
  file(GLOB path ${PROJECT_SOURCE_DIR}/data/lexicon/${list}.*)
  file(READ ${path} TTR_LEX_${list})
  list(APPEND TTR_LEXICON_FILES ${path})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TTR_LEXICON_FILES})
configure_file(lexicon_data.cc.in ${CMAKE_CURRENT_BINARY_DIR}/lexicon_data.cc @ONLY)

ttr_cc_library(NAME ttr_lexicon
  SRCS lexicon.cc tokenizer.cc word_forms.cc ${CMAKE_CURRENT_BINARY_DIR}/lexicon_data.cc
  DEPS ttr_common_phrase absl::status absl::statusor absl::strings absl::span
       absl::flat_hash_map absl::flat_hash_set absl::synchronization)
ttr_cc_library(NAME ttr_wordnet SRCS wordnet.cc
  DEPS wordnet::wordnet absl::status absl::statusor absl::strings absl::synchronization
       absl::flat_hash_map)
