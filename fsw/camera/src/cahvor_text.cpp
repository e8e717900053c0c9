// The JPL text format of CAHVOR models, read and written without strtod or printf (newlib's
// versions of both reach the allocator through their big-number helpers).
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>

#include "cahvor_internal.hpp"
#include "fsw/camera/cahvor.hpp"
#include "fsw/config/camera_config.hpp"
#include "platform/assert.hpp"

namespace rovernav::camera {

namespace {

constexpr int kMaxKeptDigits = 19;           // a uint64 holds any 19 decimal digits
constexpr int kMaxExponentMagnitude = 9999;  // beyond any double; keeps the accumulator bounded
constexpr int kExactPow10Max = 22;           // 10^0 .. 10^22 are exact doubles

const double kExactPow10[kExactPow10Max + 1] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                                1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// Double-double arithmetic (Dekker): a value hi + lo with |lo| <= ulp(hi) / 2, so that scaling
// by powers of ten loses nothing before the final rounding. The file is built with
// -ffp-contract=off: fused multiply-adds would break the error-free transformations.
struct DoubleDouble {
  double hi;
  double lo;
};

DoubleDouble quick_two_sum(double a, double b) {
  const double s = a + b;
  return DoubleDouble{s, b - (s - a)};
}

DoubleDouble two_product(double a, double b) {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  const double p = a * b;
  const double ta = kSplitter * a;
  const double a_hi = ta - (ta - a);
  const double a_lo = a - a_hi;
  const double tb = kSplitter * b;
  const double b_hi = tb - (tb - b);
  const double b_lo = b - b_hi;
  return DoubleDouble{p, ((a_hi * b_hi - p) + a_hi * b_lo + a_lo * b_hi) + a_lo * b_lo};
}

DoubleDouble dd_mul(DoubleDouble x, double y) {
  DoubleDouble p = two_product(x.hi, y);
  p.lo += x.lo * y;
  return quick_two_sum(p.hi, p.lo);
}

DoubleDouble dd_div(DoubleDouble x, double y) {
  const double q1 = x.hi / y;
  const DoubleDouble p = two_product(q1, y);
  const double remainder = ((x.hi - p.hi) - p.lo) + x.lo;
  return quick_two_sum(q1, remainder / y);
}

// Below this magnitude the splitter cannot overflow.
constexpr double kDoubleDoubleLimit = 1e290;

// Beyond this power of ten (either sign) a 19-digit mantissa's value may leave the range where
// double-double scaling is exact enough.
constexpr int kFarExp10 = 250;

// x * 10^exp10 in chunks of exact powers (a bounded loop: |exp10| <= 9999 + 19, and the loop
// stops once the value is zero or infinite).
DoubleDouble scale_pow10(DoubleDouble x, int exp10) {
  for (int i = 0; i < 500 && exp10 != 0 && x.hi != 0.0 && !std::isinf(x.hi); ++i) {
    const int chunk = exp10 > kExactPow10Max    ? kExactPow10Max
                      : exp10 < -kExactPow10Max ? -kExactPow10Max
                                                : exp10;
    const double power = kExactPow10[chunk < 0 ? -chunk : chunk];
    if (std::fabs(x.hi) >= kDoubleDoubleLimit) {
      x = DoubleDouble{chunk < 0 ? x.hi / power : x.hi * power, 0.0};  // near overflow: plain
    } else {
      x = chunk < 0 ? dd_div(x, power) : dd_mul(x, power);
    }
    exp10 -= chunk;
  }
  return x;
}

// Parses exactly `count` whitespace-separated numbers from [begin, end), allowing a trailing
// `#` comment.
bool parse_numbers(const char* begin, const char* end, double* out, std::size_t count) {
  const char* p = begin;
  for (std::size_t i = 0; i < count; ++i) {
    while (p < end && is_space(*p)) {
      ++p;
    }
    std::size_t used = 0;
    if (!parse_decimal(p, static_cast<std::size_t>(end - p), &out[i], &used)) {
      return false;
    }
    p += used;
    if (p < end && !is_space(*p) && *p != '#') {
      return false;  // the number runs into other text
    }
  }
  while (p < end && is_space(*p)) {
    ++p;
  }
  return p == end || *p == '#';
}

bool equals(const char* begin, const char* end, const char* word) {
  const char* p = begin;
  for (; p < end && *word != '\0'; ++p, ++word) {
    if (*p != *word) {
      return false;
    }
  }
  return p == end && *word == '\0';
}

enum Field : std::uint8_t { kModel, kDimensions, kC, kA, kH, kV, kO, kR, kFieldCount };

// Which field a validation failure is about (kFieldCount when it is about several).
ParseStatus validate_detail(const Cahvor& m, Field* field) {
  *field = kFieldCount;
  if (m.width_px == 0 || m.height_px == 0) {
    *field = kDimensions;
    return ParseStatus::kBadDimensions;
  }
  const Eigen::Vector3d* vectors[] = {&m.c, &m.a, &m.h, &m.v, &m.o, &m.r};
  for (const Eigen::Vector3d* vec : vectors) {
    if (!vec->allFinite()) {
      return ParseStatus::kInconsistent;
    }
  }
  if (std::fabs(m.a.norm() - 1.0) > config::kCahvorUnitTolerance) {
    *field = kA;
    return ParseStatus::kInconsistent;
  }
  if (std::fabs(m.o.norm() - 1.0) > config::kCahvorUnitTolerance || !(m.o.dot(m.a) > 0.0)) {
    *field = kO;
    return ParseStatus::kInconsistent;
  }
  const double hv = m.h.norm() * m.v.norm();
  if (!(std::fabs(m.a.dot(m.h.cross(m.v))) > config::kCahvorMinIndependence * hv)) {
    return ParseStatus::kInconsistent;
  }
  if (!(1.0 + m.r(0) > 0.0)) {
    *field = kR;
    return ParseStatus::kInconsistent;
  }
  return ParseStatus::kOk;
}

// Decimal digits of |v| rounded to `precision` significant digits: *digits, with the value
// digits[0].digits[1..] x 10^*exp10. Returns false for non-finite input.
bool decimal_digits(double v, int precision, std::uint64_t* digits, int* exp10) {
  if (!std::isfinite(v) || v <= 0.0) {
    return false;
  }
  int e = static_cast<int>(std::floor(std::log10(v)));
  const std::uint64_t low = static_cast<std::uint64_t>(kExactPow10[precision - 1]);
  const std::uint64_t high = static_cast<std::uint64_t>(kExactPow10[precision]);
  // Values past kDoubleDoubleLimit are scaled 2^512 lower and values below 1 / kDoubleDoubleLimit
  // 2^512 higher, and moved back (exactly) after, so that the scaling keeps double-double's
  // precision (parse_decimal does the same).
  const double pre = v >= kDoubleDoubleLimit        ? 0x1p-512
                     : v < 1.0 / kDoubleDoubleLimit ? 0x1p512
                                                    : 1.0;
  const double post = 1.0 / pre;
  // log10 may be off by one near powers of ten: two corrections at most.
  for (int attempt = 0; attempt < 3; ++attempt) {
    // The nearest integer to the exact-ish hi + lo (hi is integral once above 2^53).
    DoubleDouble scaled = scale_pow10(DoubleDouble{v * pre, 0.0}, precision - 1 - e);
    scaled = DoubleDouble{scaled.hi * post, scaled.lo * post};
    const double whole = std::round(scaled.hi);
    const double fraction = (scaled.hi - whole) + scaled.lo;
    const std::uint64_t n = static_cast<std::uint64_t>(
        static_cast<std::int64_t>(whole) + static_cast<std::int64_t>(std::round(fraction)));
    if (n >= high) {
      ++e;
    } else if (n < low) {
      --e;
    } else {
      *digits = n;
      *exp10 = e;
      return true;
    }
  }
  return false;
}

// Writes digits (precision of them, trailing zeros dropped) as fixed or scientific notation.
std::size_t format_digits(bool negative, std::uint64_t digits, int precision, int exp10, char* out,
                          std::size_t capacity) {
  char text[20];
  int count = precision;
  for (int i = precision - 1; i >= 0; --i) {
    text[i] = static_cast<char>('0' + digits % 10);
    digits /= 10;
  }
  while (count > 1 && text[count - 1] == '0') {
    --count;
  }
  char buffer[40];
  std::size_t n = 0;
  if (negative) {
    buffer[n++] = '-';
  }
  if (exp10 >= -5 && exp10 < 17) {
    if (exp10 < 0) {
      buffer[n++] = '0';
      buffer[n++] = '.';
      for (int i = 0; i < -exp10 - 1; ++i) {
        buffer[n++] = '0';
      }
      for (int i = 0; i < count; ++i) {
        buffer[n++] = text[i];
      }
    } else {
      for (int i = 0; i <= exp10; ++i) {
        buffer[n++] = (i < count) ? text[i] : '0';
      }
      if (count > exp10 + 1) {
        buffer[n++] = '.';
        for (int i = exp10 + 1; i < count; ++i) {
          buffer[n++] = text[i];
        }
      }
    }
  } else {
    buffer[n++] = text[0];
    if (count > 1) {
      buffer[n++] = '.';
      for (int i = 1; i < count; ++i) {
        buffer[n++] = text[i];
      }
    }
    buffer[n++] = 'e';
    int e = exp10;
    if (e < 0) {
      buffer[n++] = '-';
      e = -e;
    }
    char exp_text[4];
    int exp_count = 0;
    do {
      exp_text[exp_count++] = static_cast<char>('0' + e % 10);
      e /= 10;
    } while (e > 0 && exp_count < 4);
    while (exp_count > 0) {
      buffer[n++] = exp_text[--exp_count];
    }
  }
  if (n > capacity) {
    return 0;
  }
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = buffer[i];
  }
  return n;
}

// Appends text to a bounded buffer; false (and nothing more written) once it would overflow.
class Writer {
 public:
  Writer(char* buffer, std::size_t capacity) : buffer_(buffer), capacity_(capacity) {}

  void text(const char* s) {
    for (; *s != '\0'; ++s) {
      put(*s);
    }
  }

  void put(char c) {
    if (ok_ && size_ < capacity_) {
      buffer_[size_++] = c;
    } else {
      ok_ = false;
    }
  }

  void number(double v) {
    if (!ok_) {
      return;
    }
    const std::size_t n = internal::format_decimal(v, buffer_ + size_, capacity_ - size_);
    if (n == 0) {
      ok_ = false;
    }
    size_ += n;
  }

  void unsigned_number(std::uint32_t v) {
    char digits[10];
    int count = 0;
    do {
      digits[count++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v > 0 && count < 10);
    while (count > 0) {
      put(digits[--count]);
    }
  }

  void vector_line(const char* key, const Eigen::Vector3d& vec) {
    text(key);
    text(" =");
    for (int i = 0; i < 3; ++i) {
      put(' ');
      number(vec(i));
    }
    put('\n');
  }

  bool ok() const { return ok_; }
  std::size_t size() const { return size_; }

 private:
  char* buffer_;
  std::size_t capacity_;
  std::size_t size_ = 0;
  bool ok_ = true;
};

}  // namespace

namespace internal {

std::size_t format_decimal(double v, char* out, std::size_t capacity) {
  if (!std::isfinite(v)) {
    return 0;
  }
  if (v == 0.0) {
    if (capacity < 1) {
      return 0;
    }
    out[0] = '0';
    return 1;
  }
  const bool negative = v < 0.0;
  const double magnitude = std::fabs(v);
  // The shortest of 15, 16, 17 significant digits that reads back as the same double.
  std::size_t n = 0;
  for (int precision = 15; precision <= 17; ++precision) {
    std::uint64_t digits = 0;
    int exp10 = 0;
    if (!decimal_digits(magnitude, precision, &digits, &exp10)) {
      return 0;
    }
    n = format_digits(negative, digits, precision, exp10, out, capacity);
    if (n == 0) {
      return 0;
    }
    double back = 0.0;
    std::size_t used = 0;
    if (parse_decimal(out, n, &back, &used) && used == n && back == v) {
      return n;
    }
  }
  return n;  // 17 digits: within a few ulp even when not exact
}

}  // namespace internal

bool parse_decimal(const char* text, std::size_t length, double* value, std::size_t* consumed) {
  RN_ASSERT(value != nullptr && consumed != nullptr);
  RN_ASSERT(text != nullptr || length == 0);
  std::size_t i = 0;
  bool negative = false;
  if (i < length && (text[i] == '+' || text[i] == '-')) {
    negative = text[i] == '-';
    ++i;
  }
  std::uint64_t mantissa = 0;
  int kept = 0;
  int exp10 = 0;
  bool any_digit = false;
  for (; i < length && is_digit(text[i]); ++i) {
    any_digit = true;
    if (kept < kMaxKeptDigits && (mantissa != 0 || text[i] != '0')) {
      mantissa = mantissa * 10 + static_cast<std::uint64_t>(text[i] - '0');
      ++kept;
    } else if (kept >= kMaxKeptDigits) {
      ++exp10;  // digits past the 19th only scale the value
    }
  }
  if (i < length && text[i] == '.') {
    ++i;
    for (; i < length && is_digit(text[i]); ++i) {
      any_digit = true;
      if (kept < kMaxKeptDigits) {
        if (mantissa != 0 || text[i] != '0') {
          mantissa = mantissa * 10 + static_cast<std::uint64_t>(text[i] - '0');
          ++kept;
        }
        --exp10;
      }
    }
  }
  if (!any_digit) {
    return false;
  }
  if (i < length && (text[i] == 'e' || text[i] == 'E')) {
    std::size_t j = i + 1;
    bool exp_negative = false;
    if (j < length && (text[j] == '+' || text[j] == '-')) {
      exp_negative = text[j] == '-';
      ++j;
    }
    int exponent = 0;
    bool exp_digit = false;
    for (; j < length && is_digit(text[j]); ++j) {
      exp_digit = true;
      if (exponent < kMaxExponentMagnitude) {
        exponent = exponent * 10 + (text[j] - '0');
      }
    }
    if (!exp_digit) {
      return false;  // "1e" or "1e+" is not a number
    }
    exp10 += exp_negative ? -exponent : exponent;
    i = j;
  }
  double result = 0.0;
  if (mantissa != 0) {
    // The 64-bit mantissa as an exact double-double.
    const double hi = static_cast<double>(mantissa);
    const std::uint64_t hi_int = static_cast<std::uint64_t>(hi);
    const double lo = (mantissa >= hi_int) ? static_cast<double>(mantissa - hi_int)
                                           : -static_cast<double>(hi_int - mantissa);
    // Far from 1 the value is scaled in double-double 2^512 nearer (past kDoubleDoubleLimit the
    // splitter would overflow, near the smallest normals the low part would lose bits) and moved
    // back at the end: powers of two are exact there, so the result is rounded once, as strtod's.
    // A subnormal result is rounded once too, half to even on its grid of 2^-1074.
    const bool large = exp10 > kFarExp10;
    const bool small = exp10 < -kFarExp10;
    if (large || small) {
      const double pre = large ? 0x1p-512 : 0x1p512;
      const DoubleDouble scaled = scale_pow10(DoubleDouble{hi * pre, lo * pre}, exp10);
      result = (scaled.hi + scaled.lo) / pre;
      if (small && scaled.hi + scaled.lo < 0x1p-510) {  // below 2^-1022 once moved back
        const double h = scaled.hi * 0x1p562;           // in units of 2^-1074, exactly
        const double l = scaled.lo * 0x1p562;
        const double whole = std::floor(h);
        const double above_half = (h - whole) - 0.5;  // exact; |l| is below its spacing
        const bool odd = std::fmod(whole, 2.0) != 0.0;
        const bool up = above_half > 0.0 || (above_half == 0.0 && (l > 0.0 || (l == 0.0 && odd)));
        result = (whole + (up ? 1.0 : 0.0)) * 0x1p-1074;
      }
    } else {
      const DoubleDouble scaled = scale_pow10(DoubleDouble{hi, lo}, exp10);
      result = scaled.hi + scaled.lo;
    }
    if (!std::isfinite(result)) {
      return false;
    }
  }
  *value = negative ? -result : result;
  *consumed = i;
  return true;
}

const char* parse_status_name(ParseStatus status) {
  switch (status) {
    case ParseStatus::kOk:
      return "ok";
    case ParseStatus::kNotCahvor:
      return "not a CAHVOR model";
    case ParseStatus::kMissingField:
      return "missing field";
    case ParseStatus::kBadNumber:
      return "bad number";
    case ParseStatus::kBadDimensions:
      return "bad dimensions";
    case ParseStatus::kInconsistent:
      return "inconsistent model";
  }
  return "unknown status";
}

ParseStatus validate_cahvor(const Cahvor& m) {
  Field field = kFieldCount;
  return validate_detail(m, &field);
}

ParseStatus parse_cahvor(const char* text, std::size_t length, Cahvor* model,
                         std::uint32_t* error_line) {
  RN_ASSERT(model != nullptr && error_line != nullptr);
  RN_ASSERT(text != nullptr || length == 0);
  *error_line = 0;
  std::uint32_t field_line[kFieldCount] = {};
  Cahvor m;
  m.c.setZero();
  m.a.setZero();
  m.h.setZero();
  m.v.setZero();
  m.o.setZero();
  m.r.setZero();
  m.width_px = 0;
  m.height_px = 0;
  Eigen::Vector3d* const field_vector[kFieldCount] = {nullptr, nullptr, &m.c, &m.a,
                                                      &m.h,    &m.v,    &m.o, &m.r};
  const char* const field_key[kFieldCount] = {"Model", "Dimensions", "C", "A", "H", "V", "O", "R"};
  bool is_cahv = false;

  std::size_t pos = 0;
  std::uint32_t line = 0;
  while (pos < length) {  // bounded: pos advances by at least one character per line
    ++line;
    const char* begin = text + pos;
    while (pos < length && text[pos] != '\n') {
      ++pos;
    }
    const char* end = text + pos;
    if (pos < length) {
      ++pos;
    }
    while (begin < end && is_space(*begin)) {
      ++begin;
    }
    while (end > begin && is_space(end[-1])) {
      --end;
    }
    if (begin == end || *begin == '#') {
      continue;
    }
    const char* equals_sign = begin;
    while (equals_sign < end && *equals_sign != '=') {
      ++equals_sign;
    }
    if (equals_sign == end) {
      continue;  // e.g. the rows of a covariance matrix under `S =`
    }
    const char* key_end = equals_sign;
    while (key_end > begin && is_space(key_end[-1])) {
      --key_end;
    }
    int field = kFieldCount;
    for (int f = 0; f < kFieldCount; ++f) {
      if (equals(begin, key_end, field_key[f])) {
        field = f;
      }
    }
    if (field == kFieldCount) {
      continue;  // S, Hs, Hc, Vs, Vc, Theta, ...: not needed
    }
    if (field_line[field] != 0) {
      *error_line = line;
      return ParseStatus::kInconsistent;  // given twice
    }
    field_line[field] = line;
    const char* value = equals_sign + 1;
    while (value < end && is_space(*value)) {
      ++value;
    }
    if (field == kModel) {
      const char* token_end = value;
      while (token_end < end && !is_space(*token_end) && *token_end != '=' && *token_end != ',') {
        ++token_end;
      }
      if (equals(value, token_end, "CAHV")) {
        is_cahv = true;
      } else if (!equals(value, token_end, "CAHVOR")) {
        *error_line = line;
        return ParseStatus::kNotCahvor;
      }
    } else if (field == kDimensions) {
      double size[2] = {0.0, 0.0};
      const bool parsed = parse_numbers(value, end, size, 2);
      for (double s : size) {
        if (!parsed || !(s >= 1.0 && s <= 65535.0) || s != std::floor(s)) {
          *error_line = line;
          return ParseStatus::kBadDimensions;
        }
      }
      m.width_px = static_cast<std::uint16_t>(size[0]);
      m.height_px = static_cast<std::uint16_t>(size[1]);
    } else {
      double xyz[3] = {0.0, 0.0, 0.0};
      if (!parse_numbers(value, end, xyz, 3)) {
        *error_line = line;
        return ParseStatus::kBadNumber;
      }
      *field_vector[field] = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
    }
  }

  if (field_line[kModel] == 0) {
    return ParseStatus::kNotCahvor;
  }
  if (is_cahv) {
    for (int f : {kO, kR}) {
      if (field_line[f] != 0) {
        *error_line = field_line[f];
        return ParseStatus::kInconsistent;  // a CAHV model has no O or R
      }
    }
    m.o = m.a;
    m.r.setZero();
  }
  for (int f = kDimensions; f < kFieldCount; ++f) {
    if (field_line[f] == 0 && !(is_cahv && (f == kO || f == kR))) {
      return ParseStatus::kMissingField;
    }
  }
  Field bad = kFieldCount;
  const ParseStatus status = validate_detail(m, &bad);
  if (status != ParseStatus::kOk) {
    *error_line = (bad == kFieldCount) ? 0 : field_line[bad];
    return status;
  }
  *model = m;
  return ParseStatus::kOk;
}

std::size_t write_cahvor(const Cahvor& m, char* buffer, std::size_t capacity) {
  RN_ASSERT(buffer != nullptr || capacity == 0);
  Writer out(buffer, capacity);
  out.text("Model = CAHVOR = perspective, distortion\nDimensions = ");
  out.unsigned_number(m.width_px);
  out.put(' ');
  out.unsigned_number(m.height_px);
  out.put('\n');
  out.vector_line("C", m.c);
  out.vector_line("A", m.a);
  out.vector_line("H", m.h);
  out.vector_line("V", m.v);
  out.vector_line("O", m.o);
  out.vector_line("R", m.r);
  const std::size_t size = out.size();
  if (!out.ok()) {
    return 0;
  }
  if (size < capacity) {
    buffer[size] = '\0';
  }
  return size;
}

}  // namespace rovernav::camera
