# wetmix_io: particles.h5 frames, the XDMF sidecar, checkpoints, summary.json.
add_library(wetmix_io STATIC
  io_error.cpp
  atomic_write.cpp
  hdf5_file.cpp
  hdf5_arrays.cpp
  frame_layout.cpp
  xdmf.cpp
  frame_writer.cpp
  frame_resume.cpp
  frame_reader.cpp
  checkpoint_layout.cpp
  checkpoint_write.cpp
  checkpoint_read.cpp)
target_include_directories(wetmix_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(wetmix_io PRIVATE WETMIX_VERSION="${PROJECT_VERSION}")
target_link_libraries(wetmix_io PUBLIC wetmix_core nlohmann_json::nlohmann_json
                      PRIVATE HDF5::HDF5 fmt::fmt wetmix_warnings)
