#pragma once
// The replay command's input: recorded motion steps as CSV (the header kStepsHeader, then one row
// per step), read and checked row by row. Separate from replay.cpp so that its fuzz harness
// (tests/fuzz/fuzz_replay.cpp) tests this very reader without the filter.
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "fsw/geometry/pose2.hpp"

namespace rovernav::replay {

//! The input's header line, exactly (blanks around it are trimmed).
constexpr const char* kStepsHeader =
    "step,dphi_left_rad,dphi_right_rad,vision_dx_m,vision_dy_m,vision_dtheta_rad";

//! One motion step of the input.
struct Step {
  long long step;          //!< increasing from row to row
  double dphi_left_rad;    //!< finite, at most kEstimationMaxWheelRotationPerCallRad in magnitude
  double dphi_right_rad;   //!< likewise
  bool has_vision;         //!< false when the three vision cells are empty
  geometry::Pose2 vision;  //!< finite; zero without vision
};

//! Reads and checks every row of `in` (the text of the file `name`), appending to *steps; false
//! with one message "rovernav-replay: <name>:<line>: <problem>\n" on err at the first bad row.
bool read_steps(std::istream& in, const std::string& name, std::vector<Step>* steps,
                std::ostream& err);

//! Opens `path` and reads it as above ("... <path>: cannot open for reading" when it cannot).
bool read_steps_file(const std::string& path, std::vector<Step>* steps, std::ostream& err);

}  // namespace rovernav::replay
