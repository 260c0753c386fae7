# Answer cue lists: data/dialogue/cues/ compiled in (editing a list re-runs CMake),
# parsed once by cues.cc.
set(TTR_CUE_LISTS yes.txt no.txt any.txt abort.txt unsure.txt intensifiers.txt hedges.txt
    fillers.txt glue.txt known_words.txt typo_targets.txt short_words.txt one_words.txt
    determiners.txt fetch_verbs.txt clause_openers.txt question_openers.txt trailers.txt ordinals.tsv
    numbers.tsv positions.tsv sizes.tsv relations.tsv subjects.txt answer_verbs.txt clause_breaks.txt
    verb_adverbs.txt thanks.txt corrections.txt request_verbs.txt easy_criteria.txt)
set(TTR_CUE_ENTRIES "")
set(TTR_CUE_FILES)
foreach(list ${TTR_CUE_LISTS})
  set(path ${PROJECT_SOURCE_DIR}/data/dialogue/cues/${list})
  file(READ ${path} text)
  string(APPEND TTR_CUE_ENTRIES "      {\"${list}\", R\"ttrcue(${text})ttrcue\"},\n")
  list(APPEND TTR_CUE_FILES ${path})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TTR_CUE_FILES})
configure_file(cues_data.cc.in ${CMAKE_CURRENT_BINARY_DIR}/cues_data.cc @ONLY)

# Pure library: question templates, spatial relations and the answer-reading
# stages (no protos).
ttr_cc_library(NAME dialogue_lib
  SRCS dialogue_types.cc text.cc geometry.cc relations.cc question.cc option_labels.cc
       cues.cc ${CMAKE_CURRENT_BINARY_DIR}/cues_data.cc answer_context.cc normalize.cc
       cue_tagger.cc word_classes.cc clauses.cc references.cc soft_match.cc resolve.cc asks_back.cc
       criteria.cc yes_no.cc decide.cc rewrite.cc interpret.cc sayings.cc
  DEPS ttr_common_phrase ttr_lexicon ttr_wordnet absl::status absl::statusor absl::strings
       absl::flat_hash_map absl::flat_hash_set)
ttr_cc_library(NAME dialogue_proto_convert SRCS proto_convert.cc
  DEPS dialogue_lib ttr_dialogue_proto ttr_common_validation ttr_common_phrase absl::statusor
       absl::strings)
ttr_cc_library(NAME dialogue_service SRCS dialogue_service.cc service_factory.cc
  DEPS dialogue_lib dialogue_proto_convert ttr_dialogue_proto ttr_common_status ttr_common_validation
       ttr_common_phrase ttr_common_worker_pool absl::flags)
ttr_cc_binary(NAME ttr-dialogue SRCS main.cc DEPS dialogue_service language_lib ttr_common_server)
