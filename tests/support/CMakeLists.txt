# Test support shared by the test folders (tests/server, tests/client, tests/calibrate): a
# temporary directory, a real scree-server process on port 0, an experiment document and the
# reduced DEM flume of the calibration tests. Headers are included as "support/....hpp".
add_library(scree_test_support STATIC
  temp_dir.cpp
  server_process.cpp
  experiment_doc.cpp
  reduced_flume.cpp
)
target_include_directories(scree_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(scree_test_support PUBLIC nlohmann_json::nlohmann_json GTest::gtest)
# scree-server (server/) and scree-sim (engine/cli) are defined after tests/; generator expressions
# resolve at generation time. Without them ServerProcess throws instead of starting a server.
target_compile_definitions(scree_test_support PRIVATE
  $<$<TARGET_EXISTS:scree-server>:SCREE_SERVER_PATH="$<TARGET_FILE:scree-server>">
  $<$<TARGET_EXISTS:scree-sim>:SCREE_SIM_PATH="$<TARGET_FILE:scree-sim>">)
