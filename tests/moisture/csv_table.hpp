#pragma once
// Minimal reader for the cases/ measurement CSVs: a header row of column names, then rows of
// cells (no quoting; the files have none).

#include <string>
#include <vector>

namespace wetmix::moisture::test {

struct CsvTable {
  std::string path;
  std::vector<std::string> names;
  std::vector<std::vector<std::string>> rows;

  // The column called `name` as numbers; throws std::runtime_error for a missing column or a
  // cell that is not a number.
  std::vector<double> column(const std::string& name) const;
  // The column called `name` as text.
  std::vector<std::string> text_column(const std::string& name) const;
};

// Reads WETMIX_SOURCE_DIR/relative_path.
CsvTable read_source_csv(const std::string& relative_path);

}  // namespace wetmix::moisture::test
