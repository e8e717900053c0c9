#pragma once
// Instruction counting for benchmarks: each InstrSection's lifetime becomes one callgrind dump,
// named after the section, that tools/bench_instr/report_callgrind.sh turns into a table. Outside
// valgrind the client requests are no-ops, so a benchmark also runs plainly.
#include <valgrind/callgrind.h>

namespace rovernav::bench {

//! Counts the instructions executed while it is alive, as callgrind dump `name`.
class InstrSection {
 public:
  explicit InstrSection(const char* name) : name_(name) { CALLGRIND_ZERO_STATS; }
  ~InstrSection() { CALLGRIND_DUMP_STATS_AT(name_); }
  InstrSection(const InstrSection&) = delete;
  InstrSection& operator=(const InstrSection&) = delete;

 private:
  const char* name_;
};

}  // namespace rovernav::bench
