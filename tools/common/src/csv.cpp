#include "tools/common/csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "tools/common/file_io.hpp"

namespace rovernav::tools {

std::string trim(const std::string& s) {
  const char* const blanks = " \t\r\n";
  const std::size_t first = s.find_first_not_of(blanks);
  if (first == std::string::npos) {
    return std::string();
  }
  const std::size_t last = s.find_last_not_of(blanks);
  return s.substr(first, last - first + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) {
      return fields;
    }
    start = comma + 1;
  }
}

bool parse_number(const std::string& text, double* value) {
  if (text.empty()) {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(*value);
}

bool read_csv_table(const std::string& path, CsvTable* table, std::string* error) {
  std::string text;
  if (!read_file(path, &text, error)) {
    return false;
  }
  *table = CsvTable{};
  bool have_header = false;
  std::size_t pos = 0;
  int line_number = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    end = end == std::string::npos ? text.size() : end;
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    if (line.empty()) {
      continue;
    }
    if (!have_header) {
      have_header = true;
      table->header = split_fields(line);
    } else {
      table->rows.push_back(CsvRow{line_number, split_fields(line)});
    }
  }
  if (!have_header) {
    *error = path + ": empty file";
    return false;
  }
  return true;
}

int column_index(const CsvTable& table, const std::string& name) {
  int index = -1;
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    index = table.header[c] == name ? static_cast<int>(c) : index;
  }
  return index;
}

}  // namespace rovernav::tools
