# Tests for services/language (or clients/). Targets use ttr_cc_test(...).
