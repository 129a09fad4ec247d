// The rows of a `quell sweep export` CSV by column name, for the CLI tests that read exports.
#pragma once

#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace quell {

// The rows of a CSV export (fields split at commas: the export's numbers hold none) by column
// name.
inline std::vector<std::map<std::string, std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::istringstream items(line);
    for (std::string field; std::getline(items, field, ',');) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    lines.push_back(std::move(fields));
  }
  std::vector<std::map<std::string, std::string>> rows;
  for (std::size_t r = 1; r < lines.size(); ++r) {
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < lines[0].size() && c < lines[r].size(); ++c)
      row[lines[0][c]] = lines[r][c];
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace quell
