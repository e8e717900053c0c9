#pragma once
// The pipeline's scratch: the working arrays of the stages the sequencer runs one after another
// in an iteration, overlaid in one region. The range map's arrays (wavelet plane, interest-point
// bitmaps) are dead once its map is made; registration's (near points, k-d tree, matches, target
// normals) are dead once it has measured. Each stage claims the region from its owner
// (platform/scratch.hpp) for one call, so an overlap is a fatal assertion, not corrupt data.
#include "fsw/rangemap/generator.hpp"
#include "fsw/registration/registration_stage.hpp"

namespace rovernav::navigation {

//! Plain data; a static instance lives in .bss.
union PipelineScratch {
  rangemap::FlightGeneratorBuffers range_map;
  registration::RegistrationScratch registration;
};

}  // namespace rovernav::navigation
