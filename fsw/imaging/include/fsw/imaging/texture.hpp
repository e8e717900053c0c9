#pragma once
// Texture signatures (eq. (1)) on a Haar decomposition, the ground signature from windows between
// the wheels at the bottom of the image, and the interest test (paper section 2.1.1).
#include <cstddef>
#include <cstdint>

#include "fsw/config/rangemap_config.hpp"
#include "fsw/imaging/haar.hpp"
#include "fsw/imaging/image.hpp"

namespace rovernav::imaging {

//! Mean thresholded |W| per channel (H, V, D) in 1/16 coefficient units.
struct Signature {
  std::int32_t q4[kChannelCount];
};

//! Configuration of the texture operator.
struct TextureConfig {
  std::uint8_t levels;             //!< levels summed in eq. (1), 1..kWaveletMaxLevels
  std::int16_t noise_threshold;    //!< |W| below this counts as zero, >= 0
  PixelRect ground;                //!< image region assumed to be obstacle-free ground
  std::uint16_t ground_window_px;  //!< side of the square windows tiling `ground`, >= 2
  float band_k;                    //!< interesting outside mean +- band_k * spread, > 0
  std::int32_t min_spread_q4;      //!< floor of the spread (1/16 units), >= 0
};

//! The defaults for a flight image (ground: the centre bottom between the wheels).
TextureConfig default_texture_config(std::uint16_t width_px, std::uint16_t height_px);

//! The ground's signature statistics and the band outside which a point is interesting.
struct GroundBand {
  Signature mean;
  Signature spread;  //!< standard deviation over the windows, before the min_spread floor
  Signature low;
  Signature high;
  std::uint16_t windows;
};

//! Why an image's texture could not be analysed.
enum class TextureStatus : std::uint8_t {
  kOk = 0,
  kLevelsMismatch = 1,  //!< the decomposition has fewer levels than the configuration asks
  kGroundOutside = 2,   //!< the ground region does not lie inside the image
  kNoGroundWindow = 3,  //!< not one ground window fits in the ground region
};

//! Texture operator over one decomposition (the left image's).
class TextureAnalyser {
 public:
  TextureAnalyser() = default;
  //! False (and unconfigured) on an invalid configuration.
  bool configure(const TextureConfig& config);
  //! Takes the decomposition over (it must outlive the analysis) and computes the ground band.
  //! Each detail band's rows become running sums of their thresholded |W| (modulo 2^16 in the
  //! int16 slots), so that a signature's window costs two reads a row; the plane's `levels`
  //! becomes 0, since it is no longer a decomposition (a second analysis needs a new one).
  TextureStatus analyse(WaveletPlane* decomposition);
  //! Eq. (1) at image pixel (x, y), which lies inside the analysed image.
  Signature signature(std::uint16_t x_px, std::uint16_t y_px) const;
  //! True when the signature leaves the ground band in any channel.
  bool is_interesting(const Signature& signature) const;
  //! The ground band of the last analyse().
  const GroundBand& ground() const { return ground_; }
  //! The configuration in use.
  const TextureConfig& config() const { return config_; }

 private:
  TextureConfig config_{};
  WaveletPlane plane_{};
  //! plane_.band() of each channel and level, fixed per plane and read by every signature().
  BandRect bands_[kChannelCount][config::kWaveletMaxLevels]{};
  GroundBand ground_{};
  bool configured_ = false;
  bool analysed_ = false;
};

}  // namespace rovernav::imaging
