# Geometric tests of wetmix_geometry against analytic answers.
wetmix_test(geometry_tests
  SOURCES
    test_mesh_build.cpp
    test_import.cpp
    test_contacts_plane.cpp
    test_contacts_box.cpp
    test_contacts_cylinder.cpp
    test_contacts_invariants.cpp
    test_point_in_mesh.cpp
    test_motion.cpp
    test_threads.cpp
    test_triangle_cache.cpp
  LIBS wetmix_geometry OpenMP::OpenMP_CXX
  LABELS unit geometry)

# Separate executable: it replaces the global operator new to count allocations.
# ThreadSanitizer defines operator new itself (and counts nothing we could check).
if(NOT WETMIX_TSAN)
  wetmix_test(geometry_allocation_tests
    SOURCES test_allocation.cpp
    LIBS wetmix_geometry
    LABELS unit geometry)
endif()
