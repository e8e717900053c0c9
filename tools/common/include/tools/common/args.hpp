#pragma once
// Command-line argument parsing shared by the tools.

namespace rovernav::tools {

//! Parses a whole decimal integer in [lo, hi] into *out; false (out unchanged) otherwise.
bool parse_int(const char* text, int lo, int hi, int* out);

}  // namespace rovernav::tools
