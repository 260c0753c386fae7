# Tests for lexicon/: the shared word lists, the tokenizer, WordNet, and that
# language, grounding and dialogue read every word the same way.
ttr_cc_test(NAME lexicon_test
  SRCS lexicon_test.cc tokenizer_test.cc wordnet_test.cc word_forms_test.cc
  DEPS ttr_lexicon ttr_wordnet LABELS unit)
ttr_cc_test(NAME lexicon_consistency_test SRCS consistency_test.cc
  DEPS ttr_lexicon language_lib grounding_lib dialogue_lib LABELS unit)
