// rovernav-register run as a program: bad input exits 2 naming the file and the problem, a failed
// registration exits 1 writing nothing, a good one prints T and writes it.
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include <Eigen/Geometry>

#include "transform_io.hpp"

// CppUTest last: its leak-detector macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

namespace {

const std::string kData = std::string(ROVERNAV_TEST_DATA_DIR) + "/icp/";
char g_dir[64];  // a plain array: a std::string here would count as a leak between tests

std::string path_of(const std::string& name) {
  return std::string(g_dir) + "/" + name;
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = path_of(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

struct Run {
  int exit_code;
  std::string output;  // stdout and stderr
};

Run run_tool(const std::string& arguments) {
  const std::string command = std::string(ROVERNAV_REGISTER_TOOL) + " " + arguments + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  CHECK_TRUE(pipe != nullptr);
  Run result{-1, ""};
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) {
    result.output += buffer;
  }
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

bool exists(const std::string& path) {
  return ::access(path.c_str(), F_OK) == 0;
}

// The tool exits with `code` and says `what` (and names `file` when given).
void check_refused(const Run& r, int code, const std::string& file, const char* what) {
  if (r.exit_code != code || r.output.find(what) == std::string::npos ||
      (!file.empty() && r.output.find(file) == std::string::npos)) {
    FAIL(("exit " + std::to_string(r.exit_code) + ", output: " + r.output).c_str());
  }
}

const char* const kHalfPclTruth =
    "# half of PCL's ground truth: 0.3 rad about -y, half the translation\n"
    "0.955336489 0 -0.295520207 0.0186335\n0 1 0 0\n0.295520207 0 0.955336489 0.0191625\n"
    "0 0 0 1\n";

}  // namespace

// (clang-format would mangle a TEST_GROUP body)
// clang-format off
TEST_GROUP(RegisterTool) {
  void setup() override {
    std::strcpy(g_dir, "/tmp/rovernav_register_XXXXXX");
    CHECK_TRUE(::mkdtemp(g_dir) != nullptr);
  }
  void teardown() override {
    const std::string command = "rm -rf '" + std::string(g_dir) + "'";
    CHECK_EQUAL(0, std::system(command.c_str()));
  }
};
// clang-format on

TEST(RegisterTool, HelpAndUsageErrors) {
  // GIVEN --help  THEN usage, exit 0
  const Run help = run_tool("--help");
  LONGS_EQUAL(0, help.exit_code);
  CHECK_TRUE(help.output.find("--max-points N") != std::string::npos);
  // GIVEN no clouds, an unknown option, a missing value, out-of-range numbers  THEN exit 2
  check_refused(run_tool(""), 2, "", "--source and --target are required");
  check_refused(run_tool("--source a.ply --target b.ply --frobnicate"), 2, "", "unknown argument");
  check_refused(run_tool("--source a.ply --target"), 2, "", "--target needs a value");
  check_refused(run_tool("--source a.ply --target b.ply --max-points 20000"), 2, "",
                "the capacity");
  check_refused(run_tool("--source a.ply --target b.ply --max-iterations 0"), 2, "",
                "--max-iterations must be");
}

TEST(RegisterTool, BadCloudsExitTwoNamingTheFileAndTheProblem) {
  const std::string target = kData + "pcl-bunny/bun4.pcd";
  // GIVEN a missing file
  const std::string missing = path_of("missing.ply");
  check_refused(run_tool("--source " + missing + " --target " + target), 2, missing, "cannot open");
  // GIVEN a truncated PLY
  const std::string cut = write_file("cut.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                     "property float y\nproperty float z\nend_header\n1 2 3\n4 5");
  check_refused(run_tool("--source " + cut + " --target " + target), 2, cut, "truncated");
  // GIVEN a PCD with a NaN coordinate as the target
  const std::string nan = write_file(
      "nan.pcd",
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n1 2 3\n4 nan 6\n7 8 9\n");
  check_refused(run_tool("--source " + target + " --target " + nan), 2, nan,
                "non-finite coordinate");
  // GIVEN a malformed PCD header
  const std::string header = write_file("header.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\n");
  check_refused(run_tool("--source " + target + " --target " + header), 2, header, "PCD");
}

TEST(RegisterTool, BadInitialGuessExitsTwo) {
  const std::string clouds =
      "--source " + kData + "pcl-bunny/bun0.pcd --target " + kData + "pcl-bunny/bun4.pcd";
  // GIVEN a scaled rotation, a reflection, 15 numbers, a word  THEN each refused by name
  const std::string scaled = write_file("scaled.txt", "1.1 0 0 0\n0 1.1 0 0\n0 0 1.1 0\n0 0 0 1\n");
  check_refused(run_tool(clouds + " --init " + scaled), 2, scaled, "not a rigid transform");
  const std::string mirror = write_file("mirror.txt", "1 0 0 0\n0 1 0 0\n0 0 -1 0\n0 0 0 1\n");
  check_refused(run_tool(clouds + " --init " + mirror), 2, mirror, "reflection");
  const std::string projective =
      write_file("projective.txt", "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0.5 0 1\n");
  check_refused(run_tool(clouds + " --init " + projective), 2, projective, "last row");
  const std::string fifteen = write_file("fifteen.txt", "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0\n");
  check_refused(run_tool(clouds + " --init " + fifteen), 2, fifteen, "15 numbers, expected 16");
  const std::string word = write_file("word.txt", "1 0 0 0\n0 one 0 0\n0 0 1 0\n0 0 0 1\n");
  check_refused(run_tool(clouds + " --init " + word), 2, word, "not a number: 'one'");
  check_refused(run_tool(clouds + " --init " + path_of("none.txt")), 2, path_of("none.txt"),
                "cannot open");
}

TEST(RegisterTool, RegistersThePclBunnyAndWritesT) {
  // GIVEN the PCL pair, half of its ground truth as the guess, and a cap of 300 points
  const std::string init = write_file("half.txt", kHalfPclTruth);
  const std::string out = path_of("T.txt");
  const Run r = run_tool("--source " + kData + "pcl-bunny/bun0.pcd --target " + kData +
                         "pcl-bunny/bun4.pcd --init " + init + " --max-points 300 --out " + out);
  // THEN it registers, says it subsampled, prints the figures and writes T
  LONGS_EQUAL(0, r.exit_code);
  for (const char* expected :
       {"397 points, subsampled evenly to 300", "status: ok",
        "rotation_deg:", "translation_m:", "iterations:", "matched_fraction:", "mu_m:"}) {
    if (r.output.find(expected) == std::string::npos) {
      FAIL((std::string("output lacks '") + expected + "': " + r.output).c_str());
    }
  }
  Eigen::Isometry3d t;
  std::string error;
  CHECK_TRUE(rovernav::tools::read_rigid_transform(out, &t, &error));
  // AND T is within 2 degrees of PCL's 34.4-degree ground truth (0.6 rad about -y); the
  // accuracy at full resolution is tested in tests/fsw/registration
  const Eigen::Matrix3d truth(Eigen::AngleAxisd(-0.6, Eigen::Vector3d::UnitY()));
  const double error_deg =
      Eigen::AngleAxisd(t.linear() * truth.transpose()).angle() * 180.0 / 3.14159265358979;
  std::printf("\n  rotation error against PCL's ground truth at 300 points: %.3f deg", error_deg);
  CHECK_TRUE(error_deg < 2.0);
  // AND the ground-truth file itself (with its comment line) reads as a rigid transform
  CHECK_TRUE(
      rovernav::tools::read_rigid_transform(kData + "pcl-bunny/ground_truth.txt", &t, &error));
  DOUBLES_EQUAL(0.6, Eigen::AngleAxisd(t.linear()).angle(), 1e-5);
}

TEST(RegisterTool, FailedRegistrationExitsOneAndWritesNothing) {
  // GIVEN a guess 10 m off, so that nothing matches
  const std::string init = write_file("far.txt", "1 0 0 10\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  const std::string out = path_of("T.txt");
  const Run r = run_tool("--source " + kData + "pcl-bunny/bun0.pcd --target " + kData +
                         "pcl-bunny/bun4.pcd --init " + init + " --out " + out);
  // THEN exit 1, the failure said, and no output file
  check_refused(r, 1, "", "too few matches");
  CHECK_FALSE(exists(out));
}
