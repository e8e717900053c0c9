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

//! Parses the whole of text as a finite decimal number into *value; false (value unspecified)
//! when text is empty, has anything after the number, overflows or is not finite.
bool parse_number(const std::string& text, double* value);

}  // namespace rovernav::tools
