// The host side of rovernav-plan: obs.csv parsing, the random pit fields, the closed loop.
#include <cmath>
#include <string>
#include <vector>

#include "tools/plan/closed_loop.hpp"
#include "tools/plan/obstacle_csv.hpp"
#include "tools/plan/random_field.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::tools::plan;

namespace {

const std::string kHeader = "kind,x_m,y_m,a_m,b_m,tilt_deg\n";

std::string parse_error(const std::string& text) {
  std::vector<ObstacleRow> rows;
  std::string error;
  CHECK_FALSE(parse_obstacles_csv(text, "obs.csv", &rows, &error));
  CHECK(rows.empty());
  return error;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Brute force: the smallest distance between 360 boundary samples of each ellipse.
double sampled_gap(const planning::Obstacle& a, const planning::Obstacle& b) {
  double best = INFINITY;
  for (int i = 0; i < 360; ++i) {
    const double s = 2.0 * geometry::kPi * i / 360.0;
    const planning::Complex pa =
        planning::Complex(a.x_m, a.y_m) +
        planning::Complex(a.a_m * std::cos(s), a.b_m * std::sin(s)) * std::polar(1.0, a.tilt_rad);
    for (int j = 0; j < 360; ++j) {
      const double t = 2.0 * geometry::kPi * j / 360.0;
      const planning::Complex pb =
          planning::Complex(b.x_m, b.y_m) +
          planning::Complex(b.a_m * std::cos(t), b.b_m * std::sin(t)) * std::polar(1.0, b.tilt_rad);
      best = std::fmin(best, std::abs(pa - pb));
    }
  }
  return best;
}

}  // namespace

TEST_GROUP(ObstacleCsv){};

TEST(ObstacleCsv, ParsesCylindersAndTiltedEllipses) {
  std::vector<ObstacleRow> rows;
  std::string error;
  const std::string text = kHeader +
                           "# a comment\n"
                           "cylinder,1.5,2.0,0.4,,\n"
                           "\n"
                           "ellipse, 3.0 ,1.0,0.8,0.3,90\r\n";
  CHECK(parse_obstacles_csv(text, "obs.csv", &rows, &error));
  LONGS_EQUAL(2, static_cast<long>(rows.size()));
  CHECK(rows[0].obstacle.kind == planning::ObstacleKind::kCylinder);
  DOUBLES_EQUAL(0.4, rows[0].obstacle.b_m, 0.0);
  LONGS_EQUAL(3, rows[0].line);
  CHECK(rows[1].obstacle.kind == planning::ObstacleKind::kEllipse);
  DOUBLES_EQUAL(geometry::kPi / 2.0, rows[1].obstacle.tilt_rad, 1e-15);
  LONGS_EQUAL(5, rows[1].line);
}

TEST(ObstacleCsv, AnyFiniteTiltGivesAValidObstacle) {
  // GIVEN tilts of many turns, up to the largest double (1e308 degrees overflowed to an infinite
  // tilt in radians, an obstacle the planner cannot use)
  std::vector<ObstacleRow> rows;
  std::string error;
  const std::string text = kHeader + "ellipse,0,0,1,0.5,1e308\nellipse,0,0,1,0.5,-1.7e308\n" +
                           "ellipse,0,0,1,0.5,405\nellipse,0,0,1,0.5,-30\n";
  // WHEN parsed THEN every obstacle is valid, a whole turn changes nothing, and tilts within a
  // turn are as before
  CHECK(parse_obstacles_csv(text, "obs.csv", &rows, &error));
  LONGS_EQUAL(4, static_cast<long>(rows.size()));
  for (const ObstacleRow& row : rows) {
    CHECK(planning::obstacle_valid(row.obstacle));
  }
  DOUBLES_EQUAL(geometry::kPi / 4.0, rows[2].obstacle.tilt_rad, 1e-15);
  DOUBLES_EQUAL(-30.0 * geometry::kPi / 180.0, rows[3].obstacle.tilt_rad, 0.0);
}

TEST(ObstacleCsv, NamesTheLineAndTheProblem) {
  CHECK(has(parse_error(kHeader + "box,1,1,1,1,0\n"), "obs.csv:2: unknown kind 'box'"));
  CHECK(has(parse_error(kHeader + "ellipse,1,1,0.3,0.5,0\n"), "obs.csv:2: b_m (0.5) > a_m (0.3)"));
  CHECK(has(parse_error(kHeader + "cylinder,1,1,-0.3,,\n"), "a_m is negative"));
  CHECK(has(parse_error(kHeader + "ellipse,1,1,0.5,-0.1,0\n"), "b_m is negative"));
  CHECK(has(parse_error(kHeader + "cylinder,1,1,0,,\n"), "a_m must be > 0"));
  CHECK(has(parse_error(kHeader + "ellipse,1,1,0.5,0,0\n"), "b_m must be > 0"));
  CHECK(has(parse_error(kHeader + "ellipse,1,x,0.5,0.2,0\n"), "y_m 'x' is not a finite number"));
  CHECK(has(parse_error(kHeader + "ellipse,1,1,0.5,0.2\n"), "expected 6 comma-separated fields"));
  CHECK(has(parse_error("kind,x,y,a,b,tilt\n"), "obs.csv:1: the header must be"));
  CHECK(has(parse_error(""), "empty file"));
  CHECK(has(parse_error(kHeader + "cylinder,1,1,0.3,,\nellipse,1,1,0.5,,0\n"), "obs.csv:3:"));
}

TEST(ObstacleCsv, ReportsAMissingFile) {
  std::vector<ObstacleRow> rows;
  std::string error;
  CHECK_FALSE(read_obstacles_csv("/nonexistent/obs.csv", &rows, &error));
  CHECK(has(error, "cannot open /nonexistent/obs.csv"));
}

TEST_GROUP(RandomField){};

TEST(RandomField, FieldsHaveTheSpecifiedShape) {
  // GIVEN the first 40 seeds  THEN 3..12 obstacles inside the 9.1 x 4.5 m pit, gaps >= 0.5 m
  // (checked by brute force, independently of the generator), start and goal clear
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Field f = generate_field(seed);
    CHECK(f.obstacles.size() >= 3U && f.obstacles.size() <= 12U);
    for (std::size_t i = 0; i < f.obstacles.size(); ++i) {
      const planning::Obstacle& o = f.obstacles[i];
      // Bounding box at least 0.5 m from every wall
      const double c = std::cos(o.tilt_rad);
      const double sn = std::sin(o.tilt_rad);
      const double ex = std::sqrt(o.a_m * o.a_m * c * c + o.b_m * o.b_m * sn * sn);
      const double ey = std::sqrt(o.a_m * o.a_m * sn * sn + o.b_m * o.b_m * c * c);
      CHECK(o.x_m - ex >= 0.5 - 1e-9 && o.x_m + ex <= 9.1 - 0.5 + 1e-9);
      CHECK(o.y_m - ey >= 0.5 - 1e-9 && o.y_m + ey <= 4.5 - 0.5 + 1e-9);
      for (std::size_t j = i + 1; j < f.obstacles.size(); ++j) {
        const planning::Obstacle& p = f.obstacles[j];
        if (std::hypot(o.x_m - p.x_m, o.y_m - p.y_m) - o.a_m - p.a_m < 0.6) {
          CHECK(sampled_gap(o, p) >= 0.5 - 0.005);  // sampling error under 5 mm
        }
      }
      CHECK(distance_to_obstacle(o, f.start.x_m, f.start.y_m) >= 0.3);
      CHECK(distance_to_obstacle(o, f.goal_x_m, f.goal_y_m) >= 0.3);
    }
    CHECK(f.start.x_m > 0.0 && f.start.x_m < 9.1 && f.start.y_m > 0.0 && f.start.y_m < 4.5);
    CHECK(std::fabs(f.goal_x_m - f.start.x_m) > 9.1 - 2.0 * 1.5);
  }
}

TEST(RandomField, TheSameSeedGivesTheSameField) {
  const Field a = generate_field(123);
  const Field b = generate_field(123);
  const Field c = generate_field(124);
  LONGS_EQUAL(static_cast<long>(a.obstacles.size()), static_cast<long>(b.obstacles.size()));
  DOUBLES_EQUAL(a.obstacles[0].x_m, b.obstacles[0].x_m, 0.0);
  DOUBLES_EQUAL(a.goal_y_m, b.goal_y_m, 0.0);
  CHECK(a.goal_y_m != c.goal_y_m);
}

TEST(RandomField, DistanceToAnEllipse) {
  const planning::Obstacle e = planning::make_ellipse(1.0, 1.0, 2.0, 1.0, 0.0);
  DOUBLES_EQUAL(1.0, distance_to_obstacle(e, 4.0, 1.0), 1e-9);  // off the major axis tip
  DOUBLES_EQUAL(0.5, distance_to_obstacle(e, 1.0, 2.5), 1e-9);  // off the minor axis
  DOUBLES_EQUAL(0.0, distance_to_obstacle(e, 1.5, 1.2), 0.0);   // inside
}

TEST_GROUP(ClosedLoop){};

TEST(ClosedLoop, IdealStepsDoWhatTheyCommand) {
  const geometry::Pose2 p{1.0, 2.0, 0.5};
  const geometry::Pose2 f = apply_step(p, motion::StepKind::kForward);
  DOUBLES_EQUAL(0.2, std::hypot(f.x_m - p.x_m, f.y_m - p.y_m), 1e-12);
  DOUBLES_EQUAL(0.5 + config::kTurnStepRad, apply_step(p, motion::StepKind::kTurnLeft).theta_rad,
                1e-12);
  DOUBLES_EQUAL(0.5 - config::kTurnStepRad, apply_step(p, motion::StepKind::kTurnRight).theta_rad,
                1e-12);
}

TEST(ClosedLoop, TheIndependentCollisionCheckSeesCrossings) {
  const planning::Obstacle e = planning::make_ellipse(0.0, 0.0, 1.0, 0.3, 0.5);
  CHECK(move_enters(e, -2.0, -1.0, 2.0, 1.0));
  CHECK_FALSE(move_enters(e, -2.0, 1.0, -1.5, 1.2));
}

TEST(ClosedLoop, AnUnobstructedGoalIsReachedAlmostStraight) {
  // GIVEN no obstacle  WHEN the rover starts facing away from the goal
  const LoopResult r = run_closed_loop({}, {0.0, 0.0, geometry::kPi}, 3.0, 0.0, LoopOptions{});
  // THEN it turns 18 times (180 deg) and drives 14 steps: 2.8 m, within 0.2 m of the goal
  CHECK(r.end == LoopEnd::kReached);
  LONGS_EQUAL(18, r.left_turns + r.right_turns);
  LONGS_EQUAL(14, r.forwards);
  DOUBLES_EQUAL(0.2, r.final_distance_m, 1e-9);
}

TEST(ClosedLoop, AnObstructedGoalIsReachedAroundTheObstacle) {
  // GIVEN a wide ellipse across the straight line (like the paper's Fig. 19)
  const std::vector<planning::Obstacle> obstacles = {
      planning::make_ellipse(4.5, 2.3, 1.1, 0.45, 80.0 * geometry::kPi / 180.0)};
  const LoopResult r = run_closed_loop(obstacles, {1.0, 2.2, 0.0}, 8.0, 2.3, LoopOptions{});
  CHECK(r.end == LoopEnd::kReached);
  LONGS_EQUAL(-1, r.entered_obstacle);
  CHECK(r.path_length_m > r.straight_line_m);        // it went around
  CHECK(r.path_length_m < 1.3 * r.straight_line_m);  // not far around
  CHECK(r.rows.back().step == static_cast<int>(r.rows.size()) - 1);
}

TEST(ClosedLoop, TheStepLimitEndsARunWithAReason) {
  LoopOptions o;
  o.max_steps = 5;
  const LoopResult r = run_closed_loop({}, {0.0, 0.0, 0.0}, 5.0, 0.0, o);
  CHECK(r.end == LoopEnd::kStepLimit);
  LONGS_EQUAL(6, static_cast<long>(r.rows.size()));
  CHECK(has(r.reason, "step limit of 5"));
}

TEST(ClosedLoop, MoreObstaclesThanThePlannerHoldsAreRejected) {
  std::vector<planning::Obstacle> many;
  for (int i = 0; i < 33; ++i) {
    many.push_back(planning::make_cylinder(i, 10.0, 0.1));
  }
  CHECK(run_closed_loop(many, {0.0, 0.0, 0.0}, 5.0, 0.0, LoopOptions{}).end == LoopEnd::kRejected);
}
