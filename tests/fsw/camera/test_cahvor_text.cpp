// The JPL text format: parsing real and malformed models, the decimal parser, and writing.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "camera_test_support.hpp"
#include "fsw/camera/cahvor.hpp"

// CppUTest last: its leak detector redefines new for what follows.
#include <CppUTest/TestHarness.h>

using rovernav::camera::Cahvor;
using rovernav::camera::ParseStatus;
using namespace rovernav::camera;
using rovernav::camera::test::read_text;
using rovernav::camera::test::wide_camera;

namespace {

const char kMotorcycleDir[] = ROVERNAV_TEST_DATA_DIR "/stereo/motorcycle/";

// A valid model to break one line at a time.
const char kGoodModel[] =
    "Model = CAHVOR = perspective, distortion\n"  // line 1
    "Dimensions = 256 243\n"                      // line 2
    "C = 0.2 0.05 0.5\n"                          // line 3
    "A = 0 0 1\n"                                 // line 4
    "H = 73.9 0 127.5\n"                          // line 5
    "V = 0 73.9 121\n"                            // line 6
    "O = 0 0 1\n"                                 // line 7
    "R = 0 -0.05 0.003\n";                        // line 8

ParseStatus parse(const std::string& text, Cahvor* model, std::uint32_t* line) {
  return parse_cahvor(text.data(), text.size(), model, line);
}

// kGoodModel with line `number` (1-based) replaced by `replacement` (empty: removed).
std::string with_line(int number, const std::string& replacement) {
  std::istringstream in(kGoodModel);
  std::string out;
  std::string line;
  for (int i = 1; std::getline(in, line); ++i) {
    if (i == number) {
      if (!replacement.empty()) {
        out += replacement + "\n";
      }
    } else {
      out += line + "\n";
    }
  }
  return out;
}

void check_fails(const std::string& text, ParseStatus expected, std::uint32_t expected_line) {
  Cahvor model = wide_camera();
  const Cahvor before = model;
  std::uint32_t line = 12345;
  const ParseStatus status = parse(text, &model, &line);
  STRCMP_EQUAL(parse_status_name(expected), parse_status_name(status));
  UNSIGNED_LONGS_EQUAL(expected_line, line);
  // THEN the output model is left untouched
  CHECK(model.c == before.c && model.h == before.h && model.width_px == before.width_px);
}

struct MiddleburyCalib {
  double f_px, cx0_px, cy0_px, cx1_px, doffs_px, baseline_mm;
  int width_px, height_px;
};

MiddleburyCalib read_calib(const std::string& path) {
  MiddleburyCalib c{};
  std::ifstream in(path);
  std::string line;
  double zero = 0.0;
  double one = 0.0;
  double f1 = 0.0;
  while (std::getline(in, line)) {
    std::sscanf(line.c_str(), "cam0=[%lf %lf %lf; %lf %lf %lf", &c.f_px, &zero, &c.cx0_px, &zero,
                &one, &c.cy0_px);
    std::sscanf(line.c_str(), "cam1=[%lf %lf %lf", &f1, &zero, &c.cx1_px);
    std::sscanf(line.c_str(), "doffs=%lf", &c.doffs_px);
    std::sscanf(line.c_str(), "baseline=%lf", &c.baseline_mm);
    std::sscanf(line.c_str(), "width=%d", &c.width_px);
    std::sscanf(line.c_str(), "height=%d", &c.height_px);
  }
  return c;
}

}  // namespace

TEST_GROUP(CahvorParse){};

TEST(CahvorParse, ReadsTheRealMotorcycleModelsAsCalibTxtSays) {
  // GIVEN Middlebury's calibration and the same calibration written as CAHVOR models
  const MiddleburyCalib calib = read_calib(std::string(kMotorcycleDir) + "calib.txt");
  DOUBLES_EQUAL(193.001, calib.baseline_mm, 1e-12);  // the calib file was read
  Cahvor left;
  Cahvor right;
  std::uint32_t line = 99;
  // WHEN both models are parsed
  CHECK(ParseStatus::kOk ==
        parse(read_text(std::string(kMotorcycleDir) + "left.cahvor"), &left, &line));
  UNSIGNED_LONGS_EQUAL(0, line);
  CHECK(ParseStatus::kOk ==
        parse(read_text(std::string(kMotorcycleDir) + "right.cahvor"), &right, &line));
  // THEN focal length, centres, image size and baseline are calib.txt's
  const LinearIntrinsics li = linear_intrinsics(left);
  const LinearIntrinsics ri = linear_intrinsics(right);
  DOUBLES_EQUAL(calib.f_px, li.hs_px, 1e-9);
  DOUBLES_EQUAL(calib.f_px, li.vs_px, 1e-9);
  DOUBLES_EQUAL(calib.cx0_px, li.hc_px, 1e-9);
  DOUBLES_EQUAL(calib.cy0_px, li.vc_px, 1e-9);
  DOUBLES_EQUAL(calib.cx1_px, ri.hc_px, 1e-9);
  DOUBLES_EQUAL(calib.doffs_px, ri.hc_px - li.hc_px, 1e-9);
  DOUBLES_EQUAL(calib.baseline_mm / 1000.0, baseline_m(left, right), 1e-12);
  LONGS_EQUAL(calib.width_px, left.width_px);
  LONGS_EQUAL(calib.height_px, left.height_px);
  CHECK(stereo_pair_valid(left, right));
  CHECK(left.o == left.a && left.r.isZero(0.0));
}

TEST(CahvorParse, ToleratesJplExtrasCommentsCrLfAndTabs) {
  // GIVEN a model as JPL's tools write it: a covariance block S with rows without '=', Hs/Hc/
  // Vs/Vc/Theta lines, blank lines, comments, CR LF line ends and tabs
  const std::string text =
      "# written by a calibration tool\r\n"
      "Model = CAHVOR = perspective, distortion\r\n"
      "\r\n"
      "Dimensions = 256 243\r\n"
      "C =\t0.2 0.05 0.5\r\n"
      "A = 0 0 1   \r\n"
      "H = 73.9 0 127.5 # px\r\n"
      "V = 0 73.9 121\r\n"
      "O = 0 0 1\r\n"
      "R = 0 -0.05 0.003\r\n"
      "\r\n"
      "S =\r\n"
      "  1.0e-6 0 0 0\r\n"
      "  0 1.0e-6 0 0\r\n"
      "Hs = 73.9\r\nHc = 127.5\r\nVs = 73.9\r\nVc = 121\r\nTheta = -1.5707963\r\n"
      "S internal =\r\n  0 0 0 0 0\r\n";
  Cahvor m;
  std::uint32_t line = 99;
  // WHEN parsed THEN the six vectors and the size are the ones given
  CHECK(ParseStatus::kOk == parse(text, &m, &line));
  CHECK(m.c == Eigen::Vector3d(0.2, 0.05, 0.5));
  CHECK(m.h == Eigen::Vector3d(73.9, 0.0, 127.5));
  CHECK(m.r == Eigen::Vector3d(0.0, -0.05, 0.003));
  LONGS_EQUAL(256, m.width_px);
  LONGS_EQUAL(243, m.height_px);
}

TEST(CahvorParse, ReadsTheCahvSubsetWithNoDistortion) {
  // GIVEN a CAHV model (no O, no R) WHEN parsed THEN O = A and R = 0
  std::string text = with_line(1, "Model = CAHV = perspective, linear");
  text = text.substr(0, text.find("O ="));
  Cahvor m;
  std::uint32_t line = 99;
  CHECK(ParseStatus::kOk == parse(text, &m, &line));
  CHECK(m.o == m.a);
  CHECK(m.r.isZero(0.0));
}

TEST(CahvorParse, ParsesOnlyTheGivenLength) {
  // GIVEN a valid model followed by garbage outside the given length WHEN parsed THEN it is ok
  const std::string text = std::string(kGoodModel) + "C = this is not part of it";
  Cahvor m;
  std::uint32_t line = 99;
  CHECK(ParseStatus::kOk == parse_cahvor(text.data(), std::strlen(kGoodModel), &m, &line));
  // AND with the garbage included the duplicate C is reported on its line
  CHECK(ParseStatus::kInconsistent == parse(text, &m, &line));
  UNSIGNED_LONGS_EQUAL(9, line);
}

TEST(CahvorParse, RejectsOtherModelsAndTextWithoutAModel) {
  // GIVEN another model type, no Model line, or nothing at all THEN not CAHVOR
  check_fails(with_line(1, "Model = CAHVORE = perspective, distortion, fisheye"),
              ParseStatus::kNotCahvor, 1);
  check_fails(with_line(1, "Model = PSPH"), ParseStatus::kNotCahvor, 1);
  check_fails(with_line(1, ""), ParseStatus::kNotCahvor, 0);
  check_fails("", ParseStatus::kNotCahvor, 0);
  check_fails("P5\n256 243\n255\n", ParseStatus::kNotCahvor, 0);
}

TEST(CahvorParse, RejectsMissingFields) {
  // GIVEN a model without one of its fields THEN missing field, not line-specific
  for (int line = 2; line <= 8; ++line) {
    check_fails(with_line(line, ""), ParseStatus::kMissingField, 0);
  }
}

TEST(CahvorParse, RejectsBadNumbersOnTheirLine) {
  // GIVEN a vector with too few or too many values, or values that are not finite decimals
  const char* const bad[] = {"C = 0 0",       "C = 0 0 0 0", "C = 0 x 0",   "C = 1e 0 0",
                             "C = 1.5.2 0 0", "C = nan 0 0", "C = inf 0 0", "C = 1e400 0 0",
                             "C = 0,0,0",     "C = ",        "C = - 0 0",   "C = 0 0 0 junk",
                             "C = 0x10 0 0"};
  for (const char* line : bad) {
    check_fails(with_line(3, line), ParseStatus::kBadNumber, 3);
  }
  check_fails(with_line(8, "R = 0 -0.05"), ParseStatus::kBadNumber, 8);
}

TEST(CahvorParse, RejectsBadDimensionsOnTheirLine) {
  const char* const bad[] = {"Dimensions = 256",       "Dimensions = 0 243",
                             "Dimensions = 256.5 243", "Dimensions = 70000 243",
                             "Dimensions = -256 243",  "Dimensions = 256 243 1",
                             "Dimensions = wide tall"};
  for (const char* line : bad) {
    check_fails(with_line(2, line), ParseStatus::kBadDimensions, 2);
  }
}

TEST(CahvorParse, RejectsInconsistentModels) {
  // GIVEN a non-unit A, a non-unit or backward O, dependent H and V, a repeated field, or a
  // CAHV model with an R THEN inconsistent, on the line at fault where there is one
  check_fails(with_line(4, "A = 0 0 2"), ParseStatus::kInconsistent, 4);
  check_fails(with_line(7, "O = 0 0 0.5"), ParseStatus::kInconsistent, 7);
  check_fails(with_line(7, "O = 0 0 -1"), ParseStatus::kInconsistent, 7);
  check_fails(with_line(6, "V = 73.9 0 127.5"), ParseStatus::kInconsistent, 0);
  check_fails(with_line(8, "R = -1 0 0"), ParseStatus::kInconsistent, 8);
  check_fails(std::string(kGoodModel) + "A = 0 0 1\n", ParseStatus::kInconsistent, 9);
  check_fails(with_line(1, "Model = CAHV"), ParseStatus::kInconsistent, 7);
}

TEST(CahvorParse, StatusNamesAreDistinct) {
  const ParseStatus all[] = {
      ParseStatus::kOk,        ParseStatus::kNotCahvor,     ParseStatus::kMissingField,
      ParseStatus::kBadNumber, ParseStatus::kBadDimensions, ParseStatus::kInconsistent};
  for (ParseStatus a : all) {
    for (ParseStatus b : all) {
      CHECK((a == b) == (std::strcmp(parse_status_name(a), parse_status_name(b)) == 0));
    }
  }
}

TEST_GROUP(DecimalParse){};

TEST(DecimalParse, ReadsTheForms) {
  struct Case {
    const char* text;
    double value;
    std::size_t consumed;
  };
  const Case cases[] = {{"0.193001", 0.193001, 8},
                        {"994.978", 994.978, 7},
                        {"-1.5e-3", -1.5e-3, 7},
                        {"1E+2", 100.0, 4},
                        {".5", 0.5, 2},
                        {"5.", 5.0, 2},
                        {"+7 8", 7.0, 2},
                        {"1e-400", 0.0, 6},
                        {"1e5x", 1e5, 3},
                        {"0000.000125", 1.25e-4, 11},
                        {"123456789012345678901234", 1.2345678901234568e23, 24}};
  for (const Case& c : cases) {
    double v = -99.0;
    std::size_t used = 0;
    CHECK_TEXT(parse_decimal(c.text, std::strlen(c.text), &v, &used), c.text);
    DOUBLES_EQUAL(c.value, v, 1e-15 * std::fabs(c.value));
    UNSIGNED_LONGS_EQUAL(c.consumed, used);
  }
}

TEST(DecimalParse, RejectsNonNumbers) {
  const char* const bad[] = {"", "-", ".", "e5", "1e", "1e+", "inf", "nan", "1e309", "-.e1"};
  for (const char* text : bad) {
    double v = 0.0;
    std::size_t used = 0;
    CHECK_FALSE_TEXT(parse_decimal(text, std::strlen(text), &v, &used), text);
  }
}

TEST(DecimalParse, AgreesWithTheCorrectlyRoundedStrtod) {
  // GIVEN 20,000 doubles spread over 600 decades, printed with 17 digits
  // WHEN parsed THEN each is the C library's correctly rounded strtod result, bit for bit
  // (double-double scaling; measured: 200,000 of 200,000 equal)
  std::uint64_t state = 12345;
  constexpr int kCount = 20000;
  for (int i = 0; i < kCount; ++i) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double unit = static_cast<double>(state >> 11) / 9007199254740992.0;
    const double x = (i % 2 ? -1.0 : 1.0) * std::pow(10.0, 600.0 * unit - 300.0);
    char text[40];
    const int n = std::snprintf(text, sizeof(text), "%.17g", x);
    const double reference = std::strtod(text, nullptr);
    double v = 0.0;
    std::size_t used = 0;
    CHECK(parse_decimal(text, static_cast<std::size_t>(n), &v, &used));
    UNSIGNED_LONGS_EQUAL(static_cast<unsigned long>(n), used);
    CHECK_TEXT(v == reference, text);
  }
}

namespace {

// A double of the top binade (end 0), the smallest normal one (end 1) or a subnormal one (end 2),
// from a step of the generator.
double double_at_end(std::uint64_t* state, int end) {
  *state = *state * 6364136223846793005ULL + 1442695040888963407ULL;
  const std::uint64_t fraction = *state >> 12;
  const std::uint64_t bits = end == 0   ? 0x7FE0000000000000ULL | fraction
                             : end == 1 ? 0x0010000000000000ULL | fraction
                                        : fraction | 1U;
  double x = 0.0;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

}  // namespace

TEST(DecimalParse, AgreesWithStrtodAtTheEndsOfTheRange) {
  // GIVEN 6,000 doubles of the top binade, the smallest normal binade and the subnormals, printed
  // with 17 to 19 digits (found by tests/fuzz/fuzz_cahvor: 1.79769301348623157e308 and 1e-307
  // read one ulp off)
  // WHEN parsed THEN each is strtod's correctly rounded result, bit for bit
  std::uint64_t state = 2024;
  for (int i = 0; i < 6000; ++i) {
    const double x = double_at_end(&state, i % 3);
    char text[48];
    const int n = std::snprintf(text, sizeof(text), "%.*e", 16 + i % 3, x);
    const double reference = std::strtod(text, nullptr);
    double v = 0.0;
    std::size_t used = 0;
    CHECK_TEXT(parse_decimal(text, static_cast<std::size_t>(n), &v, &used), text);
    CHECK_TEXT(std::memcmp(&v, &reference, sizeof v) == 0, text);
  }
  double v = 0.0;
  std::size_t used = 0;
  CHECK(parse_decimal("1e-307", 6, &v, &used));
  CHECK(v == 1e-307);
  const char* const subnormal = "9.76930738585072014e-314";  // read one subnormal ulp high
  CHECK(parse_decimal(subnormal, std::strlen(subnormal), &v, &used));
  CHECK(v == std::strtod(subnormal, nullptr));
}

TEST_GROUP(CahvorWrite){};

TEST(CahvorWrite, RoundTripsThroughTheParserExactly) {
  // GIVEN models with awkward numbers (distortion, tiny and large values, negative zero)
  Cahvor models[3] = {wide_camera(), wide_camera(), wide_camera()};
  models[1].c = Eigen::Vector3d(-1.0 / 3.0, 1e-17, 123456789.123);
  models[1].r = Eigen::Vector3d(2.5e-300, -0.0, 0.1 + 0.2);
  models[2].width_px = 65535;
  models[2].height_px = 1;
  for (const Cahvor& m : models) {
    char text[1024];
    // WHEN written and parsed back
    const std::size_t n = write_cahvor(m, text, sizeof(text));
    CHECK(n > 0 && n < sizeof(text));
    LONGS_EQUAL(n, std::strlen(text));
    Cahvor back;
    std::uint32_t line = 99;
    CHECK_TEXT(ParseStatus::kOk == parse_cahvor(text, n, &back, &line), text);
    // THEN every number comes back exactly (-0 reads back as 0, which compares equal)
    CHECK_TEXT(back.c == m.c && back.a == m.a && back.h == m.h && back.v == m.v && back.o == m.o &&
                   back.r == m.r,
               text);
    LONGS_EQUAL(m.width_px, back.width_px);
    LONGS_EQUAL(m.height_px, back.height_px);
  }
}

TEST(CahvorWrite, RoundTripsTheEndsOfTheRange) {
  // GIVEN models whose R holds doubles of the top binade, the smallest normal binade and the
  // subnormals (found by tests/fuzz/fuzz_cahvor: R = 0x1.ffffdaab616b7p+1023 was written as
  // 1.7976911348623156e308, which reads back one ulp lower)
  std::uint64_t state = 77;
  for (int i = 0; i < 1500; ++i) {
    Cahvor m = wide_camera();
    for (int k = 0; k < 3; ++k) {
      m.r(k) = (k == 1 ? -1.0 : 1.0) * double_at_end(&state, i % 3);
    }
    // WHEN written and parsed back THEN R comes back exactly
    char text[1024];
    const std::size_t n = write_cahvor(m, text, sizeof(text));
    CHECK(n > 0 && n < sizeof(text));
    Cahvor back;
    std::uint32_t line = 0;
    CHECK_TEXT(ParseStatus::kOk == parse_cahvor(text, n, &back, &line), text);
    CHECK_TEXT(back.r == m.r, text);
  }
}

TEST(CahvorWrite, WritesTheMotorcycleModelAsItsShortestNumbers) {
  // GIVEN the real model WHEN written THEN the numbers read as in the file
  Cahvor m;
  std::uint32_t line = 0;
  const std::string text = read_text(std::string(kMotorcycleDir) + "right.cahvor");
  CHECK(ParseStatus::kOk == parse(text, &m, &line));
  char out[512];
  CHECK(write_cahvor(m, out, sizeof(out)) > 0);
  STRCMP_CONTAINS("Dimensions = 741 500\n", out);
  STRCMP_CONTAINS("C = 0.193001 0 0\n", out);
  STRCMP_CONTAINS("H = 994.978 0 342.279\n", out);
}

TEST(CahvorWrite, ReturnsZeroWhenTheBufferIsTooSmall) {
  // GIVEN the exact size a model needs
  const Cahvor m = wide_camera();
  char text[1024];
  const std::size_t n = write_cahvor(m, text, sizeof(text));
  for (std::size_t capacity = 0; capacity < n; ++capacity) {
    // WHEN the buffer is any smaller THEN nothing is reported written
    char small[1024];
    UNSIGNED_LONGS_EQUAL(0, write_cahvor(m, small, capacity));
  }
  // AND exactly n bytes fit, without the terminating NUL
  char exact[1024];
  std::memset(exact, 'x', sizeof(exact));
  UNSIGNED_LONGS_EQUAL(n, write_cahvor(m, exact, n));
  LONGS_EQUAL('x', exact[n]);
  CHECK(std::memcmp(exact, text, n) == 0);
}
