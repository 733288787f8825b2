# wetmix_render: headless OSMesa renderer (plain-data scenes → PNG).
add_library(wetmix_render STATIC
  camera.cpp
  colormap.cpp
  draw_passes.cpp
  error.cpp
  figure_overlays.cpp
  font.cpp
  gl_api.cpp
  osmesa_context.cpp
  overlay.cpp
  png_io.cpp
  renderer.cpp
  render_benchmark.cpp
  scene_check.cpp
  shaders.cpp
  sphere_set.cpp)
target_include_directories(wetmix_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wetmix_render PUBLIC Eigen3::Eigen PRIVATE PkgConfig::OSMESA PNG::PNG
                      wetmix_warnings)

add_executable(wetmix_render_bench bench_render.cpp)
target_link_libraries(wetmix_render_bench PRIVATE wetmix_render wetmix_warnings)
