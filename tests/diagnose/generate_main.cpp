// wetmix_generate_measurements: the hidden-effect generator as a program, for
// scripts/diagnose_demo.sh (docs/validation.md §6). The same code as the tests' generator.
// Usage: wetmix_generate_measurements TRUTH_CASE CONDITION_PATH COLUMN OBSERVABLE
//                                     RELATIVE_NOISE SEED OUT.csv VALUE...
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "hidden_effects.hpp"

int main(int argc, char** argv) {
  if (argc < 9) {
    std::fprintf(stderr,
                 "usage: %s TRUTH_CASE CONDITION_PATH COLUMN OBSERVABLE RELATIVE_NOISE SEED "
                 "OUT.csv VALUE...\n",
                 argv[0]);
    return 2;
  }
  try {
    wetmix::test::Generator g{
        argv[1], argv[2], argv[3], {}, argv[4], std::stod(argv[5]), std::stoull(argv[6])};
    for (int i = 8; i < argc; ++i) g.values.push_back(std::stod(argv[i]));
    const std::filesystem::path csv = argv[7];
    const auto work = csv.parent_path() / "truth";
    std::filesystem::create_directories(work);
    wetmix::test::generate_measurements(g, csv, work);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wetmix_generate_measurements: %s\n", e.what());
    return 1;
  }
}
