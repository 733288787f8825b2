// `extends = BASE` with a [set] table (docs/case-format.md): the base case with those values,
// messages about them naming the extending file and its line, and nothing else allowed there.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "case_test_support.hpp"

namespace wetmix::casefile {
namespace {

namespace fs = std::filesystem;

// A folder holding a copy of data/ (full.toml, its mesh and particle files) and one more file.
struct CaseFolder {
  fs::path dir = fs::temp_directory_path() / ("wetmix_extends_" + std::to_string(::getpid()));
  CaseFolder() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const auto& f : fs::directory_iterator(test::data_dir())) fs::copy(f.path(), dir);
  }
  ~CaseFolder() { fs::remove_all(dir); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return dir / name;
  }
};

InputError error_of(const fs::path& file) {
  try {
    load_case(file);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << file << " accepted";
  return InputError("", 0, "", "");
}

TEST(Extends, IsTheBaseWithTheSetValues) {
  CaseFolder f;
  const fs::path probe =
      f.write("probe.toml",
              "extends = \"full.toml\"\n"
              "name = \"drum_probe\"\n"
              "[set]\n"
              "\"materials.sand.shear_modulus\" = 1.0e6\n"
              "materials.steel.shear_modulus = 7.9e7   # a dotted key works too\n"
              "\"simulation.gravity\" = [0.0, -9.81, 0.0]\n");
  const CaseSpec spec = load_case(probe);
  const CaseSpec same = load_case(f.dir / "full.toml", {"materials.sand.shear_modulus=1.0e6",
                                                        "materials.steel.shear_modulus=7.9e7",
                                                        "simulation.gravity=[0.0, -9.81, 0.0]"});
  EXPECT_EQ(spec.name.value, "drum_probe");
  EXPECT_EQ(spec.fingerprint(), same.fingerprint());
  EXPECT_EQ(spec.normalised_text, same.normalised_text);
  // The set value remembers where it was written.
  EXPECT_EQ(spec.materials.at(0).shear_modulus.line, 4);
  EXPECT_NE(spec.fingerprint(), load_case(f.dir / "full.toml").fingerprint());
}

TEST(Extends, ABadSetValueNamesTheExtendingFileAndLine) {
  CaseFolder f;
  const fs::path probe = f.write("probe.toml",
                                 "extends = \"full.toml\"\n"
                                 "[set]\n"
                                 "\"materials.sand.poisson_ratio\" = 0.7\n");
  const InputError e = error_of(probe);
  EXPECT_EQ(e.file(), probe.string());
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.key().find("poisson_ratio"), std::string::npos) << e.what();
}

TEST(Extends, AnUnknownEntryNamesTheSetKey) {
  CaseFolder f;
  const fs::path probe = f.write("probe.toml",
                                 "extends = \"full.toml\"\n"
                                 "[set]\n"
                                 "\"materials.sandd.density\" = 2600.0\n");
  const InputError e = error_of(probe);
  EXPECT_EQ(e.file(), probe.string());
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "set.materials.sandd.density");
  EXPECT_NE(e.message().find("sandd"), std::string::npos) << e.what();
}

TEST(Extends, OnlyNameDescriptionAndSetMayStandBesideIt) {
  CaseFolder f;
  const InputError e = error_of(f.write("probe.toml",
                                        "extends = \"full.toml\"\n"
                                        "[simulation]\n"
                                        "duration = 1.0\n"));
  EXPECT_EQ(e.key(), "simulation");
  EXPECT_EQ(e.line(), 2);
  const InputError missing = error_of(f.write("lost.toml", "extends = \"nowhere.toml\"\n"));
  EXPECT_EQ(missing.key(), "extends");
  EXPECT_EQ(missing.line(), 1);
  const InputError loop = error_of(f.write("loop.toml", "extends = \"loop.toml\"\n"));
  EXPECT_EQ(loop.key(), "extends");
}

}  // namespace
}  // namespace wetmix::casefile
