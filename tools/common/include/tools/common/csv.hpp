#pragma once
// Reading the fields of CSV lines for the host tools (no quoting: the project's CSVs hold numbers
// and bare words).
#include <string>
#include <vector>

namespace rovernav::tools {

//! s without leading and trailing blanks (space, tab, CR, LF).
std::string trim(const std::string& s);

//! The comma-separated fields of one line, as written (an empty line is one empty field).
std::vector<std::string> split_fields(const std::string& line);

//! A CSV file read whole: the header is its first line with text, the rows every later line with
//! text (a CR before the LF dropped), split into fields, with its line number (1-based).
struct CsvRow {
  int line;
  std::vector<std::string> fields;
};
struct CsvTable {
  std::vector<std::string> header;
  std::vector<CsvRow> rows;
};

//! Reads and splits path; false when it cannot be read ("<path>: <problem>") or holds no line
//! with text ("<path>: empty file").
bool read_csv_table(const std::string& path, CsvTable* table, std::string* error);

//! Where the header names `name` (the last such column), or -1.
int column_index(const CsvTable& table, const std::string& name);

//! Parses the whole of text as a finite decimal number into *value; false (value unspecified)
//! when text is empty, has anything after the number, overflows or is not finite.
bool parse_number(const std::string& text, double* value);

}  // namespace rovernav::tools
