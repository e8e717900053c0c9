#pragma once
// Zhang's (1994) adaptive maximum distance D_max for the matches of eqs. (6)-(7): after each
// iteration, from the mean mu and standard deviation sigma of the matched distances and the data
// resolution D,
//   mu < D:  D_max = mu + 3 sigma    (the registration is quite good)
//   mu < 3D: D_max = mu + 2 sigma    (still good)
//   mu < 6D: D_max = mu + sigma      (not too bad)
//   else:    D_max = xi              (really bad: the valley of the distance histogram)
#include <cstddef>
#include <cstdint>

namespace rovernav::registration {

//! Which of Zhang's four cases chose D_max.
enum class ThresholdCase : std::uint8_t {
  kQuiteGood = 0,  //!< mu < D
  kStillGood = 1,  //!< D <= mu < 3D
  kNotTooBad = 2,  //!< 3D <= mu < 6D
  kReallyBad = 3,  //!< mu >= 6D: D_max = xi
};
constexpr std::size_t kThresholdCases = 4;  //!< number of ThresholdCase values

//! Zhang's case for a mean matched distance `mu_m` at data resolution `resolution_m` (> 0).
ThresholdCase threshold_case(double mu_m, double resolution_m);

//! The next D_max in metres for `which` case; `xi_m` is used only in kReallyBad.
double next_max_distance_m(ThresholdCase which, double mu_m, double sigma_m, double xi_m);

//! Zhang's xi from a histogram of matched distances (`bins` bins of `bin_width_m` from 0): the
//! upper edge of the valley after the first peak (peaks below a fifth of the highest are noise;
//! counts are smoothed 1-2-1 first). Without a valley, the histogram's upper edge.
double histogram_valley_m(const std::uint32_t* counts, std::size_t bins, double bin_width_m);

}  // namespace rovernav::registration
