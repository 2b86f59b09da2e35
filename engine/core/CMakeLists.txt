# scree_core: what every program shares, whether it runs the DEM or not: input errors with their
# JSON pointers, UTF-8 text, comma lists, command-line arguments, the states of stored work,
# exact binary archives and durable files.
# No Eigen, no OpenMP: the client, the job-spec reader and the report link this, not the engine.
add_library(scree_core
  field_error.cpp
  json_pointer.cpp
  utf8.cpp
  binary_archive.cpp
  durable_file.cpp
  command_args.cpp
  version.cpp
  clump_library.cpp
  clump_geometry.cpp
)
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS SCREE_VERSION="${PROJECT_VERSION}")
target_include_directories(scree_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
