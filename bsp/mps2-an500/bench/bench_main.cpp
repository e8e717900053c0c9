// The board benchmark image: each flight stage once on data linked into flash, its cost read
// from the board's clock. Under QEMU's `-icount shift=0` one virtual nanosecond is one
// instruction, so every figure is an instruction count. Prints one line per stage,
//   STAGE name=<stage> instructions=<n> budget=<n> within=<0|1> <what it ran on>
// then `BENCH OK` and exits 0 through semihosting (non-zero when a stage could not run).
#include <cmath>
#include <cstring>

#include "board.hpp"
#include "fsw/camera/cahvor.hpp"
#include "fsw/config/budget_config.hpp"
#include "fsw/estimation/estimator.hpp"
#include "fsw/guidance/guidance.hpp"
#include "fsw/localisation/localiser.hpp"
#include "fsw/navigation/scratch.hpp"
#include "fsw/navigation/sequencer.hpp"
#include "fsw/planning/planner.hpp"
#include "fsw/rangemap/range_map_stage.hpp"
#include "fsw/registration/point_cloud.hpp"
#include "fsw/registration/registration_stage.hpp"
#include "platform/board_hooks.hpp"
#include "platform/console.hpp"
#include "platform/time.hpp"

namespace rovernav::embedded {
extern const std::uint8_t stop0_left[], stop0_right[], stop1_left[], stop1_right[];
extern const std::uint16_t stop0_left_width_px, stop0_left_height_px, stop0_right_width_px,
    stop0_right_height_px, stop1_left_width_px, stop1_left_height_px, stop1_right_width_px,
    stop1_right_height_px;
extern const char left_cahvor[], right_cahvor[];
}  // namespace rovernav::embedded

namespace {

using namespace rovernav;

// The synthetic terrain's sampling: at most 12,000 points on a grid 0.8-3.8 m ahead.
constexpr std::size_t kTerrainPoints = 12'000;
static_assert(kTerrainPoints <= config::kRegistrationCapacityPoints, "ICP holds the terrain");

camera::Cahvor left_camera;
camera::Cahvor right_camera;
// The stages' working arrays overlaid as in the flight topology, so that the figures are its.
navigation::PipelineScratch scratch;
platform::ScratchOwner scratch_owner;
rangemap::RangeMapStage range_map_stage;
rangemap::FlightRangeMap maps[2];
registration::StaticIcp<config::kRegistrationCapacityPoints> icp;
registration::RegistrationStage registration_stage;
estimation::Estimator estimator;
planning::Planner planner;
planning::ObstacleExtractor extractor;
reactive::ReactiveAvoider avoider;
guidance::Guidance guidance;
localisation::Localiser localiser;
motion::StepExecutor step_executor;
health::FaultProtection fault_protection;
navigation::Sequencer sequencer;
Eigen::Vector3f terrain_target[kTerrainPoints];
Eigen::Vector3f terrain_source[kTerrainPoints];
bool all_ran = true;

imaging::GreyView view(const std::uint8_t* pixels) {
  return imaging::GreyView{pixels, hal::kFrameWidthPx, hal::kFrameHeightPx};
}

void report(const char* stage, std::uint64_t instructions, std::uint64_t budget, bool ran,
            const char* what, std::uint64_t count) {
  all_ran = all_ran && ran;
  platform::console_print("STAGE name=");
  platform::console_print(stage);
  platform::console_print(" instructions=");
  platform::console_print_uint(instructions);
  platform::console_print(" budget=");
  platform::console_print_uint(budget);
  platform::console_print(instructions <= budget ? " within=1 " : " within=0 ");
  platform::console_print(ran ? "" : "FAILED ");
  platform::console_print(what);
  platform::console_print_uint(count);
  platform::console_print("\n");
}

// What a registration found: its status, iterations and motion (mm, mrad).
void report_icp(const registration::Result& r) {
  platform::console_print("  icp status=");
  platform::console_print_uint(static_cast<std::uint64_t>(r.status));
  platform::console_print(" iterations=");
  platform::console_print_uint(r.iterations);
  platform::console_print(" converged=");
  platform::console_print_uint(r.converged ? 1U : 0U);
  platform::console_print(" dx_mm=");
  platform::console_print_int(static_cast<std::int64_t>(std::lround(r.dx_m * 1000.0)));
  platform::console_print(" dy_mm=");
  platform::console_print_int(static_cast<std::int64_t>(std::lround(r.dy_m * 1000.0)));
  platform::console_print(" dtheta_mrad=");
  platform::console_print_int(static_cast<std::int64_t>(std::lround(r.dtheta_rad * 1000.0)));
  platform::console_print("\n");
}

// A rocky surface (m): a gentle slope and swell with 24 rocks as round bumps 5-20 cm high and
// 10-25 cm across, placed by a fixed linear congruential sequence over the sampled patch.
double terrain_height_m(double x, double y) {
  double z = 0.02 * x + 0.03 * std::sin(1.3 * x) * std::cos(0.9 * y);
  std::uint32_t state = 12345U;
  const auto next = [&state]() {
    state = state * 1664525U + 1013904223U;
    return static_cast<double>(state >> 8) / 16777216.0;  // [0, 1)
  };
  for (int k = 0; k < 24; ++k) {
    const double rx = 0.6 + 3.6 * next();
    const double ry = -1.6 + 3.2 * next();
    const double h = 0.05 + 0.15 * next();
    const double r = 0.10 + 0.15 * next();
    const double d2 = (x - rx) * (x - rx) + (y - ry) * (y - ry);
    z += h * std::exp(-d2 / (2.0 * r * r));
  }
  return z;
}

// The terrain sampled on a rows x cols rover-frame grid of a rover at `pose` (world).
void sample_terrain(const geometry::Pose2& pose, int rows, int cols, Eigen::Vector3f* out) {
  const double c = std::cos(pose.theta_rad);
  const double s = std::sin(pose.theta_rad);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const double xr = 0.8 + 3.0 * i / (rows - 1);
      const double yr = -1.5 + 3.0 * j / (cols - 1);
      const double xw = pose.x_m + c * xr - s * yr;
      const double yw = pose.y_m + s * xr + c * yr;
      out[i * cols + j] = Eigen::Vector3f(static_cast<float>(xr), static_cast<float>(yr),
                                          static_cast<float>(terrain_height_m(xw, yw)));
    }
  }
}

// Each level on both stops' pairs; the stage is the dearer map (a stop that sees more ground
// within the refinement distance refines more points).
void bench_range_maps() {
  const std::uint8_t* pairs[2][2] = {{embedded::stop0_left, embedded::stop0_right},
                                     {embedded::stop1_left, embedded::stop1_right}};
  for (const std::uint8_t level : {std::uint8_t{4}, std::uint8_t{1}}) {
    bool ok = range_map_stage.configure(
        rangemap::RangeMapStageConfig{left_camera, right_camera, level, config::kRefineDistanceM});
    std::uint64_t dearest = 0;
    std::size_t dearest_points = 0;
    for (int stop = 0; stop < 2; ++stop) {
      const std::uint64_t t0 = platform::monotonic_ns();
      ok = ok && range_map_stage.generate(view(pairs[stop][0]), view(pairs[stop][1]), &maps[0]) ==
                     rangemap::GenerateStatus::kOk;
      const std::uint64_t t1 = platform::monotonic_ns();
      if (!ok) {
        break;  // the stage reports the failure; a stop that did not run prints nothing
      }
      if (t1 - t0 > dearest) {
        dearest = t1 - t0;
        dearest_points = maps[0].size();
      }
      platform::console_print(level == 4 ? "  rangemap_level4 stop=" : "  rangemap_level1 stop=");
      platform::console_print_uint(static_cast<std::uint64_t>(stop));
      platform::console_print(" instructions=");
      platform::console_print_uint(t1 - t0);
      platform::console_print(" points=");
      platform::console_print_uint(maps[0].size());
      for (std::size_t k = 0; k < rangemap::kStageCount; ++k) {
        platform::console_print(" ");
        platform::console_print(rangemap::stage_name(static_cast<rangemap::Stage>(k)));
        platform::console_print("=");
        platform::console_print_uint(maps[0].stats().stage_ns[k]);
      }
      platform::console_print("\n");
    }
    report(level == 4 ? "rangemap_level4" : "rangemap_level1", dearest,
           level == 4 ? config::kBudgetRangeMapLevel4 : config::kBudgetRangeMapLevel1, ok,
           "the dearer of 2 stops, points=", dearest_points);
  }
}

// ICP of rows x cols points of the terrain seen from two stops 20 cm, 2 cm and 0.05 rad apart,
// from the wheels' guess of 20 cm straight ahead, to convergence.
void bench_icp(const char* stage, int rows, int cols, std::uint64_t budget) {
  const geometry::Pose2 truth{0.2, 0.02, 0.05};
  sample_terrain(geometry::Pose2{0.0, 0.0, 0.0}, rows, cols, terrain_target);
  sample_terrain(truth, rows, cols, terrain_source);
  const std::size_t n = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  const bool configured = icp.configure(registration::default_config());
  const std::uint64_t t0 = platform::monotonic_ns();
  const registration::Result r =
      icp.register_maps(registration::PointArrayView(terrain_source, n),
                        registration::PointArrayView(terrain_target, n),
                        registration::planar_isometry(geometry::Pose2{0.2, 0.0, 0.0}));
  const std::uint64_t t1 = platform::monotonic_ns();
  const bool ok = configured && r.status == registration::Status::kOk &&
                  std::hypot(r.dx_m - truth.x_m, r.dy_m - truth.y_m) < 0.01 &&
                  std::fabs(r.dtheta_rad - truth.theta_rad) < 0.005;
  report(stage, t1 - t0, budget, ok, "synthetic terrain, points=", n);
  report_icp(r);
}

void bench_filter() {
  estimation::FilterConfig filter = estimation::default_filter_config();
  filter.p0_diag = estimation::Vector3(1e-4, 1e-4, 1e-4);
  bool ok = estimator.configure(filter);
  // One 10 ms tick of a 20 cm drive: each wheel turns about 0.06 rad.
  std::uint64_t t0 = platform::monotonic_ns();
  estimator.propagate(0.06, 0.06);
  std::uint64_t t1 = platform::monotonic_ns();
  report("filter_propagate", t1 - t0, config::kBudgetFilterPropagate, ok, "ticks=", 1);
  for (int i = 0; i < 50; ++i) {
    estimator.propagate(0.06, 0.06);
  }
  const geometry::Pose2 motion =
      geometry::relative_pose(estimator.vision_reference(), estimator.state());
  t0 = platform::monotonic_ns();
  const estimation::VisionOutcome outcome = estimator.update_vision(motion, 1.0);
  t1 = platform::monotonic_ns();
  ok = outcome.status == estimation::VisionStatus::kUsed;
  report("filter_update", t1 - t0, config::kBudgetFilterUpdate, ok, "updates=", 1);
}

void bench_planner() {
  bool ok = planner.configure(planning::default_planner_config()) && planner.set_goal(20.0, 0.5);
  // 32 obstacles, cylinders and tilted ellipses on an 8 x 4 grid 1.2 m apart.
  const geometry::Pose2 start{-1.0, 0.0, 0.0};
  for (int k = 0; k < 32; ++k) {
    const double x = 0.6 + 1.2 * (k % 8);
    const double y = -1.8 + 1.2 * (k / 8);
    const planning::Obstacle o = (k % 2 == 0) ? planning::make_cylinder(x, y, 0.3)
                                              : planning::make_ellipse(x, y, 0.4, 0.2, 0.3 * k);
    ok = ok && planner.obstacles().add_commanded(o, start) == planning::MapStatus::kAdded;
  }
  std::uint64_t t0 = platform::monotonic_ns();
  planning::PlanResult r = planner.plan(start);
  std::uint64_t t1 = platform::monotonic_ns();
  report("planner_32", t1 - t0, config::kBudgetPlanner32, ok && !r.guarded,
         "obstacles=", planner.obstacles().size());
  // In front of an obstacle, facing it: the guard searches for a safe heading.
  const geometry::Pose2 blocked{0.6 - 0.3 - config::kFlowMarginM - config::kStepClearanceM - 0.03,
                                0.6, 0.0};
  t0 = platform::monotonic_ns();
  r = planner.plan(blocked);
  t1 = platform::monotonic_ns();
  report("planner_32_guard", t1 - t0, config::kBudgetPlanner32Guard, ok && r.guarded,
         "obstacles=", planner.obstacles().size());
}

//! A frame grabber on the two stops in flash, in turn.
class FlashGrabber final : public hal::FrameGrabber {
 public:
  hal::Status acquire(std::uint8_t* left, std::uint8_t* right, std::size_t capacity_bytes,
                      hal::FrameInfo* info) override {
    const std::size_t bytes = hal::kFrameBytes;
    if (left == nullptr || right == nullptr || info == nullptr || capacity_bytes < bytes) {
      return hal::Status::kInvalidArgument;
    }
    const bool second = (frames_ % 2U) == 1U;
    std::memcpy(left, second ? embedded::stop1_left : embedded::stop0_left, bytes);
    std::memcpy(right, second ? embedded::stop1_right : embedded::stop0_right, bytes);
    info->frame_id = frames_++;
    info->width_px = hal::kFrameWidthPx;
    info->height_px = hal::kFrameHeightPx;
    return hal::Status::kOk;
  }

 private:
  std::uint32_t frames_ = 0;
};
FlashGrabber flash_grabber;

//! A drivetrain without slip whose driven wheels turn a fixed count per encoder read (per tick),
//! so that a step's rotation does not depend on how long the code between ticks takes.
class TickWheels final : public hal::MotorDrive, public hal::WheelEncoders {
 public:
  hal::Status set(hal::Side side, hal::Drive drive) override {
    drive_[static_cast<int>(side)] = drive;
    return hal::Status::kOk;
  }
  hal::Status read(hal::EncoderSample* sample) override {
    for (int side = 0; side < 2; ++side) {
      counts_[side] += drive_[side] == hal::Drive::kForward   ? kCountsPerRead
                       : drive_[side] == hal::Drive::kReverse ? -kCountsPerRead
                                                              : 0;
    }
    for (std::size_t w = 0; w < hal::kWheelCount; ++w) {
      sample->counts[w] = counts_[w / hal::kWheelsPerSide];
    }
    return hal::Status::kOk;
  }

 private:
  static constexpr std::int32_t kCountsPerRead = 16;  // about 0.2 m/s at the nominal wheel
  hal::Drive drive_[2] = {hal::Drive::kOff, hal::Drive::kOff};
  std::int32_t counts_[2] = {0, 0};
};
TickWheels wheels;

void bench_iteration() {
  bool ok = fault_protection.connect(&step_executor) &&
            guidance.connect(guidance::GuidancePorts{&planner, &extractor, &avoider}) &&
            step_executor.configure(motion::default_motion_config(&wheels, &wheels)) &&
            sequencer.connect(navigation::SequencerPorts{&flash_grabber,
                                                         &scratch.range_map.frame,
                                                         {&maps[0], &maps[1]},
                                                         &range_map_stage,
                                                         &registration_stage,
                                                         &estimator,
                                                         &localiser,
                                                         &guidance,
                                                         &step_executor,
                                                         &fault_protection,
                                                         &scratch_owner});
  // A goal straight ahead: the first step is the 20 cm drive that the second stop was taken at.
  navigation::MissionConfig mission = navigation::default_mission_config(
      left_camera, right_camera, navigation::Mode::kGoToGoal, geometry::Pose2{0.0, 0.0, 0.0});
  mission.guidance.goal_x_m = 5.0;
  mission.guidance.goal_y_m = 0.0;
  mission.range_map.level_px = 4;
  ok = ok && sequencer.configure(mission);
  // The first iteration takes the reference map; the step it starts is run out on the ticks.
  std::uint32_t tick = 0;
  for (int n = 0; ok && n < 100 && sequencer.records() < 1U; ++n) {
    (void)sequencer.step();
  }
  for (std::uint32_t n = 0; ok && n < 10'000U && step_executor.busy(); ++n) {
    step_executor.run(tick++);
  }
  // The second: acquire, range map, register, filter, plan, and the next step's command.
  const std::uint64_t t0 = platform::monotonic_ns();
  for (int n = 0; ok && n < 100 && sequencer.records() < 2U; ++n) {
    (void)sequencer.step();
  }
  const std::uint64_t t1 = platform::monotonic_ns();
  // The iteration counts whatever its registration made of the pair (the record says what).
  ok = ok && sequencer.records() == 2U;
  report("iteration_level4", t1 - t0, config::kBudgetIterationLevel4, ok,
         "range points=", sequencer.last_record().range_points);
  platform::console_print("  vision=");
  platform::console_print(navigation::vision_status_name(sequencer.last_record().vision));
  platform::console_print(" failure=");
  platform::console_print(navigation::vision_failure_name(sequencer.last_record().failure));
  platform::console_print(" icp_iterations=");
  platform::console_print_uint(sequencer.last_record().icp_iterations);
  platform::console_print(" icp_matches=");
  platform::console_print_uint(sequencer.last_record().icp_matches);
  platform::console_print(" icp_mu_mm=");
  platform::console_print_uint(
      static_cast<std::uint64_t>(std::lround(sequencer.last_record().icp_mu_m * 1000.0)));
  // Where the iteration's instructions went, stage by stage (the record's own costs).
  for (std::size_t k = 0; k < static_cast<std::size_t>(navigation::Stage::kCount); ++k) {
    platform::console_print(" ");
    platform::console_print(navigation::stage_name(static_cast<navigation::Stage>(k)));
    platform::console_print("_instructions=");
    platform::console_print_uint(sequencer.last_record().costs.ns[k]);
  }
  platform::console_print(" predicted_dx_mm=");
  platform::console_print_int(
      static_cast<std::int64_t>(std::lround(sequencer.last_record().wheel_motion.x_m * 1000.0)));
  platform::console_print("\n");
}

}  // namespace

int main() {
  bsp::timer_init();
  bsp::uart_init();
  platform::console_print("rovernav board benchmark, board mps2-an500\n");
  const std::uint16_t sizes[4][2] = {
      {embedded::stop0_left_width_px, embedded::stop0_left_height_px},
      {embedded::stop0_right_width_px, embedded::stop0_right_height_px},
      {embedded::stop1_left_width_px, embedded::stop1_left_height_px},
      {embedded::stop1_right_width_px, embedded::stop1_right_height_px}};
  bool sized = true;
  for (const auto& size : sizes) {
    sized = sized && size[0] == hal::kFrameWidthPx && size[1] == hal::kFrameHeightPx;
  }
  if (!sized) {
    platform::console_print("BENCH FAILED: the embedded pairs are not the flight cameras' size\n");
    board_halt(1);
  }
  std::uint32_t line = 0;
  const char* texts[2] = {embedded::left_cahvor, embedded::right_cahvor};
  camera::Cahvor* models[2] = {&left_camera, &right_camera};
  for (int i = 0; i < 2; ++i) {
    if (camera::parse_cahvor(texts[i], std::strlen(texts[i]), models[i], &line) !=
        camera::ParseStatus::kOk) {
      platform::console_print("BENCH FAILED: a camera model does not parse\n");
      board_halt(1);
    }
  }
  if (!range_map_stage.connect(&scratch.range_map.generator, &scratch_owner) ||
      !registration_stage.connect(&scratch.registration, &scratch_owner)) {
    platform::console_print("BENCH FAILED: the stages refuse their scratch\n");
    board_halt(1);
  }
  bench_range_maps();
  bench_icp("icp_1000", 40, 25, config::kBudgetIcp1000);
  bench_icp("icp_12000", 120, 100, config::kBudgetIcp12000);
  bench_filter();
  bench_planner();
  bench_iteration();
  bsp::print_stack_use();
  platform::console_print(all_ran ? "BENCH OK\n" : "BENCH FAILED: a stage did not run\n");
  board_halt(all_ran ? 0 : 1);
}
