# Tests for services/captioning (or clients/). Targets use ttr_cc_test(...).
