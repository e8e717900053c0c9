#pragma once
// The simulated stereo rig's camera models as files, for the tools that read recorded data
// (bench-sim-check --cameras writes them beside its rendered pairs).
#include <string>

#include "host_sim/sim/stereo_rig.hpp"

namespace rovernav::bench {

//! Writes both models of `rig` in JPL's text format (camera::write_cahvor) to the two paths, each
//! through a temp file and a rename; false with a message naming the file on failure.
bool write_cahvor_files(const sim::StereoRig& rig, const std::string& left_path,
                        const std::string& right_path, std::string* error);

}  // namespace rovernav::bench
