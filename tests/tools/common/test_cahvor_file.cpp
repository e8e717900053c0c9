// CAHVOR model files: the real Motorcycle models, file/line messages, and atomic writing.
#include <stdlib.h>
#include <unistd.h>

#include <limits>
#include <string>

#include "tools/common/cahvor_file.hpp"
#include "tools/common/file_io.hpp"

// CppUTest last: its leak detector redefines new for what follows.
#include <CppUTest/TestHarness.h>

using namespace rovernav;
using namespace rovernav::tools;

namespace {

const std::string kMotorcycleDir = ROVERNAV_TEST_DATA_DIR "/stereo/motorcycle/";

}  // namespace

TEST_GROUP(CahvorFile) {
  std::string dir;
  void setup() override {
    char name[] = "/tmp/rovernav-cahvor-file-XXXXXX";
    dir = ::mkdtemp(name) != nullptr ? name : "";
  }
  void teardown() override {
    for (const char* f : {"/bad.cahvor", "/copy.cahvor"}) {
      ::unlink((dir + f).c_str());
    }
    ::rmdir(dir.c_str());
  }
};

TEST(CahvorFile, ReadsTheRealModels) {
  // GIVEN the Motorcycle models WHEN read THEN they form a 193.001 mm pair
  camera::Cahvor left;
  camera::Cahvor right;
  std::string error;
  CHECK_TEXT(read_cahvor_file(kMotorcycleDir + "left.cahvor", &left, &error), error.c_str());
  CHECK_TEXT(read_cahvor_file(kMotorcycleDir + "right.cahvor", &right, &error), error.c_str());
  DOUBLES_EQUAL(0.193001, camera::baseline_m(left, right), 1e-12);
}

TEST(CahvorFile, NamesTheFileAndLineOfAProblem) {
  // GIVEN a model whose V line holds two numbers
  std::string text;
  std::string error;
  CHECK(read_file(kMotorcycleDir + "left.cahvor", &text, &error));
  text.replace(text.find("V = 0 994.978 254.877"), 21, "V = 0 994.978");
  const std::string path = dir + "/bad.cahvor";
  CHECK(write_file_atomically(path, text, &error));
  camera::Cahvor model;
  // WHEN read THEN the message is "<path>:<line>: bad number ..."
  CHECK_FALSE(read_cahvor_file(path, &model, &error));
  STRCMP_CONTAINS((path + ":7: bad number").c_str(), error.c_str());
  // AND a missing field is reported without a line
  CHECK(write_file_atomically(path, "Model = CAHVOR\nDimensions = 4 4\n", &error));
  CHECK_FALSE(read_cahvor_file(path, &model, &error));
  STRCMP_CONTAINS((path + ": missing field").c_str(), error.c_str());
  // AND a missing file is reported
  CHECK_FALSE(read_cahvor_file(dir + "/none.cahvor", &model, &error));
  STRCMP_CONTAINS("none.cahvor: cannot open", error.c_str());
}

TEST(CahvorFile, WritesWhatItReads) {
  // GIVEN the nominal rover camera WHEN written and read back THEN the same model
  camera::Cahvor left;
  camera::Cahvor right;
  camera::nominal_stereo_pair(&left, &right);
  const std::string path = dir + "/copy.cahvor";
  std::string error;
  CHECK_TEXT(write_cahvor_file(path, left, &error), error.c_str());
  camera::Cahvor back;
  CHECK_TEXT(read_cahvor_file(path, &back, &error), error.c_str());
  CHECK(back.c == left.c && back.a == left.a && back.h == left.h && back.v == left.v &&
        back.o == left.o && back.r == left.r);
  // AND a model with a non-finite value is refused, leaving the old file
  left.c.x() = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(write_cahvor_file(path, left, &error));
  STRCMP_CONTAINS("copy.cahvor: the model does not fit", error.c_str());
  CHECK(read_cahvor_file(path, &back, &error));
}
