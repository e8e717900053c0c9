#pragma once
// Adaptive range-map generation (paper section 2.1.5): Haar wavelet of the left image, ground
// signature, interest points at stepsize 16 over the region of interest, correlation along the
// epipolar line with subpixel refinement, triangulation, then adaptive mesh refinement: around
// every point nearer than the danger distance the area of stepsize^2 is searched again at
// stepsize / 2, level by level down to the requested level (16, 8, 4, 2, 1).
#include <cstddef>
#include <cstdint>

#include "fsw/config/rangemap_config.hpp"
#include "fsw/events/events.hpp"
#include "fsw/imaging/haar.hpp"
#include "fsw/imaging/image.hpp"
#include "fsw/imaging/texture.hpp"
#include "fsw/rangemap/range_map.hpp"
#include "fsw/rangemap/triangulator.hpp"
#include "fsw/stereo/epipolar.hpp"
#include "fsw/stereo/matcher.hpp"

namespace rovernav::rangemap {

enum EventId : std::uint16_t {
  kEventMapDone = events::kRangeMapBase + 1,        //!< arg0 accepted points, arg1 candidates
  kEventCapacityFull = events::kRangeMapBase + 2,   //!< arg0 capacity, arg1 level stepsize
  kEventRejectedInput = events::kRangeMapBase + 3,  //!< arg0 GenerateStatus, arg1 width
};

//! Pipeline parameters.
struct GeneratorConfig {
  imaging::TextureConfig texture;
  stereo::MatchConfig match;
  imaging::PixelRect roi;      //!< where interest points are searched (clipped to the image)
  std::uint8_t final_step_px;  //!< the requested level: 16, 8, 4, 2 or 1
  double danger_distance_m;    //!< points nearer than this (range from the left camera) refine
  bool refine_all;             //!< refine every interesting point (a rectified pair: no range)
  double min_range_m;          //!< triangulated points outside [min, max] are rejected
  double max_range_m;
};

//! The flight defaults for an image of width x height (a Level-4 map, ranges from fsw/config).
GeneratorConfig default_generator_config(std::uint16_t width_px, std::uint16_t height_px);

//! Why a pair was refused (no map produced).
enum class GenerateStatus : std::uint8_t {
  kOk = 0,
  kSizeMismatch = 1,    //!< the two images differ in size
  kImageTooLarge = 2,   //!< bigger than this instance's static buffers
  kImageTooSmall = 3,   //!< too small for the wavelet levels
  kGroundOutside = 4,   //!< the ground region does not fit in the image
  kNoGroundWindow = 5,  //!< no ground window fits in the ground region
};

//! Short lower-case name of a status.
const char* generate_status_name(GenerateStatus status);

//! Static buffers a generator works in (set up by StaticRangeMapGenerator).
struct GeneratorWorkspace {
  std::int16_t* coeffs;
  std::size_t coeff_capacity;
  std::int16_t* line;
  std::size_t line_capacity;
  std::uint32_t* visited_bits;  //!< texture already evaluated
  std::uint32_t* pending_bits;  //!< interesting, awaiting correlation
  std::uint32_t* refine_bits;   //!< refine around this point at the finer levels
  std::size_t bit_words;        //!< words in each bitmap
  std::uint16_t max_width_px;
  std::uint16_t max_height_px;
};

//! The pipeline over caller-provided buffers; use StaticRangeMapGenerator<Traits>.
class RangeMapGenerator {
 public:
  RangeMapGenerator(const RangeMapGenerator&) = delete;
  RangeMapGenerator& operator=(const RangeMapGenerator&) = delete;

  //! Runs the whole pipeline on a pair into `map`. `triangulator` is null for a rectified pair
  //! (then the map is not metric). On anything but kOk the map is left empty.
  GenerateStatus generate(const imaging::GreyView& left, const imaging::GreyView& right,
                          const stereo::EpipolarGeometry& geometry,
                          const Triangulator* triangulator, RangeMap* map);

  // The stages generate() runs, public for benchmarks: begin(), then per level
  // find_interest_points(), correlate(), triangulate(), until next_level() is false.
  //! Checks the pair, decomposes the left image and computes the ground band; empties `map`.
  GenerateStatus begin(const imaging::GreyView& left, const imaging::GreyView& right,
                       const stereo::EpipolarGeometry& geometry, const Triangulator* triangulator,
                       RangeMap* map);
  //! Marks the current level's interesting points (grid at Level 16, refinement below).
  void find_interest_points();
  //! Correlates the marked points into the map.
  void correlate();
  //! Triangulates the current level's matches, drops the failures, marks the dangerous points.
  void triangulate();
  //! Moves to the next finer level; false when the requested level is done.
  bool next_level();
  //! The current level's stepsize.
  std::uint8_t step_px() const { return step_px_; }
  //! The texture operator of the current pair (ground band, signatures).
  const imaging::TextureAnalyser& texture() const { return texture_; }
  //! The configuration in use.
  const GeneratorConfig& config() const { return config_; }

 protected:
  RangeMapGenerator() = default;
  ~RangeMapGenerator() = default;
  //! False (and unconfigured) on an invalid configuration or workspace.
  bool configure_with(const GeneratorConfig& config, const GeneratorWorkspace& workspace);

 private:
  bool test_bit(const std::uint32_t* bits, int x, int y) const;
  void set_bit(std::uint32_t* bits, int x, int y) const;
  void clear_bit(std::uint32_t* bits, int x, int y) const;
  void examine(int x, int y);
  void reject(RejectReason reason);
  void add_stage_time(Stage stage, std::uint64_t start_ns);

  GeneratorConfig config_{};
  GeneratorWorkspace workspace_{};
  imaging::TextureAnalyser texture_;
  stereo::Matcher matcher_;
  bool configured_ = false;
  bool running_ = false;
  // The current pair.
  imaging::GreyView left_{};
  imaging::GreyView right_{};
  const stereo::EpipolarGeometry* geometry_ = nullptr;
  const Triangulator* triangulator_ = nullptr;
  RangeMap* map_ = nullptr;
  imaging::PixelRect roi_{};
  std::uint8_t step_px_ = 0;
  std::size_t level_begin_ = 0;  //!< first map entry of the current level
  bool capacity_reported_ = false;
};

//! A generator's working arrays for images up to Traits::kMaxWidthPx x kMaxHeightPx, apart from
//! it so that the owner places them (a static generator, or a stage's scratch). Plain data.
template <class Traits>
struct GeneratorBuffers {
  using Wavelet = imaging::WaveletBuffers<Traits::kMaxWidthPx, Traits::kMaxHeightPx>;
  static constexpr std::size_t kBitWords =
      (std::size_t{Traits::kMaxWidthPx} * Traits::kMaxHeightPx + 31U) / 32U;
  Wavelet wavelet;
  std::uint32_t visited[kBitWords];
  std::uint32_t pending[kBitWords];
  std::uint32_t refine[kBitWords];

  //! The workspace over these arrays.
  GeneratorWorkspace workspace() {
    return GeneratorWorkspace{
        wavelet.coeffs, Wavelet::kCoeffs, wavelet.line, Wavelet::kLine,      visited,
        pending,        refine,           kBitWords,    Traits::kMaxWidthPx, Traits::kMaxHeightPx};
  }
};

//! A generator with static buffers for images up to Traits::kMaxWidthPx x kMaxHeightPx.
template <class Traits>
class StaticRangeMapGenerator final : public RangeMapGenerator {
 public:
  StaticRangeMapGenerator() = default;
  //! False (and unconfigured) on an invalid configuration.
  bool configure(const GeneratorConfig& config) {
    return configure_with(config, buffers_.workspace());
  }
  //! Bytes of static storage of this instance.
  static constexpr std::size_t static_bytes() { return sizeof(StaticRangeMapGenerator); }

 private:
  GeneratorBuffers<Traits> buffers_;
};

//! A generator working in arrays its owner lends it (a stage's scratch, held for each call).
class LentBuffersRangeMapGenerator final : public RangeMapGenerator {
 public:
  LentBuffersRangeMapGenerator() = default;
  //! The arrays to work in; configure() again after.
  void lend(const GeneratorWorkspace& workspace) { lent_ = workspace; }
  //! False (and unconfigured) on an invalid configuration or no lent arrays.
  bool configure(const GeneratorConfig& config) {
    return lent_.coeffs != nullptr && configure_with(config, lent_);
  }

 private:
  GeneratorWorkspace lent_{};
};

//! The flight stage's working arrays (256 x 243).
using FlightGeneratorBuffers = GeneratorBuffers<config::FlightRangeMapTraits>;
//! The flight instance's type (256 x 243).
using FlightRangeMapGenerator = StaticRangeMapGenerator<config::FlightRangeMapTraits>;
//! The host tools' instance type (up to 1024 x 1024).
using ToolRangeMapGenerator = StaticRangeMapGenerator<config::ToolRangeMapTraits>;

}  // namespace rovernav::rangemap
