add_executable(scree_repose_tests
  heap_angle_test.cpp
  repose_spec_test.cpp
  repose_scene_test.cpp
  repose_run_test.cpp
)
# schema_check.hpp: the JSON Schema walker the result-document tests share.
target_include_directories(scree_repose_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/observables)
target_compile_definitions(scree_repose_tests PRIVATE
  SCREE_REPOSE_RESULT_SCHEMA_PATH="${PROJECT_SOURCE_DIR}/schemas/repose-result.schema.json"
  SCREE_REPOSE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/repose")
target_link_libraries(scree_repose_tests PRIVATE scree_repose GTest::gtest_main)
gtest_discover_tests(scree_repose_tests DISCOVERY_TIMEOUT 60)

# scree-sim as a user runs a repose job (when the CLI is built).
if(TARGET scree-sim)
  add_executable(scree_repose_cli_tests repose_cli_test.cpp)
  target_include_directories(scree_repose_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/observables)
  target_link_libraries(scree_repose_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(scree_repose_cli_tests PRIVATE SCREE_SIM_PATH="$<TARGET_FILE:scree-sim>"
    SCREE_REPOSE_RESULT_SCHEMA_PATH="${PROJECT_SOURCE_DIR}/schemas/repose-result.schema.json")
  add_dependencies(scree_repose_cli_tests scree-sim)
  gtest_discover_tests(scree_repose_cli_tests DISCOVERY_TIMEOUT 60)
endif()
