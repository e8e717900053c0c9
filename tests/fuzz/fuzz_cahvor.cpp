// libFuzzer target: arbitrary text through fsw/camera's CAHVOR parser (camera::parse_cahvor, which
// the tools' read_cahvor_file and the flight loader call) and its number reader. Asserted for
// every input:
// - a refusal leaves the model as it was and names a line the text has (or 0);
// - an acceptance gives error line 0 and a model validate_cahvor accepts, with finite fields
//   and both dimensions >= 1, that write_cahvor writes within kCahvorTextCapacity and that
//   parses back to the same values;
// - wherever a number may start (the text's start, after a blank or '='), a number
//   parse_decimal reads is bit for bit what glibc's strtod reads from the same characters when
//   it has at most 19 significant digits (the reader keeps 19), and within one ulp of it when
//   it has more.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "fsw/camera/cahvor.hpp"
#include "fsw/config/camera_config.hpp"
#include "fuzz_require.hpp"

namespace {

using rovernav::camera::Cahvor;
using rovernav::camera::ParseStatus;

bool finite(const Eigen::Vector3d& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

bool same_values(const Cahvor& a, const Cahvor& b) {
  return a.c == b.c && a.a == b.a && a.h == b.h && a.v == b.v && a.o == b.o && a.r == b.r &&
         a.width_px == b.width_px && a.height_px == b.height_px;
}

// Significant digits of a decimal's mantissa: from its first non-zero digit to the exponent.
int significant_digits(const char* text, std::size_t size) {
  int digits = 0;
  for (std::size_t i = 0; i < size && text[i] != 'e' && text[i] != 'E'; ++i) {
    if (text[i] >= '0' && text[i] <= '9' && (digits > 0 || text[i] != '0')) {
      ++digits;
    }
  }
  return digits;
}

void check_decimals(const char* text, std::size_t size) {
  static char copy[4096];
  for (std::size_t i = 0; i < size; ++i) {
    if (i > 0 && text[i - 1] != ' ' && text[i - 1] != '\t' && text[i - 1] != '=') {
      continue;
    }
    double value = 0.0;
    std::size_t consumed = 0;
    if (!rovernav::camera::parse_decimal(text + i, size - i, &value, &consumed)) {
      continue;
    }
    FUZZ_REQUIRE(consumed >= 1 && consumed <= size - i);
    if (consumed >= sizeof copy) {
      continue;
    }
    std::memcpy(copy, text + i, consumed);
    copy[consumed] = '\0';
    char* end = nullptr;
    const double expected = std::strtod(copy, &end);
    FUZZ_REQUIRE(end == copy + consumed);
    if (significant_digits(copy, consumed) <= 19) {
      FUZZ_REQUIRE(std::memcmp(&expected, &value, sizeof value) == 0);
    } else {
      FUZZ_REQUIRE(value == expected || value == std::nextafter(expected, 0.0) ||
                   value == std::nextafter(expected, 2.0 * expected));
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  Cahvor model;
  std::memset(&model, 0xA5, sizeof model);
  unsigned char before[sizeof model];
  std::memcpy(before, &model, sizeof model);
  std::uint32_t line = 12345;
  const ParseStatus status = rovernav::camera::parse_cahvor(text, size, &model, &line);
  check_decimals(text, size);
  if (status != ParseStatus::kOk) {
    FUZZ_REQUIRE(status >= ParseStatus::kNotCahvor && status <= ParseStatus::kInconsistent);
    FUZZ_REQUIRE(std::memcmp(before, &model, sizeof model) == 0);
    std::size_t lines = 1;
    for (std::size_t i = 0; i < size; ++i) {
      lines += text[i] == '\n' ? 1U : 0U;
    }
    FUZZ_REQUIRE(line <= lines);
    return 0;
  }
  FUZZ_REQUIRE(line == 0);
  FUZZ_REQUIRE(rovernav::camera::validate_cahvor(model) == ParseStatus::kOk);
  FUZZ_REQUIRE(finite(model.c) && finite(model.a) && finite(model.h) && finite(model.v) &&
               finite(model.o) && finite(model.r));
  FUZZ_REQUIRE(model.width_px >= 1 && model.height_px >= 1);

  char written[rovernav::config::kCahvorTextCapacity];
  const std::size_t length = rovernav::camera::write_cahvor(model, written, sizeof written);
  FUZZ_REQUIRE(length > 0 && length < sizeof written);
  Cahvor again;
  std::uint32_t again_line = 0;
  FUZZ_REQUIRE(rovernav::camera::parse_cahvor(written, length, &again, &again_line) ==
               ParseStatus::kOk);
  FUZZ_REQUIRE(same_values(again, model));
  return 0;
}
