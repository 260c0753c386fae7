ttr_cc_test(NAME stack_e2e_test SRCS stack_e2e_test.cc
  DEPS ttr_test_util ttr_grpc_tools ttr_protos LABELS e2e)
# The e2e tests start the binaries; make sure they are built first.
add_dependencies(stack_e2e_test ttr-stack ttr-captioning ttr-language ttr-grounding
  ttr-dialogue ttr-session)

# The operator console in headless chromium (puppeteer-core); skipped (77) only
# when chromium is absent.
add_test(NAME console_browser_test COMMAND bash tests/e2e/console_browser_test.sh
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(console_browser_test PROPERTIES LABELS e2e TIMEOUT 300 SKIP_RETURN_CODE 77
  ENVIRONMENT "TTR_BIN_DIR=${PROJECT_BINARY_DIR}/bin;TTR_BUILD_DIR=${PROJECT_BINARY_DIR}")
