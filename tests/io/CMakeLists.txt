# The io tests parse the XDMF with libxml2 (a Debian package already installed:
# libxml2-dev) and inspect the HDF5 files with the C API directly.
find_package(LibXml2 REQUIRED)
wetmix_test(io_frames_tests
  SOURCES frames_test.cpp resume_frames_test.cpp xdmf_test.cpp
  LIBS wetmix_io HDF5::HDF5 LibXml2::LibXml2
  LABELS unit io)
# As wetmix_test, plus OMP_WAIT_POLICY=PASSIVE: libgomp's default spinning wait
# made the 2-thread resume test ~100x slower (35 s instead of 0.3 s) on a
# machine running more threads than cores (ctest -j2 beside other builds).
add_executable(io_checkpoint_tests checkpoint_test.cpp checkpoint_refusal_test.cpp)
target_link_libraries(io_checkpoint_tests PRIVATE wetmix_io HDF5::HDF5 GTest::gtest
                      GTest::gtest_main wetmix_warnings)
gtest_discover_tests(io_checkpoint_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS unit ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
wetmix_test(io_summary_tests SOURCES summary_test.cpp LIBS wetmix_io LABELS unit io)
