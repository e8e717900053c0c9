#pragma once
// Command-line argument parsing shared by the tools.

namespace rovernav::tools {

//! Parses a whole decimal integer in [lo, hi] into *out; false (out unchanged) otherwise.
bool parse_int(const char* text, int lo, int hi, int* out);

//! Parses the whole of text as a number in [lo, hi] (tools::parse_number, then the range) into
//! *out; false (out unchanged) otherwise.
bool parse_double(const char* text, double lo, double hi, double* out);

}  // namespace rovernav::tools
