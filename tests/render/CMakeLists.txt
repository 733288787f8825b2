wetmix_test(render_tests
  SOURCES
    test_projection.cpp
    test_scene_rendering.cpp
    test_overlays.cpp
    test_png.cpp
    test_building_blocks.cpp
  LIBS wetmix_render Eigen3::Eigen
  LABELS unit render)
