# Tests for services/grounding (or clients/). Targets use ttr_cc_test(...).
