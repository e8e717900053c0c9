#pragma once
// Whole-file reading, atomic writing and output folders for the host tools: an output file either
// appears complete or not at all (written to a temporary file beside it, then renamed).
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

//! Creates the folder `path` unless it already is one; on failure *error =
//! "<path>: cannot create the output folder (<why>)".
bool make_output_dir(const std::string& path, std::string* error);

//! "<prefix>-YYYYmmdd-HHMMSS" in local time now: the default name of a new output folder.
std::string timestamped_dir_name(const std::string& prefix);

}  // namespace rovernav::tools
