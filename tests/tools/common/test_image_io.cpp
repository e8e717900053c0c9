// PGM and PFM files: the real stereo data, malformed files, and write/read round trips.
#include <dirent.h>
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "tools/common/file_io.hpp"
#include "tools/common/image_io.hpp"

// CppUTest last: its leak detector redefines new for what follows.
#include <CppUTest/TestHarness.h>

using namespace rovernav::tools;

namespace {

const std::string kStereoDir = ROVERNAV_TEST_DATA_DIR "/stereo/";

// A scratch directory per test, removed (with its files) afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    char name[] = "/tmp/rovernav-image-io-XXXXXX";
    path_ = ::mkdtemp(name) != nullptr ? name : "";
  }
  ~ScratchDir() {
    for (const std::string& f : files()) {
      ::unlink((path_ + "/" + f).c_str());
    }
    ::rmdir(path_.c_str());
  }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    DIR* dir = ::opendir(path_.c_str());
    if (dir == nullptr) {
      return names;
    }
    for (dirent* e = ::readdir(dir); e != nullptr; e = ::readdir(dir)) {
      if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0) {
        names.emplace_back(e->d_name);
      }
    }
    ::closedir(dir);
    return names;
  }

 private:
  std::string path_;
};

void write_raw(const std::string& path, const std::string& bytes) {
  std::string error;
  CHECK_TEXT(write_file_atomically(path, bytes, &error), error.c_str());
}

// The real file's bytes, cut or changed.
std::string real_bytes(const std::string& relative) {
  std::string data;
  std::string error;
  CHECK_TEXT(read_file(kStereoDir + relative, &data, &error), error.c_str());
  return data;
}

void check_pgm_refused(const ScratchDir& dir, const std::string& bytes, const char* problem) {
  const std::string path = dir.file("bad.pgm");
  write_raw(path, bytes);
  GreyImage image;
  image.width_px = 7;
  std::string error;
  CHECK_FALSE(read_pgm(path, &image, &error));
  // THEN the message names the file and the problem, and the output is untouched
  STRCMP_CONTAINS(path.c_str(), error.c_str());
  STRCMP_CONTAINS(problem, error.c_str());
  LONGS_EQUAL(7, image.width_px);
}

void check_pfm_refused(const ScratchDir& dir, const std::string& bytes, const char* problem) {
  const std::string path = dir.file("bad.pfm");
  write_raw(path, bytes);
  FloatImage image;
  std::string error;
  CHECK_FALSE(read_pfm(path, &image, &error));
  STRCMP_CONTAINS(path.c_str(), error.c_str());
  STRCMP_CONTAINS(problem, error.c_str());
  CHECK(image.values.empty());
}

std::uint64_t pixel_sum(const GreyImage& image) {
  std::uint64_t sum = 0;
  for (std::uint8_t p : image.pixels) {
    sum += p;
  }
  return sum;
}

// Mean |left(x, y) - right(x - d, y)| over known disparities: small when the disparity map
// belongs to the pair the right way up.
double mean_match_error(const GreyImage& left, const GreyImage& right, const FloatImage& disp,
                        bool flip_rows) {
  double sum = 0.0;
  long count = 0;
  for (int y = 0; y < disp.height_px; ++y) {
    for (int x = 0; x < disp.width_px; ++x) {
      const float d = disp.at(x, flip_rows ? disp.height_px - 1 - y : y);
      if (!std::isfinite(d)) {
        continue;
      }
      const int xr = static_cast<int>(std::floor(x - d + 0.5f));
      if (xr < 0) {
        continue;
      }
      sum += std::abs(static_cast<int>(left.at(x, y)) - static_cast<int>(right.at(xr, y)));
      ++count;
    }
  }
  return sum / static_cast<double>(count);
}

struct Range {
  float min;
  float max;
  long infinite;
};

Range finite_range(const FloatImage& image) {
  Range r{std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(), 0};
  for (float v : image.values) {
    if (std::isinf(v) && v > 0.0f) {
      ++r.infinite;
    } else {
      r.min = std::fmin(r.min, v);
      r.max = std::fmax(r.max, v);
    }
  }
  return r;
}

}  // namespace

TEST_GROUP(PgmRead){};

TEST(PgmRead, ReadsTheRealStereoPairs) {
  // GIVEN the Motorcycle and Cones pairs WHEN read
  // THEN sizes are the data README's and pixel sums those computed independently (Python)
  struct Case {
    const char* file;
    int width_px;
    int height_px;
    std::uint64_t sum;
    std::uint8_t first;
    std::uint8_t last;
  };
  const Case cases[] = {{"motorcycle/left.pgm", 741, 500, 40260166u, 90, 148},
                        {"motorcycle/right.pgm", 741, 500, 39140254u, 0, 0},
                        {"cones/left.pgm", 450, 375, 21171881u, 88, 172},
                        {"cones/right.pgm", 450, 375, 21745171u, 0, 0}};
  for (const Case& c : cases) {
    GreyImage image;
    std::string error;
    CHECK_TEXT(read_pgm(kStereoDir + c.file, &image, &error), error.c_str());
    LONGS_EQUAL(c.width_px, image.width_px);
    LONGS_EQUAL(c.height_px, image.height_px);
    UNSIGNED_LONGS_EQUAL(static_cast<unsigned long>(c.width_px) * c.height_px, image.pixels.size());
    UNSIGNED_LONGS_EQUAL(c.sum, pixel_sum(image));
    if (c.first != 0) {
      LONGS_EQUAL(c.first, image.at(0, 0));
      LONGS_EQUAL(c.last, image.at(c.width_px - 1, c.height_px - 1));
    }
  }
}

TEST(PgmRead, SkipsHeaderComments) {
  // GIVEN a P5 file with comments between every header field and maxval 200
  ScratchDir dir;
  const std::string path = dir.file("comments.pgm");
  write_raw(path, std::string("P5 # magic\n# a comment line\n3 #w\n2\n# before maxval\n200\n") +
                      std::string("\x01\x02\x03\x04\x05\xC8", 6));
  GreyImage image;
  std::string error;
  // WHEN read THEN the six pixels come back in order, values as stored
  CHECK_TEXT(read_pgm(path, &image, &error), error.c_str());
  LONGS_EQUAL(3, image.width_px);
  LONGS_EQUAL(2, image.height_px);
  LONGS_EQUAL(1, image.at(0, 0));
  LONGS_EQUAL(3, image.at(2, 0));
  LONGS_EQUAL(4, image.at(0, 1));
  LONGS_EQUAL(200, image.at(2, 1));
}

TEST(PgmRead, RefusesOtherFormatsAndMalformedFiles) {
  ScratchDir dir;
  const std::string pixels(6, '\x10');
  // GIVEN each kind of bad file WHEN read THEN refused with a message naming the problem
  check_pgm_refused(dir, "P2\n3 2\n255\n1 2 3 4 5 6\n", "ASCII PGM (P2)");
  check_pgm_refused(dir, "P6\n3 2\n255\n" + pixels + pixels + pixels, "colour PPM (P6)");
  check_pgm_refused(dir, "P5\n3 2\n65535\n" + pixels + pixels, "16-bit PGM");
  check_pgm_refused(dir, "P5\n3 2\n0\n" + pixels, "maxval");
  check_pgm_refused(dir, "P5\n3 2\n255\n" + pixels.substr(0, 5), "truncated: 5 of 6");
  check_pgm_refused(dir, "P5\n0 2\n255\n", "width '0'");
  check_pgm_refused(dir, "P5\n3 x\n255\n", "height 'x'");
  check_pgm_refused(dir, "P5\n3 2", "maxval ''");
  check_pgm_refused(dir, "P5\n3 2\n100\n" + std::string(5, '\x10') + "\x65", "exceeds maxval");
  check_pgm_refused(dir, "", "not a binary PGM");
  check_pgm_refused(dir, "P5", "not a binary PGM");
  check_pgm_refused(dir, "GIF89a", "not a binary PGM");
  // AND the real image with its last row cut off is refused as truncated
  const std::string real = real_bytes("cones/left.pgm");
  check_pgm_refused(dir, real.substr(0, real.size() - 450), "truncated: 168300 of 168750");
}

TEST(PgmRead, ReportsMissingFiles) {
  GreyImage image;
  std::string error;
  CHECK_FALSE(read_pgm("/nonexistent/left.pgm", &image, &error));
  STRCMP_CONTAINS("/nonexistent/left.pgm: cannot open", error.c_str());
}

TEST_GROUP(PgmWrite){};

TEST(PgmWrite, RoundTripsAndLeavesNoTemporaryFile) {
  // GIVEN the real Cones image
  ScratchDir dir;
  GreyImage original;
  std::string error;
  CHECK(read_pgm(kStereoDir + "cones/left.pgm", &original, &error));
  // WHEN written and read back
  const std::string path = dir.file("copy.pgm");
  CHECK_TEXT(write_pgm(path, original, &error), error.c_str());
  GreyImage back;
  CHECK_TEXT(read_pgm(path, &back, &error), error.c_str());
  // THEN it is the same image, and only the output file exists
  LONGS_EQUAL(original.width_px, back.width_px);
  LONGS_EQUAL(original.height_px, back.height_px);
  CHECK(original.pixels == back.pixels);
  const std::vector<std::string> files = dir.files();
  LONGS_EQUAL(1, files.size());
  STRCMP_EQUAL("copy.pgm", files[0].c_str());
}

TEST(PgmWrite, RefusesInconsistentImagesAndUnwritablePlaces) {
  ScratchDir dir;
  std::string error;
  // GIVEN an image whose pixel count does not match its size THEN nothing is written
  GreyImage bad;
  bad.width_px = 4;
  bad.height_px = 4;
  bad.pixels.assign(15, 0);
  CHECK_FALSE(write_pgm(dir.file("bad.pgm"), bad, &error));
  STRCMP_CONTAINS("bad.pgm: not written", error.c_str());
  // AND a directory that does not exist is reported
  bad.pixels.assign(16, 0);
  CHECK_FALSE(write_pgm(dir.file("missing/out.pgm"), bad, &error));
  STRCMP_CONTAINS("missing/out.pgm: cannot create a temporary file", error.c_str());
  LONGS_EQUAL(0, dir.files().size());
}

TEST_GROUP(PfmRead){};

TEST(PfmRead, ReadsTheRealDisparitiesTheRightWayUp) {
  // GIVEN the ground-truth disparity maps and their image pairs
  struct Case {
    const char* name;
    int width_px;
    int height_px;
    float min_px;
    float max_px;
    long unknown;
  };
  const Case cases[] = {{"motorcycle", 741, 500, 7.2f, 59.9f, 27226},
                        {"cones", 450, 375, 5.5f, 55.0f, 5429}};
  for (const Case& c : cases) {
    const std::string dir = kStereoDir + c.name + "/";
    FloatImage disp;
    GreyImage left;
    GreyImage right;
    std::string error;
    // WHEN read
    CHECK_TEXT(read_pfm(dir + "disp0GT.pfm", &disp, &error), error.c_str());
    CHECK(read_pgm(dir + "left.pgm", &left, &error) && read_pgm(dir + "right.pgm", &right, &error));
    LONGS_EQUAL(c.width_px, disp.width_px);
    LONGS_EQUAL(c.height_px, disp.height_px);
    // THEN the known disparities span the README's range (to its 0.1 px rounding) and the
    // unknown ones are +inf (counts computed independently)
    const Range r = finite_range(disp);
    DOUBLES_EQUAL(c.min_px, r.min, 0.05);
    DOUBLES_EQUAL(c.max_px, r.max, 0.05);
    LONGS_EQUAL(c.unknown, r.infinite);
    // AND rows are top to bottom: the disparities carry left pixels onto matching right pixels
    // (measured mean error 7.8 / 7.6 grey levels), which the flipped map does not (30.7 / 29.5)
    CHECK(mean_match_error(left, right, disp, false) < 10.0);
    CHECK(mean_match_error(left, right, disp, true) > 20.0);
  }
}

TEST(PfmRead, HonoursTheByteOrderAndRowOrder) {
  // GIVEN a 2 x 3 big-endian PFM (positive scale) whose file rows run bottom to top
  ScratchDir dir;
  std::string bytes = "Pf\n2 3\n1.0\n";
  const float file_order[] = {5.0f, 6.0f, 3.0f, 4.0f, 1.0f, std::numeric_limits<float>::infinity()};
  for (float v : file_order) {
    unsigned char b[4];
    std::memcpy(b, &v, 4);
    for (int i = 3; i >= 0; --i) {  // the test host is little endian: write big endian
      bytes.push_back(static_cast<char>(b[i]));
    }
  }
  const std::string path = dir.file("be.pfm");
  write_raw(path, bytes);
  FloatImage image;
  std::string error;
  // WHEN read THEN the values are in display order, inf kept
  CHECK_TEXT(read_pfm(path, &image, &error), error.c_str());
  DOUBLES_EQUAL(1.0, image.at(0, 0), 0.0);
  CHECK(std::isinf(image.at(1, 0)) && image.at(1, 0) > 0.0f);
  DOUBLES_EQUAL(3.0, image.at(0, 1), 0.0);
  DOUBLES_EQUAL(6.0, image.at(1, 2), 0.0);
  // AND writing and reading back (little endian) gives the same image
  CHECK_TEXT(write_pfm(dir.file("le.pfm"), image, &error), error.c_str());
  FloatImage back;
  CHECK_TEXT(read_pfm(dir.file("le.pfm"), &back, &error), error.c_str());
  CHECK(back.values == image.values);
  std::string written;
  CHECK(read_file(dir.file("le.pfm"), &written, &error));
  STRCMP_CONTAINS("Pf\n2 3\n-1.0\n", written.substr(0, 12).c_str());
}

TEST(PfmRead, RefusesColourTruncatedAndMalformedFiles) {
  ScratchDir dir;
  const std::string floats(24, '\0');
  check_pfm_refused(dir, "PF\n2 3\n-1.0\n" + floats + floats + floats, "colour PFM (PF)");
  check_pfm_refused(dir, "Pf\n2 3\n-1.0\n" + floats.substr(0, 23), "truncated: 23 of 24");
  check_pfm_refused(dir, "Pf\n2 3\n0\n" + floats, "scale '0'");
  check_pfm_refused(dir, "Pf\n2 3\nabc\n" + floats, "scale 'abc'");
  check_pfm_refused(dir, "Pf\n2\n", "height");
  check_pfm_refused(dir, "P5\n2 3\n255\n", "not a grey PFM");
  const std::string real = real_bytes("motorcycle/disp0GT.pfm");
  check_pfm_refused(dir, real.substr(0, real.size() / 2), "truncated");
}
