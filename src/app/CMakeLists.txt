# wetmix_runner: turning a case into a run (setup, fills, loop, outputs);
# wetmix: the command line over it.
add_library(wetmix_runner STATIC effect_schema.cpp fill.cpp fill_sites.cpp build_run.cpp
                                 build_parts.cpp analyses.cpp run_state.cpp run_case.cpp
                                 run_outputs.cpp run_checkpoint.cpp frame_render.cpp
                                 render_command.cpp render_views.cpp view_case.cpp
                                 view_common.cpp view_heap.cpp view_mixer.cpp view_sampler.cpp)
target_include_directories(wetmix_runner PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(wetmix_runner PUBLIC wetmix_case wetmix_core wetmix_io wetmix_analysis
                                           wetmix_render wetmix_geometry nlohmann_json::nlohmann_json
                                    PRIVATE fmt::fmt wetmix_warnings)

add_executable(wetmix main.cpp)
target_link_libraries(wetmix PRIVATE wetmix_runner wetmix_validate CLI11::CLI11 wetmix_warnings)
set_target_properties(wetmix PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
