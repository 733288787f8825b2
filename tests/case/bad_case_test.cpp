// The bad-input corpus: every file in bad_cases/ has one fault. Its first line is
// "# expect: <substring of the message>"; "# set: PATH=VALUE" lines are applied as overrides;
// the faulty line ends with "# <- here" ("# at: FILE:LINE" when the fault is in another file).
// Without a marker the error carries no line: an override (when there are "# set:" lines) or
// the whole file.
#include <gtest/gtest.h>

#include <fstream>

#include "case_test_support.hpp"

namespace wetmix::casefile {
namespace {

struct Expectation {
  std::string substring;
  std::vector<std::string> overrides;
  int line = 0;             // 0: no line
  std::string file_suffix;  // the file the error names
};

Expectation read_expectation(const std::filesystem::path& file) {
  std::ifstream in(file);
  Expectation e;
  e.file_suffix = file.filename().string();
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.starts_with("# expect: ")) e.substring = line.substr(10);
    if (line.starts_with("# set: ")) e.overrides.push_back(line.substr(7));
    if (line.starts_with("# at: ")) {
      const std::string at = line.substr(6);
      e.file_suffix = at.substr(0, at.rfind(':'));
      e.line = std::stoi(at.substr(at.rfind(':') + 1));
    }
    if (line.ends_with("# <- here")) e.line = number;
  }
  return e;
}

std::vector<std::string> bad_case_names() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(test::bad_cases_dir())) {
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class BadCase : public ::testing::TestWithParam<std::string> {};

TEST_P(BadCase, ThrowsOneLineErrorAtTheFault) {
  const std::filesystem::path file = test::bad_cases_dir() / (GetParam() + ".toml");
  const Expectation expected = read_expectation(file);
  ASSERT_FALSE(expected.substring.empty()) << file << " lacks its # expect: line";
  try {
    load_case(file, expected.overrides, test::test_schema());
    FAIL() << file << " was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(expected.substring), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_TRUE(e.file().ends_with(expected.file_suffix)) << what;
    EXPECT_EQ(e.line(), expected.line) << what;
    EXPECT_EQ(!e.override_path().empty(), !expected.overrides.empty()) << what;
    if (e.line() > 0) {
      EXPECT_TRUE(what.starts_with(e.file() + ":" + std::to_string(e.line()) + ": ")) << what;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadCase, ::testing::ValuesIn(bad_case_names()),
                         [](const auto& test_info) { return test_info.param; });

TEST(BadCaseCorpus, HasAtLeastThirtyCases) {
  EXPECT_GE(bad_case_names().size(), 30u);
}

TEST(BadCaseCorpus, MissingCaseFileIsAnInputError) {
  EXPECT_THROW(load_case(test::data_file("no_such_case.toml")), InputError);
}

}  // namespace
}  // namespace wetmix::casefile
