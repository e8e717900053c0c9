#include "tools/common/args.hpp"

#include <cstdlib>

#include "tools/common/csv.hpp"

namespace rovernav::tools {

bool parse_int(const char* text, int lo, int hi, int* out) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < lo || v > hi) {
    return false;
  }
  *out = static_cast<int>(v);
  return true;
}

bool parse_double(const char* text, double lo, double hi, double* out) {
  double v = 0.0;
  if (!parse_number(text, &v) || !(v >= lo && v <= hi)) {
    return false;
  }
  *out = v;
  return true;
}

}  // namespace rovernav::tools
