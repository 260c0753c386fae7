ttr_cc_test(NAME stack_e2e_test SRCS stack_e2e_test.cc
  DEPS ttr_test_util ttr_grpc_tools ttr_protos LABELS e2e)
# The e2e tests start the binaries; make sure they are built first.
add_dependencies(stack_e2e_test ttr-stack ttr-captioning ttr-language ttr-grounding
  ttr-dialogue ttr-session)
