#pragma once
// obs.csv: header `kind,x_m,y_m,a_m,b_m,tilt_deg`, one obstacle per row. kind is `cylinder`
// (radius a_m; b_m and tilt_deg ignored, may be empty) or `ellipse` (semi-axes a_m >= b_m > 0,
// major axis tilt_deg counter-clockwise from +X). Blank lines and lines starting with # are
// skipped.
#include <string>
#include <vector>

#include "fsw/planning/potential_flow.hpp"

namespace rovernav::tools::plan {

struct ObstacleRow {
  planning::Obstacle obstacle;
  int line;  //!< 1-based line in the file
};

//! Parses CSV text; false with a message naming `name`, the line and the problem on bad input.
bool parse_obstacles_csv(const std::string& text, const std::string& name,
                         std::vector<ObstacleRow>* rows, std::string* error);

//! Reads and parses a file; false with a message on bad input or when it cannot be read.
bool read_obstacles_csv(const std::string& path, std::vector<ObstacleRow>* rows,
                        std::string* error);

}  // namespace rovernav::tools::plan
