// docs/case-format.md documents every key the reader accepts. The accepted keys of each table
// are taken from the "unknown key (known keys here: …)" error an unknown key provokes there.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <sstream>

#include "case_test_support.hpp"

namespace wetmix::casefile {
namespace {

std::vector<std::string> known_keys_of(const std::string& table_path) {
  const std::string probe = table_path.empty() ? "zz_probe=1" : table_path + ".zz_probe=1";
  try {
    load_case(test::data_file("full.toml"), {probe});
  } catch (const InputError& e) {
    const std::string what = e.what();
    const std::string marker = "known keys here: ";
    const auto begin = what.find(marker);
    if (begin == std::string::npos) {
      ADD_FAILURE() << what;
      return {};
    }
    std::vector<std::string> keys;
    std::stringstream list(
        what.substr(begin + marker.size(), what.rfind(')') - begin - marker.size()));
    for (std::string key; std::getline(list >> std::ws, key, ',');) keys.push_back(key);
    return keys;
  }
  ADD_FAILURE() << probe << " was accepted";
  return {};
}

bool documented(const std::string& doc, const std::string& key) {
  for (const std::string& form : {"`" + key + "`", " " + key + " = ", "`[" + key + "]`",
                                  "`[[" + key + "]]`", "." + key + "]]`"}) {
    if (doc.find(form) != std::string::npos) return true;
  }
  return false;
}

TEST(DocsSync, EveryAcceptedKeyIsDocumented) {
  std::ifstream in(std::filesystem::path(WETMIX_SOURCE_DIR) / "docs" / "case-format.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::vector<std::string> tables{"",
                                        "simulation",
                                        "simulation.settle",
                                        "materials.sand",
                                        "walls.floor",
                                        "bodies.drum",
                                        "bodies.drum.transform",
                                        "bodies.drum.motion.0",
                                        "bodies.shaft.motion.0",
                                        "bodies.shaft.motion.1",
                                        "fill.sand_fill",
                                        "fill.sand_fill.distribution",
                                        "fill.pebble.distribution",
                                        "fill.fine_sand.distribution",
                                        "fill.sand_fill.region",
                                        "fill.pebble.region",
                                        "fill.pebble.region.clip",
                                        "fill.fine_sand.region",
                                        "particles.0",
                                        "output",
                                        "render",
                                        "render.camera",
                                        "render.cut_plane"};
  for (const std::string& table : tables) {
    const std::vector<std::string> keys = known_keys_of(table);
    EXPECT_FALSE(keys.empty()) << table;
    for (const std::string& key : keys) {
      EXPECT_TRUE(documented(doc, key)) << "[" << table << "] " << key;
    }
  }
}

}  // namespace
}  // namespace wetmix::casefile
