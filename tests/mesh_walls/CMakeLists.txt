# Mesh walls in the DEM engine against analytic answers (docs/geometry.md,
# "Mesh walls in the DEM core").
wetmix_test(test_mesh_walls
  SOURCES test_resting.cpp test_rolling.cpp test_box.cpp test_cylinder.cpp test_moving.cpp
          test_history.cpp test_mesh_wall_unit.cpp test_triangle_cache.cpp
  LIBS wetmix_core
  LABELS mesh_walls)

# Separate executable: it replaces the global operator new to count allocations.
# ThreadSanitizer defines operator new itself (and counts nothing we could check).
if(NOT WETMIX_TSAN)
  wetmix_test(test_step_allocation
    SOURCES test_step_allocation.cpp
    LIBS wetmix_core
    LABELS mesh_walls)
endif()
