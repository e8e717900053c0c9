// Ground command scripts: each command's words, timing and every kind of bad line.
#include <string>
#include <vector>

#include "tools/ground/script.hpp"

// CppUTest last: its leak detector redefines new, which the standard headers must not see.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using commanding::Function;

namespace {

bool parse(const std::string& text, std::vector<ground::ScriptedCommand>* out, std::string* error) {
  return ground::parse_script_text(text, "s.txt", out, error);
}

void check_refused(const std::string& text, const std::string& expected) {
  std::vector<ground::ScriptedCommand> out;
  std::string error;
  CHECK_FALSE_TEXT(parse(text, &out, &error), text.c_str());
  CHECK_TEXT(error.find(expected) != std::string::npos, (error + " lacks " + expected).c_str());
}

}  // namespace

TEST_GROUP(GroundScript){};

TEST(GroundScript, EveryCommandParsesWithItsArguments) {
  const std::string text =
      "# comment line\n"
      "0 no_op\n"
      "0 set_goal 7.8 -3.25   # trailing comment\n"
      "0.5 add_obstacle cylinder 1 2 0.3\n"
      "0.5 add_obstacle ellipse 1 2 0.3 0.2 1.5\n"
      "1 clear_obstacles\n1 list_obstacles\n"
      "1 set_mode go_to_goal 120\n1 set_mode idle\n"
      "2 stop\n"
      "2 set_filter q_per_psi=1e-4,2e-5,3e-4 drive_slip=0.3 gate=0 noise_reference_matches=500\n"
      "2 set_range_map 4 2.5\n2 set_landmarks 2\n2 request_range_map\n"
      "3 set_pose 1 2 0.3\n3 set_pose 1 2 0.3 0.01 0.02 0.003\n"
      "3 set_workspace 0 0 9 4.5\n3 add_landmark 4 2 0.2\n3 add_line_landmark 0 0 9 0\n"
      "3 clear_landmarks\n"
      "4 malformed bad_mac set_goal 1 1\n";
  std::vector<ground::ScriptedCommand> out;
  std::string error;
  CHECK_TEXT(parse(text, &out, &error), error.c_str());
  LONGS_EQUAL(20, out.size());
  LONGS_EQUAL(static_cast<int>(Function::kSetGoal), static_cast<int>(out[1].command.function));
  DOUBLES_EQUAL(-3.25, out[1].command.values[1], 0.0);
  LONGS_EQUAL(3, out[1].line);
  DOUBLES_EQUAL(0.3, out[2].command.values[3], 0.0);  // a cylinder's b is its radius
  LONGS_EQUAL(1, out[3].command.obstacle_kind);
  LONGS_EQUAL(2, out[6].command.mode);
  LONGS_EQUAL(120, out[6].command.count);
  DOUBLES_EQUAL(2e-5, out[9].command.filter.q_per_psi[1], 0.0);
  DOUBLES_EQUAL(0.3, out[9].command.filter.drive_slip, 0.0);
  CHECK_FALSE(out[9].command.filter.gate_enabled);
  LONGS_EQUAL(500, out[9].command.filter.noise_reference_matches);
  LONGS_EQUAL(4, out[10].command.level_px);
  DOUBLES_EQUAL(0.003, out[14].command.values[5], 0.0);
  LONGS_EQUAL(static_cast<int>(ground::Fault::kBadMac), static_cast<int>(out[19].fault));
  DOUBLES_EQUAL(4.0, out[19].time_s, 0.0);
}

TEST(GroundScript, BadLinesNameTheFileLineAndProblem) {
  check_refused("0 no_op\nsoon set_goal 1 2\n", "s.txt:2: a line starts with its time");
  check_refused("1 no_op\n0.5 no_op\n", "s.txt:2: times must not decrease");
  check_refused("0 fly_to 1 2\n", "s.txt:1: unknown command 'fly_to'");
  check_refused("0 set_goal 1\n", "usage: set_goal X_M Y_M");
  check_refused("0 set_goal 1 2 3\n", "usage: set_goal");
  check_refused("0 set_goal 1 two\n", "usage: set_goal");
  check_refused("0 add_obstacle square 1 2 3\n", "usage: add_obstacle");
  check_refused("0 set_mode fast\n", "usage: set_mode");
  check_refused("0 set_filter q_per_psi=1,2\n", "set_filter: cannot read");
  check_refused("0 set_filter colour=red\n", "set_filter: unknown setting 'colour'");
  check_refused("0 malformed loudly no_op\n", "malformed: say how");
  check_refused("-1 no_op\n", "a line starts with its time");
}

TEST(GroundScript, NonFiniteArgumentsReachTheFlightSideToBeRefusedThere) {
  std::vector<ground::ScriptedCommand> out;
  std::string error;
  CHECK_TEXT(parse("0 set_goal nan inf\n", &out, &error), error.c_str());
  CHECK(out[0].command.values[0] != out[0].command.values[0]);
}
