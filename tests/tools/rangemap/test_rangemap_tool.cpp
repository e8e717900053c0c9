// The rangemap command end to end, in process: good runs on the real pairs and every bad-input
// path the issue names (missing file, not P5, truncated, mismatched sizes, bad or inconsistent
// camera model, nonsensical disparity range), each with its exit status, a message naming the
// file and the problem, and no output left behind.
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "rangemap_tool/rangemap_tool.hpp"
#include "tools/common/image_io.hpp"

// CppUTest last: its leak-detection macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using rangemap_tool::kExitBadInput;
using rangemap_tool::kExitOk;
using rangemap_tool::kExitOutputFailed;
using rangemap_tool::kExitUsage;

namespace {

const std::string kData = std::string(ROVERNAV_TEST_DATA_DIR) + "/stereo/";
const std::string kWork = std::string(ROVERNAV_TEST_WORK_DIR) + "/";
const std::string kConesL = kData + "cones/left.pgm";
const std::string kConesR = kData + "cones/right.pgm";
const std::string kMotoL = kData + "motorcycle/left.pgm";
const std::string kMotoR = kData + "motorcycle/right.pgm";
const std::string kMotoCamL = kData + "motorcycle/left.cahvor";
const std::string kMotoCamR = kData + "motorcycle/right.cahvor";

struct Result {
  int status;
  std::string out;
  std::string err;
};

Result run_tool(std::initializer_list<std::string> args) {
  std::vector<std::string> words{"rovernav-rangemap"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<const char*> argv;
  for (const std::string& w : words) {
    argv.push_back(w.c_str());
  }
  std::ostringstream out;
  std::ostringstream err;
  const int status = rangemap_tool::run(static_cast<int>(argv.size()), argv.data(), out, err);
  return Result{status, out.str(), err.str()};
}

bool exists(const std::string& path) {
  std::ifstream f(path);
  return f.good();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const std::string kCsv = kWork + "t_matches.csv";
const std::string kPly = kWork + "t_map.ply";
const std::string kPgm = kWork + "t_overlay.pgm";

void remove_outputs() {
  std::remove(kCsv.c_str());
  std::remove(kPly.c_str());
  std::remove(kPgm.c_str());
}

void check_no_outputs() {
  CHECK_FALSE(exists(kCsv));
  CHECK_FALSE(exists(kPly));
  CHECK_FALSE(exists(kPgm));
}

// A bad-input run with all three outputs asked for (rectified or calibrated).
Result bad_rectified(const std::string& left, const std::string& right,
                     const std::string& disparity = "0,64") {
  return run_tool({"--left", left, "--right", right, "--rectified", "--disparity", disparity,
                   "--out-matches", kCsv, "--out-overlay", kPgm});
}
Result bad_calibrated(const std::string& cam_left, const std::string& cam_right) {
  return run_tool({"--left", kMotoL, "--right", kMotoR, "--cam-left", cam_left, "--cam-right",
                   cam_right, "--level", "16", "--out-matches", kCsv, "--out-ply", kPly,
                   "--out-overlay", kPgm});
}

}  // namespace

TEST_GROUP(RangemapTool){void setup() override{remove_outputs();
}
void teardown() override {
  remove_outputs();
}
}
;

TEST(RangemapTool, HelpIsTrueAndComplete) {
  const Result r = run_tool({"--help"});
  LONGS_EQUAL(kExitOk, r.status);
  for (const char* option : {"--left",           "--right",
                             "--cam-left",       "--cam-right",
                             "--range",          "--rectified",
                             "--disparity",      "--level",
                             "--threshold",      "--danger",
                             "--ground",         "--roi",
                             "--out-ply",        "--out-matches",
                             "--out-overlay",    "--band",
                             "--no-lr-check",    "--no-uniqueness",
                             "--no-half-window", "xl_px,yl_px,xr_px,yr_px,score,level"}) {
    CHECK_TEXT(contains(r.out, option), option);
  }
}

TEST(RangemapTool, RectifiedRunWritesMatchesAndOverlay) {
  // GIVEN Cones  WHEN a Level-8 map is made with matches and overlay
  const Result r = run_tool({"--left", kConesL, "--right", kConesR, "--rectified", "--disparity",
                             "0,64", "--level", "8", "--out-matches", kCsv, "--out-overlay", kPgm});
  LONGS_EQUAL_TEXT(kExitOk, r.status, r.err.c_str());
  // THEN the summary counts candidates and reasons, and the files are complete
  CHECK(contains(r.out, "candidates: "));
  CHECK(contains(r.out, "rejected below-threshold"));
  CHECK(contains(r.out, "time: "));
  std::ifstream csv(kCsv);
  std::string header;
  std::getline(csv, header);
  STRCMP_EQUAL("xl_px,yl_px,xr_px,yr_px,score,level", header.c_str());
  std::string row;
  int rows = 0;
  while (std::getline(csv, row)) {
    ++rows;
    int xl = 0, yl = 0, level = 0;
    double xr = 0.0, yr = 0.0, score = 0.0;
    LONGS_EQUAL(
        6, std::sscanf(row.c_str(), "%d,%d,%lf,%lf,%lf,%d", &xl, &yl, &xr, &yr, &score, &level));
    CHECK(score > 0.8 && score <= 1.0);
    CHECK(level == 16 || level == 8);
    DOUBLES_EQUAL(yl, yr, 0.0);
  }
  CHECK(rows > 100);
  tools::GreyImage overlay;
  std::string error;
  CHECK(tools::read_pgm(kPgm, &overlay, &error));
  LONGS_EQUAL(450, overlay.width_px);
  LONGS_EQUAL(375, overlay.height_px);
  CHECK_FALSE(exists(kPly));
}

TEST(RangemapTool, CalibratedRunWritesAValidPly) {
  // GIVEN Motorcycle with its CAHVOR models  WHEN a Level-16 map is written as PLY
  const Result r = run_tool({"--left", kMotoL, "--right", kMotoR, "--cam-left", kMotoCamL,
                             "--cam-right", kMotoCamR, "--range", "1.5,7", "--band", "0,0",
                             "--level", "16", "--out-ply", kPly});
  LONGS_EQUAL_TEXT(kExitOk, r.status, r.err.c_str());
  // THEN the header declares the vertex count and the binary body has 12 bytes per point, the
  // points lying 2-5.5 m in front of the camera (metres)
  std::ifstream f(kPly, std::ios::binary);
  std::string line;
  std::size_t vertices = 0;
  std::getline(f, line);
  STRCMP_EQUAL("ply", line.c_str());
  std::getline(f, line);
  STRCMP_EQUAL("format binary_little_endian 1.0", line.c_str());
  while (std::getline(f, line) && line != "end_header") {
    if (line.rfind("element vertex ", 0) == 0) {
      vertices = std::stoul(line.substr(15));
    }
  }
  CHECK(vertices > 200);
  std::vector<char> body((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  LONGS_EQUAL(vertices * 12U, body.size());
  for (std::size_t i = 0; i < vertices; ++i) {
    float z = 0.0F;
    std::memcpy(&z, body.data() + i * 12U + 8U, sizeof(z));
    CHECK(z > 2.0F && z < 5.5F);
  }
}

TEST(RangemapTool, MissingFileIsNamed) {
  const Result r = bad_rectified(kWork + "nowhere.pgm", kConesR);
  LONGS_EQUAL(kExitBadInput, r.status);
  CHECK_TEXT(contains(r.err, "nowhere.pgm"), r.err.c_str());
  check_no_outputs();
}

TEST(RangemapTool, PgmThatIsNotP5IsRefused) {
  const std::string path = kWork + "t_ascii.pgm";
  write_text(path, "P2\n2 2\n255\n1 2 3 4\n");
  const Result r = bad_rectified(path, kConesR);
  LONGS_EQUAL(kExitBadInput, r.status);
  CHECK_TEXT(contains(r.err, "t_ascii.pgm"), r.err.c_str());
  check_no_outputs();
}

TEST(RangemapTool, TruncatedPgmIsRefused) {
  const std::string path = kWork + "t_truncated.pgm";
  write_text(path, "P5\n450 375\n255\n" + std::string(1000, '\x40'));
  const Result r = bad_rectified(kConesL, path);
  LONGS_EQUAL(kExitBadInput, r.status);
  CHECK_TEXT(contains(r.err, "t_truncated.pgm"), r.err.c_str());
  check_no_outputs();
}

TEST(RangemapTool, MismatchedSizesAreRefused) {
  const Result r = bad_rectified(kConesL, kMotoR);
  LONGS_EQUAL(kExitBadInput, r.status);
  CHECK_TEXT(contains(r.err, "differ in size"), r.err.c_str());
  CHECK(contains(r.err, "450x375") && contains(r.err, "741x500"));
  check_no_outputs();
}

TEST(RangemapTool, UnreadableCameraModelIsNamed) {
  const std::string garbage = kWork + "t_garbage.cahvor";
  write_text(garbage, "this is not a camera model\n");
  Result r = bad_calibrated(garbage, kMotoCamR);
  LONGS_EQUAL(kExitBadInput, r.status);
  CHECK_TEXT(contains(r.err, "t_garbage.cahvor"), r.err.c_str());
  check_no_outputs();
  r = bad_calibrated(kMotoCamL, kWork + "t_absent.cahvor");
  LONGS_EQUAL(kExitBadInput, r.status);
  CHECK_TEXT(contains(r.err, "t_absent.cahvor"), r.err.c_str());
  check_no_outputs();
}

TEST(RangemapTool, InconsistentCameraModelsAreRefused) {
  // GIVEN a model whose Dimensions differ from the images, and a pair with one centre
  const std::string small = kWork + "t_small.cahvor";
  write_text(small,
             "Model = CAHVOR = perspective, distortion\nDimensions = 640 480\nC = 0 0 0\n"
             "A = 0 0 1\nH = 994.978 0 311.193\nV = 0 994.978 254.877\nO = 0 0 1\nR = 0 0 0\n");
  Result r = bad_calibrated(small, kMotoCamR);
  LONGS_EQUAL(kExitBadInput, r.status);
  CHECK_TEXT(contains(r.err, "t_small.cahvor") && contains(r.err, "640x480"), r.err.c_str());
  check_no_outputs();
  r = bad_calibrated(kMotoCamL, kMotoCamL);
  LONGS_EQUAL(kExitBadInput, r.status);
  CHECK_TEXT(contains(r.err, "not a usable stereo pair"), r.err.c_str());
  check_no_outputs();
}

TEST(RangemapTool, NonsensicalDisparityRangesAreRefused) {
  Result r = bad_rectified(kConesL, kConesR, "40,10");
  LONGS_EQUAL(kExitUsage, r.status);
  CHECK_TEXT(contains(r.err, "--disparity"), r.err.c_str());
  r = bad_rectified(kConesL, kConesR, "0,500");
  LONGS_EQUAL(kExitBadInput, r.status);
  CHECK_TEXT(contains(r.err, "--disparity") && contains(r.err, "450"), r.err.c_str());
  r = bad_rectified(kConesL, kConesR, "0,sixty");
  LONGS_EQUAL(kExitUsage, r.status);
  check_no_outputs();
}

TEST(RangemapTool, BadCommandLinesAreUsageErrors) {
  LONGS_EQUAL(kExitUsage, run_tool({}).status);
  LONGS_EQUAL(kExitUsage, run_tool({"--left", kConesL, "--right", kConesR}).status);  // no mode
  LONGS_EQUAL(kExitUsage, run_tool({"--left", kConesL, "--right", kConesR, "--rectified"}).status);
  LONGS_EQUAL(kExitUsage, run_tool({"--left", kConesL, "--right", kConesR, "--rectified",
                                    "--disparity", "0,64", "--out-ply", kPly})
                              .status);
  LONGS_EQUAL(kExitUsage, run_tool({"--left", kConesL, "--right", kConesR, "--rectified",
                                    "--disparity", "0,64", "--level", "3"})
                              .status);
  LONGS_EQUAL(kExitUsage, run_tool({"--left", kConesL, "--right", kConesR, "--rectified",
                                    "--disparity", "0,64", "--threshold", "1.2"})
                              .status);
  LONGS_EQUAL(kExitUsage, run_tool({"--left", kConesL, "--right", kConesR, "--cam-left", kMotoCamL,
                                    "--cam-right", kMotoCamR, "--range", "5,2"})
                              .status);
  LONGS_EQUAL(kExitUsage, run_tool({"--left", kConesL, "--right", kConesR, "--rectified",
                                    "--disparity", "0,64", "--bogus"})
                              .status);
  check_no_outputs();
}

TEST(RangemapTool, RegionsOutsideTheImageAreRefused) {
  Result r = run_tool({"--left", kConesL, "--right", kConesR, "--rectified", "--disparity", "0,64",
                       "--ground", "0,300,500,375", "--out-matches", kCsv});
  LONGS_EQUAL(kExitBadInput, r.status);
  CHECK_TEXT(contains(r.err, "--ground"), r.err.c_str());
  r = run_tool({"--left", kConesL, "--right", kConesR, "--rectified", "--disparity", "0,64",
                "--ground", "0,300,10,375", "--out-matches", kCsv});
  LONGS_EQUAL(kExitBadInput, r.status);
  r = run_tool({"--left", kConesL, "--right", kConesR, "--rectified", "--disparity", "0,64",
                "--roi", "0,0,451,100", "--out-matches", kCsv});
  LONGS_EQUAL(kExitBadInput, r.status);
  CHECK_TEXT(contains(r.err, "--roi"), r.err.c_str());
  check_no_outputs();
}

TEST(RangemapTool, AnUnwritableOutputLeavesNothingBehind) {
  // GIVEN a good pair, a writable overlay path and a matches path in a missing directory
  const Result r = run_tool({"--left", kConesL, "--right", kConesR, "--rectified", "--disparity",
                             "0,64", "--level", "16", "--out-overlay", kPgm, "--out-matches",
                             kWork + "no_such_dir/matches.csv"});
  // THEN exit 3, the message names the file, and the overlay is not left either
  LONGS_EQUAL(kExitOutputFailed, r.status);
  CHECK_TEXT(contains(r.err, "no_such_dir/matches.csv"), r.err.c_str());
  check_no_outputs();
}
