# Tests for services/session (or clients/). Targets use ttr_cc_test(...).
