wetmix_test(analysis_tests
  SOURCES
    synthetic_heaps.cpp
    statistics_test.cpp
    grid_axis_test.cpp
    angle_of_repose_test.cpp
    sampler_smh_test.cpp
    mixing_index_test.cpp
    kinetic_energy_test.cpp
    body_load_test.cpp
    options_json_test.cpp
  LIBS wetmix_analysis nlohmann_json::nlohmann_json Eigen3::Eigen
  LABELS unit analysis)
