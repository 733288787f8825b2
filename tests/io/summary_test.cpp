// summary.json and atomic_write_text: exact round trip, replaced atomically,
// errors with file, line and key.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "io/atomic_write.hpp"
#include "io/io_error.hpp"
#include "io_test_support.hpp"

using namespace wetmix;
using namespace wetmix::testing;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(Summary, RoundTripsExactly) {
  TempDir dir;
  const nlohmann::json summary = {{"angle_of_repose_deg", {{"value", 0.1 + 0.2}, {"usable", true}}},
                                  {"sampler_smh", {{"cells", {0.05, 1e-300, 7.0 / 3.0}}}},
                                  {"steps", 123456789012},
                                  {"dt", 8.6e-6},
                                  {"case", "mixer — 5 mm sand"}};
  const fs::path path = dir.path() / "summary.json";
  io::write_summary_json(path, summary);
  EXPECT_FALSE(fs::exists(dir.path() / "summary.json.tmp"));
  EXPECT_EQ(io::read_json(path), summary);
  EXPECT_EQ(io::read_json(path)["angle_of_repose_deg"]["value"].get<double>(), 0.1 + 0.2);
  EXPECT_EQ(read_text(path).back(), '\n');
}

TEST(AtomicWrite, ReplacesTheFileAndLeavesNoTmp) {
  TempDir dir;
  const fs::path path = dir.path() / "notes.txt";
  io::atomic_write_text(path, "old contents that are longer");
  io::atomic_write_text(path, "new");
  EXPECT_EQ(read_text(path), "new");
  EXPECT_FALSE(fs::exists(dir.path() / "notes.txt.tmp"));
}

TEST(AtomicWrite, UnwritableFolderIsAnErrorNamingTheFile) {
  TempDir dir;
  const fs::path path = dir.path() / "missing" / "summary.json";
  try {
    io::write_summary_json(path, {{"a", 1}});
    FAIL() << "no error";
  } catch (const io::IoError& e) {
    EXPECT_EQ(e.key(), "file");
    EXPECT_NE(e.file().find("missing/summary.json"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(ReadJson, SyntaxErrorNamesTheLine) {
  TempDir dir;
  const fs::path path = dir.path() / "broken.json";
  io::atomic_write_text(path, "{\n  \"a\": 1,\n  \"b\": ]\n}\n");
  try {
    io::read_json(path);
    FAIL() << "no error";
  } catch (const io::IoError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(std::string(e.what()).rfind(path.string() + ":3: json:", 0), 0u) << e.what();
  }
}
