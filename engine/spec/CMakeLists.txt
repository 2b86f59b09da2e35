# scree_spec: the job spec's JSON side (parse/validate, to_json, embedded schema text).

# Embed schemas/job.schema.json as a raw string literal; reconfigure when the schema changes.
set(SCREE_JOB_SCHEMA_FILE ${PROJECT_SOURCE_DIR}/schemas/job.schema.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SCREE_JOB_SCHEMA_FILE})
file(READ ${SCREE_JOB_SCHEMA_FILE} SCREE_JOB_SCHEMA_TEXT)
string(FIND "${SCREE_JOB_SCHEMA_TEXT}" ")SCHEMA\"" SCREE_SCHEMA_DELIMITER_AT)
if(NOT SCREE_SCHEMA_DELIMITER_AT EQUAL -1)
  message(FATAL_ERROR "${SCREE_JOB_SCHEMA_FILE} contains the raw-string delimiter )SCHEMA\"")
endif()
string(LENGTH "${SCREE_JOB_SCHEMA_TEXT}" SCREE_SCHEMA_LENGTH)
if(SCREE_SCHEMA_LENGTH GREATER 65000)
  # ISO C++ only guarantees string literals of 65536 characters (g++ -Wpedantic warns beyond).
  message(FATAL_ERROR "${SCREE_JOB_SCHEMA_FILE} is ${SCREE_SCHEMA_LENGTH} characters; embed it in chunks")
endif()
configure_file(job_schema_text.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/job_schema_text.hpp @ONLY)

add_library(scree_spec
  json_fields.cpp
  species_json.cpp
  flume_json.cpp
  repose_json.cpp
  job_spec_parse.cpp
  model_preset.cpp
  job_spec_to_json.cpp
  job_schema_text.cpp
  job_cost_estimate.cpp
)
target_include_directories(scree_spec PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The core library only: programs that read job specs without running them (the client) stay
# free of the DEM kernel and OpenMP.
target_link_libraries(scree_spec PUBLIC scree_core nlohmann_json::nlohmann_json)
