# Tests for services/dialogue (or clients/). Targets use ttr_cc_test(...).
