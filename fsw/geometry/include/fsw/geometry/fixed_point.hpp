#pragma once
// Fixed-point types for stored sensor data: a value is raw / kScale in a Storage integer, with
// checked conversion (saturating at the range, NaN kept as a reserved raw value in signed types)
// and saturating arithmetic. fsw/config/rangemap_config.hpp says which format each field uses and
// why its resolution suffices.
#include <cmath>
#include <cstdint>
#include <limits>

namespace rovernav::fixed {

//! A number raw / kScale held in Storage. In a signed Storage the most negative raw value means
//! "no value" (NaN); the range is then +-(max / kScale), symmetric.
template <class Storage, std::int32_t Scale>
class Scaled {
  static_assert(std::numeric_limits<Storage>::is_integer, "the storage is an integer");
  static_assert(sizeof(Storage) <= 2, "16-bit storage at most (the conversions use float)");
  static_assert(Scale > 0, "the scale is positive");

 public:
  static constexpr std::int32_t kScale = Scale;
  static constexpr bool kHasNaN = std::numeric_limits<Storage>::is_signed;
  static constexpr Storage kNaNRaw = kHasNaN ? std::numeric_limits<Storage>::min() : Storage{0};
  static constexpr Storage kMaxRaw = std::numeric_limits<Storage>::max();
  static constexpr Storage kMinRaw = kHasNaN ? static_cast<Storage>(-kMaxRaw) : Storage{0};
  //! The largest and smallest values held.
  static constexpr double kMax = static_cast<double>(kMaxRaw) / Scale;
  static constexpr double kMin = static_cast<double>(kMinRaw) / Scale;
  //! The step between two values.
  static constexpr double kResolution = 1.0 / Scale;

  constexpr Scaled() = default;
  //! The value nearest `v`, saturated to [kMin, kMax]; NaN stays NaN where the type holds it
  //! (else it becomes kMin). `*saturated` (when given) says whether v was outside the range.
  static Scaled from(double v, bool* saturated = nullptr) {
    bool out = false;
    Storage raw = kMinRaw;
    if (std::isnan(v)) {
      raw = kNaNRaw;
      out = !kHasNaN;
    } else if (v >= kMax) {
      raw = kMaxRaw;
      out = v > kMax;
    } else if (v <= kMin) {
      raw = kMinRaw;
      out = v < kMin;
    } else {
      raw = static_cast<Storage>(std::lround(v * Scale));
    }
    if (saturated != nullptr) {
      *saturated = out;
    }
    return from_raw(raw);
  }
  static constexpr Scaled from_raw(Storage raw) {
    Scaled s;
    s.raw_ = raw;
    return s;
  }
  //! The "no value" of a signed type.
  static constexpr Scaled nan() { return from_raw(kNaNRaw); }

  constexpr Storage raw() const { return raw_; }
  constexpr bool is_nan() const { return kHasNaN && raw_ == kNaNRaw; }
  //! The value (NaN for "no value").
  float to_float() const {
    return is_nan() ? std::numeric_limits<float>::quiet_NaN()
                    : static_cast<float>(raw_) / static_cast<float>(Scale);
  }
  double to_double() const {
    return is_nan() ? std::numeric_limits<double>::quiet_NaN()
                    : static_cast<double>(raw_) / static_cast<double>(Scale);
  }
  //! Sum and difference, saturated to the range (NaN in, NaN out).
  friend Scaled operator+(Scaled a, Scaled b) { return combine(a, b, 1); }
  friend Scaled operator-(Scaled a, Scaled b) { return combine(a, b, -1); }
  friend constexpr bool operator==(Scaled a, Scaled b) { return a.raw_ == b.raw_; }
  friend constexpr bool operator!=(Scaled a, Scaled b) { return a.raw_ != b.raw_; }

 private:
  static Scaled combine(Scaled a, Scaled b, std::int32_t sign) {
    if (a.is_nan() || b.is_nan()) {
      return nan();
    }
    const std::int32_t sum = static_cast<std::int32_t>(a.raw_) + sign * b.raw_;
    const std::int32_t clamped = sum > kMaxRaw ? kMaxRaw : (sum < kMinRaw ? kMinRaw : sum);
    return from_raw(static_cast<Storage>(clamped));
  }

  Storage raw_ = 0;
};

//! Metres as signed Q3.12: +-7.9998 m at 1/4096 m (0.24 mm), NaN kept.
using MetresQ3_12 = Scaled<std::int16_t, 4096>;
//! Pixels as unsigned Q10.6: 0 .. 1023.98 px at 1/64 px.
using PixelsQ10_6 = Scaled<std::uint16_t, 64>;

}  // namespace rovernav::fixed
