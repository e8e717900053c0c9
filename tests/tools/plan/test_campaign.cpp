// The closed-loop campaign of issue 6: 1,000 seeded random fields in the 9.1 x 4.5 m pit (3 to 12
// obstacles, every gap >= 0.5 m, goals reachable), the planner and step choice with an ideal
// motion model, bounded by the pit's walls. Requirement: >= 99 % reach the goal, none ever enters
// an obstacle or crosses a wall.
// ROVERNAV_CAMPAIGN_FIRST_SEED and ROVERNAV_CAMPAIGN_FIELDS run another seed range (default 0 and
// 1000), e.g. from build/host-release for a larger campaign.
#include <cstdio>
#include <cstdlib>

#include "tools/plan/closed_loop.hpp"
#include "tools/plan/random_field.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::tools::plan;

TEST_GROUP(ClosedLoopCampaign){};

namespace {
int env_int(const char* name, int fallback) {
  const char* text = std::getenv(name);
  return (text != nullptr && std::atoi(text) > 0) ? std::atoi(text) : fallback;
}
}  // namespace

TEST(ClosedLoopCampaign, ThousandSeededPitFields) {
  const int first_seed = env_int("ROVERNAV_CAMPAIGN_FIRST_SEED", 0);
  const int kFields = env_int("ROVERNAV_CAMPAIGN_FIELDS", 1000);
  int reached = 0;
  int entered = 0;
  int left_pit = 0;
  long steps = 0;
  double ratio_sum = 0.0;
  unsigned long plans = 0;
  unsigned long guarded = 0;
  unsigned long nudged = 0;
  unsigned long final_approach = 0;
  unsigned long routed = 0;
  for (int seed = first_seed; seed < first_seed + kFields; ++seed) {
    // GIVEN the field of this seed
    const Field f = generate_field(static_cast<std::uint64_t>(seed));
    // WHEN the rover plans and steps until the goal or 1,500 steps
    LoopOptions options;
    options.max_steps = 1500;
    options.bounded = true;  // the pit's walls
    options.workspace = planning::Workspace{0.0, 0.0, 9.1, 4.5};
    const LoopResult r = run_closed_loop(f.obstacles, f.start, f.goal_x_m, f.goal_y_m, options);
    plans += r.stats.plans;
    guarded += r.stats.guarded;
    nudged += r.stats.nudges;
    final_approach += r.stats.final_approaches;
    routed += r.stats.routed;
    entered += (r.entered_obstacle >= 0) ? 1 : 0;
    bool out = false;
    for (const PathRow& row : r.rows) {
      out = out || row.pose.x_m < 0.0 || row.pose.x_m > 9.1 || row.pose.y_m < 0.0 ||
            row.pose.y_m > 4.5;
    }
    left_pit += out ? 1 : 0;
    if (r.end == LoopEnd::kReached) {
      ++reached;
      steps += static_cast<long>(r.rows.size()) - 1;
      ratio_sum += r.path_length_m / r.straight_line_m;
    } else {
      std::printf("\nseed %d not reached: %s", seed, r.reason.c_str());
    }
  }
  std::printf(
      "\nclosed loop, %d fields from seed %d: reached %d (%.1f %%), entered an obstacle %d, mean "
      "path / "
      "straight line %.4f, mean steps %.1f, crossed the pit wall line %d; guarded plans %.2f %%, "
      "nudged %.2f %%, final approach %.2f %%, aimed along the route %.2f %%\n",
      kFields, first_seed, reached, 100.0 * reached / kFields, entered, ratio_sum / reached,
      static_cast<double>(steps) / reached, left_pit, 100.0 * guarded / plans,
      100.0 * nudged / plans, 100.0 * final_approach / plans, 100.0 * routed / plans);
  // THEN at least 99 % reach the goal, no step ever enters an obstacle or leaves the pit
  LONGS_EQUAL(0, entered);
  LONGS_EQUAL(0, left_pit);
  CHECK(reached >= kFields * 99 / 100);
}
