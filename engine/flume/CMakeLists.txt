add_library(scree_flume
  flume_profile.cpp
  flume_walls.cpp
  base_lattice.cpp
  flume_builder.cpp
  grain_generator.cpp
  grain_shapes.cpp
  tank_filler.cpp
  release_area.cpp
)
target_link_libraries(scree_flume PUBLIC scree_engine)
