wetmix_test(render_tests
  SOURCES
    test_projection.cpp
    test_scene_rendering.cpp
    test_overlays.cpp
    test_png.cpp
    test_building_blocks.cpp
    test_view_helpers.cpp
  LIBS wetmix_render Eigen3::Eigen
  LABELS unit render)

# The figure views of `wetmix render --view` (src/app/render_views.hpp) and the run with
# rendering on against the run with it off: only when the app is in the build.
if(TARGET wetmix_runner)
  wetmix_test(render_view_tests SOURCES test_views.cpp LIBS wetmix_runner LABELS unit render)
endif()
if(TARGET wetmix)
  wetmix_test(render_run_tests SOURCES test_render_run.cpp LIBS wetmix_io wetmix_render
              nlohmann_json::nlohmann_json LABELS integration render)
  add_dependencies(render_run_tests wetmix)
endif()
