#pragma once
// The rangemap command: the flight range-map pipeline on a recorded stereo pair, with its
// outputs (PLY points, CSV matches, an overlay of the interest points) and a summary.
#include <cstdint>
#include <ostream>
#include <string>

#include "fsw/rangemap/range_map.hpp"
#include "tools/common/image_io.hpp"

namespace rovernav::rangemap_tool {

//! Exit statuses of the command.
enum ExitStatus : int {
  kExitOk = 0,            //!< map made, outputs written
  kExitBadInput = 1,      //!< an input file is unreadable, malformed or inconsistent; no output
  kExitUsage = 2,         //!< bad command line; no output written
  kExitOutputFailed = 3,  //!< an output could not be written; no output left behind
};

//! Runs the command (argv[0] is the program name); the summary goes to out, errors to err.
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

//! The matches as CSV: header `xl_px,yl_px,xr_px,yr_px,score,level`, one row per point.
std::string matches_csv(const rangemap::RangeMap& map);

//! The points as a binary little-endian PLY (float x, y, z in metres); the map is metric.
std::string points_ply(const rangemap::RangeMap& map);

//! The left image with each point of the map marked (white, larger for coarser levels).
tools::GreyImage overlay(const tools::GreyImage& left, const rangemap::RangeMap& map);

}  // namespace rovernav::rangemap_tool
