# Tests for services/clients (or clients/). Targets use ttr_cc_test(...).
