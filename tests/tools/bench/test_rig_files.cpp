#include <cstdio>
#include <string>

#include "fsw/camera/cahvor.hpp"
#include "host_sim/sim/stereo_rig.hpp"
#include "tools/bench/rig_files.hpp"

// CppUTest last: its leak detector redefines operator new for what follows.
#include <CppUTest/TestHarness.h>

using namespace rovernav;

TEST_GROUP(BenchRigFiles){};

TEST(BenchRigFiles, WritesBothModelsAsCahvorFilesAndNamesTheFileOnFailure) {
  // GIVEN the nominal simulated rig
  const sim::StereoRig rig(sim::StereoRigConfig::nominal());
  std::string error;
  const std::string dir = "/tmp";
  const std::string lp = dir + "/bench_rig_files_test_left.cahvor";
  const std::string rp = dir + "/bench_rig_files_test_right.cahvor";
  // WHEN its models are written THEN the left file parses back to the left model
  CHECK_TRUE(bench::write_cahvor_files(rig, lp, rp, &error));
  std::FILE* f = std::fopen(lp.c_str(), "rb");
  CHECK(f != nullptr);
  char text[2048] = {};
  const std::size_t n = std::fread(text, 1, sizeof(text) - 1, f);
  std::fclose(f);
  camera::Cahvor back;
  std::uint32_t line = 0;
  CHECK(camera::parse_cahvor(text, n, &back, &line) == camera::ParseStatus::kOk);
  CHECK(back.a.isApprox(rig.left_model().a, 1e-12));
  std::remove(lp.c_str());
  std::remove(rp.c_str());
  // AND a file that cannot be written is named in the error
  CHECK_FALSE(bench::write_cahvor_files(rig, "/nonexistent-dir/l.cahvor", rp, &error));
  STRCMP_CONTAINS("/nonexistent-dir/l.cahvor", error.c_str());
}
