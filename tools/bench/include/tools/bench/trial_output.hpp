#pragma once
// Output of the bench trials (host only): the per-trial CSV, the plots (gnuplot, pngcairo) like
// the paper's Figs. 16-19, and table.csv plus a terminal table beside the paper's Table 1.
// Every writer reports a clear error and leaves no partial file behind (temp file + rename).
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "fsw/geometry/pose2.hpp"
#include "host_sim/sim/world.hpp"

namespace rovernav::bench {

//! Header line of the per-trial CSV.
extern const char* const kTrialCsvHeader;
//! Header line of table.csv.
extern const char* const kTableCsvHeader;

//! One navigation iteration of a trial.
struct TrialRecord {
  int iteration;                  //!< 0 = the start, then 1, 2, ...
  geometry::Pose2 truth;          //!< ground truth (the paper's sky camera)
  geometry::Pose2 filter;         //!< Kalman-filtered estimate
  geometry::Pose2 dead_reckoned;  //!< dead reckoning alone
  double p_xx_m2;                 //!< filter covariance diagonal
  double p_yy_m2;
  double p_tt_rad2;
  std::string step;    //!< motion made this iteration, e.g. forward, turn_left, turn_right, none
  std::string vision;  //!< vision status this iteration, e.g. ok, failed
  //! Registration measured a motion since the reference (used, rejected or implausible); the
  //! three motions below are then in the rover frame at the reference.
  bool motion_measured = false;
  geometry::Pose2 vision_motion{0.0, 0.0, 0.0};  //!< what registration measured
  geometry::Pose2 wheel_motion{0.0, 0.0, 0.0};   //!< the wheels less the mean slip (ICP's guess)
  geometry::Pose2 true_motion{0.0, 0.0, 0.0};    //!< what the rover did (ground truth)
  std::uint32_t registration_matches = 0;        //!< registration's pairs
  double vision_noise_scale = 1.0;               //!< the filter's scale on R (1 if not fused)
  int landmark_fixes = 0;    //!< rocks, rows and walls the filter fused this iteration
  bool relocalised = false;  //!< of which a lost filter's fix on a wall
};

//! Per-step error of the motions registration measured and the filter used, against the truth
//! (and the wheels' over the same steps, for comparison): root mean square per component, and
//! the mean heading error (its bias) by the step that made the motion.
struct MotionErrorStats {
  //! The step kinds whose heading bias is kept: forward, turn_left, turn_right.
  static constexpr int kStepKinds = 3;
  int steps = 0;  //!< registrations used by the filter
  double vision_dx_rms_m = 0.0;
  double vision_dy_rms_m = 0.0;
  double vision_dtheta_rms_rad = 0.0;
  double wheel_dx_rms_m = 0.0;
  double wheel_dy_rms_m = 0.0;
  double wheel_dtheta_rms_rad = 0.0;
  //! Per step kind: used registrations after it, and their mean heading error (rad, CCW).
  int kind_steps[kStepKinds] = {0, 0, 0};
  double vision_dtheta_mean_rad[kStepKinds] = {0.0, 0.0, 0.0};
  //! Registration's capture range in the loop: the used registrations by how far the
  //! prediction's heading change (wheels less the mean slip, ICP's guess) missed the true one,
  //! below kMissEdgesRad[0], between the edges, and from kMissEdgesRad[1] up; their count and
  //! heading rms error (rad).
  static constexpr int kMissBins = 3;
  static constexpr double kMissEdgesRad[2] = {0.04, 0.08};
  int miss_steps[kMissBins] = {0, 0, 0};
  double miss_vision_dtheta_rms_rad[kMissBins] = {0.0, 0.0, 0.0};
};

//! The statistics over the records whose vision is "used"; a motion's step is the one the record
//! before it chose.
MotionErrorStats summarize_motion_errors(const std::vector<TrialRecord>& records);

//! The header of motion_errors.csv.
extern const char* const kMotionErrorCsvHeader;

//! Writes motion_errors.csv: one line per (trial name, statistics).
bool write_motion_error_csv(const std::string& path,
                            const std::vector<std::pair<std::string, MotionErrorStats>>& rows,
                            std::string* error);

//! Writes `records` as CSV (kTrialCsvHeader, one line per record) to `path`.
bool write_trial_csv(const std::string& path, const std::vector<TrialRecord>& records,
                     std::string* error);

//! An obstacle ellipse as the planner sees it (semi-axes a >= b, tilt CCW from +X).
struct ObstacleEllipse {
  double x_m;
  double y_m;
  double a_m;
  double b_m;
  double tilt_rad;
};

//! Writes the designated obstacles as rovernav-plan reads them (header kind,x_m,y_m,a_m,b_m,
//! tilt_deg; equal semi-axes are a cylinder), so that the planner can be replayed alone.
bool write_obstacle_csv(const std::string& path, const std::vector<ObstacleEllipse>& obstacles,
                        std::string* error);

//! The rocks taller than the world's clearance as circular obstacles (a = b = radius +
//! inflate_m), e.g. for the planner's user-designated obstacles or the plot.
std::vector<ObstacleEllipse> rock_obstacles(const sim::World& world, double inflate_m);

//! True when (x_m, y_m) lies in the ellipse or on its outline.
bool ellipse_contains(const ObstacleEllipse& e, double x_m, double y_m);

//! The narrowest ellipse with centre (x_m, y_m), tilt and semi-major axis a_m that holds every
//! circle (its semi-minor axis may exceed a_m). A row of circles is a stadium: an ellipse as long
//! as the row must be fatter than the circles in its middle to hold the ones at its ends. When a
//! circle's outline reaches a_m or more from the centre along the tilt, no ellipse of that length
//! holds it and b_m is HUGE_VAL.
ObstacleEllipse ellipse_of_length(const std::vector<ObstacleEllipse>& circles, double x_m,
                                  double y_m, double tilt_rad, double a_m);

//! A point an obstacle must leave free (the start, the goal).
struct FreePoint {
  double x_m;
  double y_m;
};

//! How an operator bounds rocks that crowd together: circles closer than `gap_m` (edge to
//! edge; overlapping ones too) are grouped, and each group of two or more is bounded by one
//! ellipse (principal axes of the group, scaled until it holds every circle) -- unless that
//! ellipse would cover one of `free`, when the group's circles stay as they are. The planner's
//! flow cannot pass between obstacles that touch, and a rover led into such a gap is trapped.
std::vector<ObstacleEllipse> merge_crowded(const std::vector<ObstacleEllipse>& circles,
                                           double gap_m, const std::vector<FreePoint>& free);

//! What the trajectory plot shows besides the three trajectories.
struct TrajectoryPlot {
  std::string title;
  double pit_x_m = 9.1;
  double pit_y_m = 4.5;
  std::vector<sim::Rock> rocks;            //!< drawn to scale
  double rock_clearance_m = 0.08;          //!< taller rocks are drawn dark (obstacles)
  std::vector<ObstacleEllipse> obstacles;  //!< drawn as outlines
  bool has_goal = false;
  double goal_x_m = 0.0;
  double goal_y_m = 0.0;
};

//! Trajectories (truth, filter, dead reckoning) over the pit with rocks, obstacles, start and
//! goal, to scale (like the paper's Figs. 16, 18, 19), as PNG. Needs gnuplot (gnuplot-nox).
bool plot_trajectories(const std::string& png_path, const std::vector<TrialRecord>& records,
                       const TrajectoryPlot& plot, std::string* error);

//! Position error of filter and dead reckoning against iteration (like Fig. 17), as PNG.
bool plot_errors(const std::string& png_path, const std::vector<TrialRecord>& records,
                 const std::string& title, std::string* error);

//! Registration's capture range, as PNG: for every motion registration measured, its heading
//! error against how far the prediction (ICP's guess) missed the true heading change, with the
//! lines of a perfect registration (0) and of one that follows the guess (the diagonal); the
//! registrations the filter used apart from the rest. False when none measured a motion.
bool plot_capture(const std::string& png_path, const std::vector<TrialRecord>& records,
                  const std::string& title, std::string* error);

//! One row of table.csv.
struct TableRow {
  std::string trial;  //!< reactive, unobstructed, obstructed (or any name)
  int iterations;
  double distance_m;  //!< true path length through the recorded iterations
  double filter_max_m;
  double filter_mean_m;
  double dr_max_m;
  double dr_mean_m;
  double final_filter_m;
  double final_dr_m;
  std::string goal_reached;  //!< yes, no or n/a
  int collisions;
};

//! |estimate - truth| in the ground plane (m).
double position_error_m(const geometry::Pose2& estimate, const geometry::Pose2& truth);

//! The row for a trial: position errors |estimate - truth| over all records (max, mean, last),
//! iterations = the largest iteration number, distance = summed truth steps between records.
TableRow summarize_trial(const std::string& trial, const std::vector<TrialRecord>& records,
                         const std::string& goal_reached, int collisions);

//! Writes table.csv (kTableCsvHeader, one line per row).
bool write_table_csv(const std::string& path, const std::vector<TableRow>& rows,
                     std::string* error);

//! Prints the rows as a table beside the paper's Table 1 figures for the same trial names.
void print_table(std::FILE* out, const std::vector<TableRow>& rows);

}  // namespace rovernav::bench
