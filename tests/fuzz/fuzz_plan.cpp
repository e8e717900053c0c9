// libFuzzer target: arbitrary text through the plan command's obstacle reader
// (tools::plan::parse_obstacles_csv, which read_obstacles_csv calls on a file's text). Asserted
// for every input:
// - a refusal names the input and a line it has ("in.csv:<line>: <problem>") and leaves no rows;
// - an acceptance gives rows on increasing lines the text has, each obstacle valid for the
//   planner (planning::obstacle_valid: finite, a_m > 0, an ellipse's 0 < b_m <= a_m), a
//   cylinder's b_m equal to its a_m and its tilt zero.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz_require.hpp"
#include "tools/plan/obstacle_csv.hpp"

namespace {

using rovernav::planning::ObstacleKind;
using rovernav::tools::plan::ObstacleRow;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::size_t lines = 1;
  for (char c : text) {
    lines += c == '\n' ? 1U : 0U;
  }
  std::vector<ObstacleRow> rows(1, ObstacleRow{rovernav::planning::make_cylinder(1, 2, 3), 7});
  std::string error;
  if (!rovernav::tools::plan::parse_obstacles_csv(text, "in.csv", &rows, &error)) {
    FUZZ_REQUIRE(error.compare(0, 7, "in.csv:") == 0);
    const unsigned long line = std::strtoul(error.c_str() + 7, nullptr, 10);
    FUZZ_REQUIRE(line >= 1 && line <= lines);
    FUZZ_REQUIRE(rows.empty());
    return 0;
  }
  FUZZ_REQUIRE(error.empty());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ObstacleRow& row = rows[i];
    FUZZ_REQUIRE(row.line >= 2 && static_cast<std::size_t>(row.line) <= lines);
    FUZZ_REQUIRE(i == 0 || row.line > rows[i - 1].line);
    FUZZ_REQUIRE(rovernav::planning::obstacle_valid(row.obstacle));
    if (row.obstacle.kind == ObstacleKind::kCylinder) {
      FUZZ_REQUIRE(row.obstacle.b_m == row.obstacle.a_m && row.obstacle.tilt_rad == 0.0);
    }
  }
  return 0;
}
