#include "common/csv_table.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>

#include "common/error.hpp"

namespace flexrail {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

int CsvTable::find(const std::string& name) const {
  for (std::size_t j = 0; j < names.size(); ++j)
    if (names[j] == name) return static_cast<int>(j);
  return -1;
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
  const int j = find(name);
  if (j < 0) fail("{}: missing column '{}' (columns are: {})", path, name, fmt::join(names, ", "));
  return columns[static_cast<std::size_t>(j)];
}

CsvTable read_csv_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail("{}: cannot open the file", path);
  CsvTable t;
  t.path = path;
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto colon = line.find(':');
      if (colon != std::string::npos) {
        const std::string key = trim(line.substr(1, colon - 1));
        if (!key.empty() && key.find(' ') == std::string::npos)
          t.directives[key] = trim(line.substr(colon + 1));
      }
      continue;
    }
    const auto fields = split(line);
    if (t.names.empty()) {
      for (std::size_t j = 0; j < fields.size(); ++j) {
        if (fields[j].empty())
          fail("{}: line {}: header column {} has no name ('{}')", path, line_no, j + 1, line);
        for (std::size_t k = 0; k < j; ++k)
          if (fields[k] == fields[j])
            fail("{}: line {}: column '{}' appears twice in the header", path, line_no, fields[j]);
      }
      t.names = fields;
      t.columns.resize(fields.size());
      continue;
    }
    if (fields.size() != t.names.size())
      fail("{}: line {}: {} values, expected {} (one per header column)", path, line_no,
           fields.size(), t.names.size());
    for (std::size_t j = 0; j < fields.size(); ++j) {
      double v = 0.0;
      const auto& f = fields[j];
      const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (ec != std::errc() || ptr != f.data() + f.size() || f.empty())
        fail("{}: line {}: column '{}': '{}' is not a number", path, line_no, t.names[j], f);
      if (!std::isfinite(v))
        fail("{}: line {}: column '{}': value '{}' is not finite", path, line_no, t.names[j], f);
      t.columns[j].push_back(v);
    }
    t.lines.push_back(line_no);
  }
  if (t.names.empty()) fail("{}: no header line (expected column names)", path);
  return t;
}

}  // namespace flexrail
