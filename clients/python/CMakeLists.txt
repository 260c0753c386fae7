# Python client (package ttr): its stubs are generated from proto/ into
# build/python by gen_stubs.py (protoc + grpc_python_plugin), never committed;
# its pytest tests run against a real ttr-stack in CTest.
# Debian's python3 first: apt puts python3-grpcio/-protobuf/-pytest there, and a
# python3 earlier on PATH (pyenv, a venv) may not see them.
find_program(TTR_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(TTR_PYTHON3 NAMES python3 REQUIRED)
find_program(GRPC_PYTHON_PLUGIN grpc_python_plugin REQUIRED)  # protobuf-compiler-grpc

set(TTR_PYTHON_STUBS ${PROJECT_BINARY_DIR}/python)
set(gen_command ${TTR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/gen_stubs.py --out ${TTR_PYTHON_STUBS}
  --proto_root ${PROJECT_SOURCE_DIR}/proto --protoc $<TARGET_FILE:protobuf::protoc>
  --plugin ${GRPC_PYTHON_PLUGIN})
file(GLOB ttr_protos CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/proto/ttr/v1/*.proto)
add_custom_command(
  OUTPUT ${TTR_PYTHON_STUBS}/stubs.stamp
  COMMAND ${gen_command} --stamp ${TTR_PYTHON_STUBS}/stubs.stamp
  DEPENDS gen_stubs.py ${ttr_protos} ${PROJECT_SOURCE_DIR}/proto/grpc/health/v1/health.proto
  COMMENT "Python stubs -> build/python (clients/python/gen_stubs.py)")
add_custom_target(ttr_python_stubs ALL DEPENDS ${TTR_PYTHON_STUBS}/stubs.stamp)

# Regenerates the stubs first (cheap, atomic), then runs pytest from the source root.
string(REPLACE ";" " " gen_shell "${gen_command}")
add_test(NAME python_client_test
  COMMAND sh -c "${gen_shell} && ${TTR_PYTHON3} -m pytest -q -p no:cacheprovider clients/python/tests"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python_client_test PROPERTIES LABELS e2e TIMEOUT 300
  ENVIRONMENT "TTR_BIN_DIR=${PROJECT_BINARY_DIR}/bin;TTR_BUILD_DIR=${PROJECT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")

# Session memory probe (issue 14): 100 x 2,500-region sessions on a real ttr-stack.
add_test(NAME session_memory_probe
  COMMAND sh -c "${gen_shell} && ${TTR_PYTHON3} -m pytest -q -s -p no:cacheprovider tests/probes/session_memory_probe.py"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(session_memory_probe PROPERTIES LABELS e2e TIMEOUT 300
  ENVIRONMENT "TTR_BIN_DIR=${PROJECT_BINARY_DIR}/bin;TTR_BUILD_DIR=${PROJECT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
