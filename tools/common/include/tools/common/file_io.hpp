#pragma once
// Whole-file reading and atomic writing for the host tools: an output file either appears
// complete or not at all (written to a temporary file beside it, then renamed).
#include <cstddef>
#include <string>

namespace rovernav::tools {

//! Reads a whole file (at most max_bytes); on failure *error = "<path>: <problem>".
bool read_file(const std::string& path, std::string* contents, std::string* error,
               std::size_t max_bytes = std::size_t{1} << 30);

//! Writes contents to path through a temporary file in the same directory and a rename; on
//! failure nothing is left behind and *error = "<path>: <problem>".
bool write_file_atomically(const std::string& path, const std::string& contents,
                           std::string* error);

}  // namespace rovernav::tools
