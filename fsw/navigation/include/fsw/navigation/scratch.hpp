#pragma once
// The pipeline's scratch: the working arrays of the stages the sequencer runs one after another
// in an iteration, overlaid in one region. The stereo frame and the range map's arrays (wavelet
// plane, interest-point bitmaps) are dead once the map is made; registration's (near points, k-d
// tree, matches, target normals) are dead once it has measured. Each stage claims the region
// from its owner (platform/scratch.hpp) for one call, so an overlap is a fatal assertion, not
// corrupt data. The frame is written by the acquisition just before the range map, with the
// region free: the sequencer asserts that it is.
#include "fsw/navigation/mission.hpp"
#include "fsw/rangemap/generator.hpp"
#include "fsw/registration/registration_stage.hpp"

namespace rovernav::navigation {

//! What the range-map phase of an iteration works in: the acquired pair and the generator's
//! arrays.
struct RangeMapPhase {
  StereoFrame frame;
  rangemap::FlightGeneratorBuffers generator;
};

//! Plain data; a static instance lives in .bss.
union PipelineScratch {
  RangeMapPhase range_map;
  registration::RegistrationScratch registration;
};

}  // namespace rovernav::navigation
