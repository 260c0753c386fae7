# Contract checks (proto/buf.yaml): buf lint and buf breaking against the previous
# main, and a planted breaking change that buf breaking must catch. buf comes from
# scripts/models/40-buf.sh (npm's @bufbuild/buf, pinned) into <build>/buf.
add_test(NAME buf_contracts_test COMMAND bash tests/proto/buf_test.sh contracts
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME buf_breaking_planted_test COMMAND bash tests/proto/buf_test.sh planted
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(buf_contracts_test buf_breaking_planted_test PROPERTIES
  LABELS unit TIMEOUT 120 SKIP_RETURN_CODE 77
  ENVIRONMENT "TTR_BUILD_DIR=${PROJECT_BINARY_DIR}")
