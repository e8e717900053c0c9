#pragma once
// Capacities and defaults of the potential-flow planner and of the obstacles it gets from range
// maps (paper section 5.2). Rover constants stay in config.hpp.
#include <cstddef>
#include <cstdint>

#include "fsw/config/config.hpp"

namespace rovernav::config {

// --- Obstacle list ---------------------------------------------------------------------------
constexpr std::size_t kMaxPlanningObstacles = 32;  //!< commanded + mapped obstacles in the flow
static_assert(kMaxPlanningObstacles >= 32, "the planner must hold at least 32 obstacles");

// --- Pose uncertainty ------------------------------------------------------------------------
//! The planner grows every obstacle by this many standard deviations of how much nearer than
//! believed the pose's uncertainty lets it be (along the position ellipse's major axis): about
//! 1 % of Gaussian position errors fall outside the 3-sigma ellipse.
constexpr double kPoseUncertaintySigmas = 3.0;
//! Growths are rounded up to whole multiples of this, so that the route grid (5 cm cells) is
//! rebuilt only when a growth has changed by a fifth of a cell.
constexpr double kPoseUncertaintyQuantumM = 0.01;
//! The most standard deviations the planner grows by: beyond 5 a Gaussian error is never seen
//! (below 1e-6).
constexpr double kMaxPoseUncertaintySigmas = 5.0;

// --- Planner defaults ------------------------------------------------------------------------
constexpr double kGoalRadiusM = 0.20;  //!< the goal counts as reached this close (one step)
//! The flow sees every obstacle grown by this much, so streamlines pass just outside the guard.
constexpr double kFlowMarginM = 0.05;
//! A forward step must keep the rover centre this far outside every obstacle as the flow sees it
//! (grown by kFlowMarginM): the guard's distance from a true obstacle is the sum.
constexpr double kStepClearanceM = 0.02;
//! |velocity| / U below this is a stagnation point (so is a streamline that reverses within one
//! step): the planner nudges to the left of the goal direction.
constexpr double kStagnationRatio = 1e-3;
constexpr double kStagnationNudgeM = 0.20;  //!< sideways offset of the nudged flow evaluation
//! The guard searches headings away from a blocked streamline in steps of this (5 degrees).
constexpr double kGuardSearchStepRad = 0.08726646259971647;
constexpr std::size_t kGuardSearchSteps = 36;  //!< up to 180 degrees each way
//! A guard side is kept until the goal is this much nearer than where the guard engaged.
constexpr double kGuardReleaseM = 0.30;
//! While guarded, the heading turns back toward the goal by at most this many search steps
//! (30 degrees) per kGuardReturnDistanceM the rover has moved; it never turns back in place. A
//! boundary follower's memory: without it the first safe heading from the goal direction jumps
//! between the walls of a concave pocket and the rover goes back and forth inside it.
constexpr std::size_t kGuardReturnSteps = 6;
constexpr double kGuardReturnDistanceM = 0.10;
//! Final approach: a goal nearer than this whose straight segment is clear of every obstacle (as
//! the guard sees them) is driven to straight. Eq. (23) points the free stream from the rover to
//! the goal, so near the goal it swings by a large angle per step sideways, and with an obstacle
//! close behind the rover its cross-flow can hold the rover in a limit cycle beside the goal.
constexpr double kFinalApproachM = 1.0;
//! A forward step's tests skip an obstacle whose bounding circle is farther from the rover than
//! the step plus this: a millimetre is far above the exact test's rounding, so the skipped
//! obstacles are only ones that test would have passed.
constexpr double kStepReachSlackM = 1e-3;

// --- Route (a wavefront over the workspace, route_grid.hpp) ---------------------------------
//! When the goal is out of clear line the flow aims at the route's farthest point in clear line.
//! The route keeps out of ways narrower than this, measured after the margin and the clearance:
//! half of it is added to every obstacle on the grid (0 turns the route off).
constexpr double kRouteCorridorM = 0.10;
//! A route move into a cell nearer than this to a grown obstacle or the workspace's edge costs
//! more, up to 1.8 times at the edge, fading linearly (in whole cost units: to nothing at about
//! 0.32 m with 5 cm cells): the route keeps a berth where there is room.
constexpr double kRouteBerthM = 0.40;
constexpr double kRouteCellM = 0.05;  //!< grid cell side (m; an 8.3 x 3.7 m workspace: 166 x 74)
//! Cells in the grid; a workspace that needs more gets coarser cells.
constexpr std::size_t kRouteMaxCells = 16'384;
static_assert(kRouteMaxCells < 0xFFFF, "route cells are indexed by uint16");
//! The route starts from (and ends at) the free cell nearest the rover (the goal), if this near.
constexpr double kRouteEntryRadiusM = 0.30;

// --- Obstacles from the range map ------------------------------------------------------------
constexpr double kObstacleHeightM = 0.08;  //!< points higher above the ground fit are obstacles
constexpr double kGroundFitRangeM = 3.0;   //!< ground fit uses points nearer than this
//! Ground fits keep points this close to the last plane, above or below: the sand's relief and
//! stereo's height noise are a few centimetres, and the band stays under kObstacleHeightM.
constexpr double kGroundInlierBandM = 0.05;
static_assert(kGroundInlierBandM < kObstacleHeightM, "an obstacle point is never ground");
//! Least-squares fits, the first on the points near the rover's own ground plane z = 0.
constexpr std::size_t kGroundFitIterations = 3;
// The clustering grid, in the rover frame: x forward from kObstacleGridMinXM, y centred.
constexpr double kObstacleGridCellM = 0.10;
constexpr double kObstacleGridMinXM = -1.0;
constexpr std::size_t kObstacleGridCellsX = 64;   //!< -1.0 .. 5.4 m forward
constexpr std::size_t kObstacleGridCellsY = 100;  //!< -5.0 .. 5.0 m lateral
constexpr std::size_t kObstacleGridCells = kObstacleGridCellsX * kObstacleGridCellsY;
static_assert(kObstacleGridMinXM + kObstacleGridCellsX * kObstacleGridCellM >= kMaxRangeM,
              "the clustering grid must reach the stereo search's farthest range");
static_assert(kObstacleGridCells < 32'768, "grid labels are int16");
constexpr std::size_t kMaxClustersPerMap = 32;    //!< clusters kept from one range map
constexpr std::uint32_t kMinClusterPoints = 4;    //!< smaller clusters are noise
constexpr double kMinObstacleSemiAxisM = 0.05;    //!< before inflation by the rover half width
constexpr std::size_t kEllipseMergeSamples = 32;  //!< boundary samples per ellipse when merging

}  // namespace rovernav::config
