#pragma once
// The replay command: runs the flight state estimator (fsw/estimation) over recorded motion
// steps, as an operator does to tune the filter's gains on telemetry.
#include <ostream>

namespace rovernav::replay {

//! Exit statuses of the command.
enum ExitStatus : int {
  kExitOk = 0,            //!< states written
  kExitBadInput = 1,      //!< the input file is unreadable or malformed; no output written
  kExitUsage = 2,         //!< bad command line; no output written
  kExitOutputFailed = 3,  //!< the output could not be written; no output left behind
};

//! Runs the command with the given arguments (argv[0] is the program name); the summary goes to
//! out, errors to err. Returns an ExitStatus.
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace rovernav::replay
