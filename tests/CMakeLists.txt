add_subdirectory(common)
add_subdirectory(e2e)
add_subdirectory(lexicon)
add_subdirectory(language)
add_subdirectory(grounding)
add_subdirectory(dialogue)
add_subdirectory(session)
add_subdirectory(captioning)
add_subdirectory(clients)
add_subdirectory(tools)
add_subdirectory(proto)
if(TTR_FUZZ)
  add_subdirectory(fuzz)
endif()
add_test(NAME deploy_test COMMAND ${PROJECT_SOURCE_DIR}/tests/deploy/deploy_test.sh
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(deploy_test PROPERTIES LABELS e2e TIMEOUT 300
  ENVIRONMENT "TTR_BIN_DIR=${PROJECT_BINARY_DIR}/bin")
add_test(NAME k8s_manifests_test COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/deploy/k8s_manifests_test.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(k8s_manifests_test PROPERTIES LABELS unit TIMEOUT 60)
# deploy/grafana/ttr.json names only metrics a live ttr-stack exports (scraped after
# the demo conversation; common/metrics.cc for those only a failure bumps).
add_test(NAME grafana_dashboard_test
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/deploy/grafana_dashboard_test.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(grafana_dashboard_test PROPERTIES LABELS e2e TIMEOUT 120
  ENVIRONMENT "TTR_BIN_DIR=${PROJECT_BINARY_DIR}/bin;TTR_BUILD_DIR=${PROJECT_BINARY_DIR}")
# The corpora are well-formed (token/label counts, BIO, legal roles) and the data
# tools behave (python3 comes from scripts/packages.txt).
add_test(NAME language_data_test
  COMMAND sh -c "python3 data/language/tools/check.py && python3 data/language/tools/test_tools.py"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(language_data_test PROPERTIES LABELS unit TIMEOUT 120)
# Issue 11: the question asked for every item of the real-scene set reads well
# (no word twice in a row, no "1 others", number agreement, one colour set per
# option); the run lists any question that breaks one and fails.
add_test(NAME real_scene_questions_test
  COMMAND ${PROJECT_BINARY_DIR}/bin/ttr-eval questions --data data/grounding/real/real.jsonl
          --no_hints --questions_check --models ${PROJECT_BINARY_DIR}/models
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(real_scene_questions_test PROPERTIES LABELS e2e TIMEOUT 300)
