#pragma once
// A small numeric CSV reader for measurement and peer tables: one header row, then numbers.

#include <filesystem>
#include <string>
#include <vector>

namespace wetmix::validate {

struct CsvTable {
  std::filesystem::path file;
  std::vector<std::string> columns;
  int header_line = 0;                    // the file line of the header row
  std::vector<std::vector<double>> rows;  // rows[i][j] is column j of data row i
  std::vector<int> row_lines;             // the file line of each data row (1-based)

  // Index of a column, or -1.
  int column_index(const std::string& name) const;
  // Column values; throws casefile::InputError naming the column when it is missing.
  std::vector<double> column(const std::string& name) const;
};

// Reads FILE. Blank lines and lines starting with '#' are skipped; cells are trimmed. Throws
// casefile::InputError (file, line, column name) for a missing file, an empty header, a row
// of the wrong width or a cell that is not a finite number.
CsvTable read_csv(const std::filesystem::path& file);

// Splits one CSV line at commas (no quoting: these tables hold numbers and plain names).
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace wetmix::validate
