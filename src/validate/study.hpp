#pragma once
// The study file (docs/study-format.md): a case, an observable in its summary.json, the
// measurements it is compared with and the case paths the measurement conditions set.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wetmix::validate {

struct Condition {
  std::string case_path;  // a --set path, e.g. "materials.sand.moisture"
  std::string column;     // the measurement CSV column holding its value
};

enum class ReferenceCurve { eq11, eq12 };  // paper eq. 11 (pebbles) / eq. 12 (sand)

struct Study {
  std::filesystem::path file;  // the study file as given
  std::filesystem::path dir;   // its folder; relative paths are resolved against it
  std::filesystem::path case_file;
  std::string observable;  // dotted path into summary.json
  std::filesystem::path measurements;
  std::vector<Condition> conditions;   // sorted by case path
  double tolerance = 0.0;              // relative error at which a point fails
  int replicates = 3;                  // seeds per condition
  std::string value_column = "value";  // measured value when the CSV has no repeat_* columns
  std::vector<std::string> fixed;      // "PATH=VALUE" overrides of every run, sorted by path
  std::optional<ReferenceCurve> reference_curve;
  std::optional<std::string> regime_material;
  std::optional<std::filesystem::path> peer;  // EDEM values shown beside ours
  std::string peer_column;
  std::optional<std::filesystem::path> probe_case;
  std::map<std::string, int> key_lines;  // "study.tolerance" -> its line, for later errors
};

// Reads and checks a study file. Throws casefile::InputError ("file:line: study.key: ...") for
// invalid TOML, unknown keys, wrong types, bad values and missing files.
Study load_study(const std::filesystem::path& file);
// The same for TOML text; `file` names it and its folder resolves relative paths.
Study parse_study(const std::string& toml_text, const std::filesystem::path& file);

std::string to_string(ReferenceCurve curve);
// The curve's value at a moisture (fraction), degrees (moisture/paper_fits.hpp).
double reference_curve_value(ReferenceCurve curve, double moisture);

}  // namespace wetmix::validate
