# The angle-of-repose test: a cylinder lifted off a rough plate, the heap's angle fitted to its
# surface (docs/repose.md).
add_library(scree_repose
  repose_scene.cpp
  heap_angle.cpp
  repose_result.cpp
  run_repose_job.cpp
)
target_link_libraries(scree_repose PUBLIC scree_scenario scree_flume scree_observables scree_spec)

# scree-sim runs repose specs when this module is built (it is added after engine/cli).
if(TARGET scree-sim)
  target_sources(scree-sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli/repose_command.cpp)
  target_link_libraries(scree-sim PRIVATE scree_repose)
  target_compile_definitions(scree-sim PRIVATE SCREE_WITH_REPOSE=1)
endif()
