#pragma once
// The one numeric CSV reader (track spectra and irregularities, `flexrail analyze` inputs): a
// header line of column names, then rows of numbers separated by commas. Blank lines are
// skipped; lines starting with '#' are comments, and a comment of the form "# key: value" is also
// kept as a directive (e.g. "# psd_unit: m^2/(rad/m)"). Every cell must be a finite number.
// Every error names the file, the line and the offending text.
#include <map>
#include <string>
#include <vector>

namespace flexrail {

struct CsvTable {
  std::string path;
  std::vector<std::string> names;            // header, trimmed, no two alike
  std::vector<std::vector<double>> columns;  // columns[j][i]: row i of column j
  std::vector<int> lines;                    // file line of each row (1-based)
  std::map<std::string, std::string> directives;

  std::size_t rows() const { return lines.size(); }
  int find(const std::string& name) const;  // index of a column, or -1
  bool has(const std::string& name) const { return find(name) >= 0; }
  // A column that must exist: Error "file: missing column 'name' (columns are: ...)".
  const std::vector<double>& column(const std::string& name) const;
};

CsvTable read_csv_table(const std::string& path);

}  // namespace flexrail
