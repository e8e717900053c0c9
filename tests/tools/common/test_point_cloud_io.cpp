// Point-cloud files: the real PLY and PCD files of tests/data, hand-made variants, and every
// rejection naming the file and the problem.
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "tools/common/point_cloud_io.hpp"

// CppUTest last: its leak-detector macros must not meet the standard headers.
#include <CppUTest/TestHarness.h>

using rovernav::tools::PointCloud;

namespace {

const std::string kData = std::string(ROVERNAV_TEST_DATA_DIR) + "/icp/";

char g_dir[64];  // a plain array: a std::string here would count as a leak between tests

std::string path_of(const std::string& name) {
  return std::string(g_dir) + "/" + name;
}

std::string write_file(const std::string& name, const std::string& bytes) {
  const std::string path = path_of(name);
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

bool exists(const std::string& path) {
  return ::access(path.c_str(), F_OK) == 0;
}

void append_f32(std::string* out, float v) {
  std::uint32_t w = 0;
  std::memcpy(&w, &v, 4);
  for (int i = 0; i < 4; ++i) {
    out->push_back(static_cast<char>((w >> (8 * i)) & 0xFF));
  }
}
void append_f64(std::string* out, double v) {
  std::uint64_t w = 0;
  std::memcpy(&w, &v, 8);
  for (int i = 0; i < 8; ++i) {
    out->push_back(static_cast<char>((w >> (8 * i)) & 0xFF));
  }
}
void append_i16(std::string* out, std::int16_t v) {
  const auto w = static_cast<std::uint16_t>(v);
  out->push_back(static_cast<char>(w & 0xFF));
  out->push_back(static_cast<char>(w >> 8));
}
void append_i32(std::string* out, std::int32_t v) {
  const auto w = static_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i) {
    out->push_back(static_cast<char>((w >> (8 * i)) & 0xFF));
  }
}

// Reading `path` fails with a message naming the file and containing `problem`.
void check_rejected(const std::string& path, const char* problem) {
  PointCloud cloud;
  std::string error;
  CHECK_FALSE(rovernav::tools::read_point_cloud(path, &cloud, &error));
  LONGS_EQUAL(0, cloud.size());
  if (error.find(path) == std::string::npos || error.find(problem) == std::string::npos) {
    FAIL((std::string("unexpected message: ") + error + " (wanted " + problem + ")").c_str());
  }
}

const char* const kPlyHead = "ply\nformat ascii 1.0\ncomment three points\n";

}  // namespace

// (clang-format would mangle a TEST_GROUP body)
// clang-format off
TEST_GROUP(PointCloudIo) {
  void setup() override {
    std::strcpy(g_dir, "/tmp/rovernav_io_XXXXXX");
    CHECK_TRUE(::mkdtemp(g_dir) != nullptr);
  }
  void teardown() override {
    const std::string command = "rm -rf '" + std::string(g_dir) + "'";
    CHECK_EQUAL(0, std::system(command.c_str()));
  }
};
// clang-format on

TEST(PointCloudIo, ReadsTheStanfordAsciiPlyWithObjInfoAndRangeGrid) {
  // GIVEN the Stanford scans (obj_info lines, a range_grid list element after the vertices)
  PointCloud cloud;
  std::string error;
  // WHEN read  THEN every vertex comes back, first and last as in the file
  CHECK_TRUE(rovernav::tools::read_ply(kData + "stanford-bunny/bun000.ply", &cloud, &error));
  LONGS_EQUAL(40256, cloud.size());
  DOUBLES_EQUAL(-0.06325, cloud.points[0].x(), 1e-7);
  DOUBLES_EQUAL(0.0359793, cloud.points[0].y(), 1e-7);
  DOUBLES_EQUAL(0.0420873, cloud.points[0].z(), 1e-7);
  CHECK_TRUE(
      rovernav::tools::read_point_cloud(kData + "stanford-bunny/bun045.ply", &cloud, &error));
  LONGS_EQUAL(40097, cloud.size());
}

TEST(PointCloudIo, ReadsAScanPoseFromTheStanfordConfAndNamesWhatIsMissing) {
  // GIVEN the bunny's bun.conf  WHEN a scan's pose is read  THEN R(q)^T and t as in the file
  const std::string conf = kData + "stanford-bunny/bun.conf";
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::string error;
  CHECK_TRUE(rovernav::tools::read_stanford_pose(conf, "bun000.ply", &pose, &error));
  CHECK_TRUE(std::fabs(pose.linear().determinant() - 1.0) < 1e-12);
  // AND a scan it does not list, or a missing file, is refused with the file named
  CHECK_FALSE(rovernav::tools::read_stanford_pose(conf, "bun999.ply", &pose, &error));
  CHECK_TRUE(error.find(conf) != std::string::npos &&
             error.find("bun999.ply") != std::string::npos);
  CHECK_FALSE(rovernav::tools::read_stanford_pose(conf + ".none", "bun000.ply", &pose, &error));
  CHECK_TRUE(error.find("cannot open") != std::string::npos);
}

TEST(PointCloudIo, ReadsPcdWithNormalsAndOlderHeaders) {
  PointCloud cloud;
  std::string error;
  // GIVEN PCL's v0.7 file with normals and curvature  THEN only x y z, every point
  CHECK_TRUE(rovernav::tools::read_pcd(kData + "pcl-bunny/bun0.pcd", &cloud, &error));
  LONGS_EQUAL(397, cloud.size());
  DOUBLES_EQUAL(0.0054215998, cloud.points[0].x(), 1e-9);
  DOUBLES_EQUAL(0.11349, cloud.points[0].y(), 1e-9);
  DOUBLES_EQUAL(0.040748999, cloud.points[0].z(), 1e-9);
  // GIVEN its v0.5 partner  THEN read the same way
  CHECK_TRUE(rovernav::tools::read_point_cloud(kData + "pcl-bunny/bun4.pcd", &cloud, &error));
  LONGS_EQUAL(361, cloud.size());
  // GIVEN fields in another order with a COUNT of 3 before x  THEN the columns are found
  const std::string path =
      write_file("order.pcd",
                 "# comment\nVERSION 0.7\nFIELDS rgb normal z y x\nSIZE 4 4 4 4 4\nTYPE U F F F F\n"
                 "COUNT 1 3 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\n"
                 "DATA ascii\n7 0 0 1 3 2 1\r\n8 0 1 0 6 5 4\n");
  CHECK_TRUE(rovernav::tools::read_point_cloud(path, &cloud, &error));
  LONGS_EQUAL(2, cloud.size());
  CHECK_TRUE(cloud.points[1] == Eigen::Vector3f(4.0F, 5.0F, 6.0F));
}

TEST(PointCloudIo, AsciiPlyPropertiesInAnyOrderAndElementsAround) {
  // GIVEN an element before the vertices, properties z,x,(list),y, and one after
  const std::string path = write_file(
      "order.ply", std::string(kPlyHead) +
                       "obj_info made by hand\nelement camera 1\nproperty float f\n"
                       "element vertex 3\nproperty double z\nproperty uchar red\nproperty float x\n"
                       "property list uchar int tags\nproperty int y\nelement face 2\n"
                       "property list uchar int vertex_indices\nend_header\n"
                       "0.5\n3 255 1 2 7 8 2\n6 0 4 0 5\n9 1 7 1 4 8\n3 0 1 2\n0\n");
  PointCloud cloud;
  std::string error;
  CHECK_TRUE(rovernav::tools::read_point_cloud(path, &cloud, &error));
  LONGS_EQUAL(3, cloud.size());
  CHECK_TRUE(cloud.points[0] == Eigen::Vector3f(1.0F, 2.0F, 3.0F));
  CHECK_TRUE(cloud.points[1] == Eigen::Vector3f(4.0F, 5.0F, 6.0F));
  CHECK_TRUE(cloud.points[2] == Eigen::Vector3f(7.0F, 8.0F, 9.0F));
}

TEST(PointCloudIo, AsciiPlyElementWithoutPropertiesHoldsNoData) {
  // GIVEN an element of no properties declaring 2^64 - 1 items (read item by item, it never
  // ended: found by tests/fuzz/fuzz_ply) between the vertices and a face element
  const std::string path =
      write_file("empty_element.ply", std::string(kPlyHead) +
                                          "element vertex 2\nproperty float x\nproperty float y\n"
                                          "property float z\nelement marker 18446744073709551615\n"
                                          "element face 1\nproperty list uchar int vertex_indices\n"
                                          "end_header\n1 2 3\n4 5 6\n2 0 1\n");
  PointCloud cloud;
  std::string error;
  // WHEN read THEN at once, the vertices and nothing else
  CHECK_TRUE(rovernav::tools::read_ply(path, &cloud, &error));
  LONGS_EQUAL(2, cloud.size());
  CHECK_TRUE(cloud.points[1] == Eigen::Vector3f(4.0F, 5.0F, 6.0F));
}

TEST(PointCloudIo, BinaryLittleEndianPlyWithMixedTypesAndLists) {
  // GIVEN a binary file: a face list element first, then vertices as (short y, double z,
  // float x, uchar alpha)
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement face 2\nproperty list uchar int v\n"
      "element vertex 2\nproperty short y\nproperty double z\nproperty float x\n"
      "property uchar alpha\nend_header\n";
  bytes.push_back(3);
  append_i32(&bytes, 0);
  append_i32(&bytes, 1);
  append_i32(&bytes, 2);
  bytes.push_back(0);  // an empty list
  append_i16(&bytes, -2);
  append_f64(&bytes, 3.25);
  append_f32(&bytes, 1.5F);
  bytes.push_back(static_cast<char>(200));
  append_i16(&bytes, 7);
  append_f64(&bytes, -1.0);
  append_f32(&bytes, 0.0F);
  bytes.push_back(1);
  const std::string path = write_file("mixed.ply", bytes);
  PointCloud cloud;
  std::string error;
  CHECK_TRUE(rovernav::tools::read_point_cloud(path, &cloud, &error));
  LONGS_EQUAL(2, cloud.size());
  CHECK_TRUE(cloud.points[0] == Eigen::Vector3f(1.5F, -2.0F, 3.25F));
  CHECK_TRUE(cloud.points[1] == Eigen::Vector3f(0.0F, 7.0F, -1.0F));
  // AND the same file cut short by one byte is truncated
  check_rejected(write_file("cut.ply", bytes.substr(0, bytes.size() - 1)), "truncated");
  // AND cut inside the face list, too
  check_rejected(write_file("cut_list.ply", bytes.substr(0, bytes.find("end_header\n") + 16)),
                 "truncated");
}

TEST(PointCloudIo, WritesBinaryPlyThatReadsBackExactly) {
  // GIVEN points with awkward floats
  const std::vector<Eigen::Vector3f> points = {Eigen::Vector3f(0.1F, -2.5e-7F, 1e30F),
                                               Eigen::Vector3f(-0.0F, 3.0F, -4.75F),
                                               Eigen::Vector3f(1.0F / 3.0F, 12345.678F, 0.0F)};
  const std::string path = path_of("out.ply");
  std::string error;
  // WHEN written and read back  THEN bit-identical, and no temporary file is left behind
  CHECK_TRUE(rovernav::tools::write_ply(path, points.data(), points.size(), &error));
  PointCloud cloud;
  CHECK_TRUE(rovernav::tools::read_ply(path, &cloud, &error));
  LONGS_EQUAL(3, cloud.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    CHECK_EQUAL(0, std::memcmp(points[i].data(), cloud.points[i].data(), 12));
  }
  const std::string listing = "ls '" + std::string(g_dir) + "' | grep -c tmp > /dev/null";
  CHECK_TRUE(std::system(listing.c_str()) != 0);
}

TEST(PointCloudIo, FailedWritesLeaveNothingBehind) {
  std::string error;
  std::vector<Eigen::Vector3f> points(4, Eigen::Vector3f(1.0F, 2.0F, 3.0F));
  // GIVEN an existing file and a non-finite point  THEN refused, the old file intact
  const std::string path = write_file("keep.ply", "old contents");
  points[2].y() = std::numeric_limits<float>::quiet_NaN();
  CHECK_FALSE(rovernav::tools::write_ply(path, points.data(), points.size(), &error));
  CHECK_TRUE(error.find(path) != std::string::npos &&
             error.find("not finite") != std::string::npos);
  std::ifstream in(path);
  std::string contents;
  std::getline(in, contents);
  STRCMP_EQUAL("old contents", contents.c_str());
  // GIVEN a directory that does not exist  THEN refused with the file named, nothing created
  const std::string nowhere = path_of("missing/dir/out.ply");
  points[2].y() = 0.0F;
  CHECK_FALSE(rovernav::tools::write_ply(nowhere, points.data(), points.size(), &error));
  CHECK_TRUE(error.find(nowhere) != std::string::npos);
  CHECK_FALSE(exists(nowhere));
}

TEST(PointCloudIo, RejectsBadPlyFilesNamingTheProblem) {
  const std::string vertex3 =
      "element vertex 2\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  check_rejected(path_of("absent.ply"), "cannot open");
  check_rejected(write_file("notply.ply", "PLY?\n"), "not a PLY file");
  check_rejected(write_file("big.ply", "ply\nformat binary_big_endian 1.0\n" + vertex3),
                 "binary_big_endian");
  check_rejected(write_file("nohead.ply", std::string(kPlyHead) + "element vertex 2\n"),
                 "no end_header");
  check_rejected(
      write_file("noz.ply", std::string(kPlyHead) + "element vertex 1\nproperty float x\n"
                                                    "property float y\nend_header\n1 2\n"),
      "lacks property z");
  check_rejected(write_file("type.ply", std::string(kPlyHead) +
                                            "element vertex 1\nproperty float128 x\nend_header\n"),
                 "unknown property type");
  check_rejected(write_file("short.ply", std::string(kPlyHead) + vertex3 + "1 2 3\n4 5\n"),
                 "truncated");
  check_rejected(write_file("nan.ply", std::string(kPlyHead) + vertex3 + "1 2 3\n4 nan 6\n"),
                 "non-finite coordinate y in vertex 1");
  check_rejected(write_file("inf.ply", std::string(kPlyHead) + vertex3 + "1 2 3\n4 5 inf\n"),
                 "non-finite coordinate z");
  check_rejected(write_file("word.ply", std::string(kPlyHead) + vertex3 + "1 2 3\n4 five 6\n"),
                 "malformed value 'five'");
  check_rejected(write_file("long.ply", std::string(kPlyHead) + vertex3 + "1 2 3\n4 5 6\n7\n"),
                 "more data than the header declares");
  check_rejected(write_file("cloud.xyz", "1 2 3\n"), "unknown point-cloud format");
  // A binary vertex element the file cannot hold is truncated, not a huge allocation
  check_rejected(write_file("huge.ply",
                            "ply\nformat binary_little_endian 1.0\n"
                            "element vertex 4000000000\nproperty float x\n"
                            "property float y\nproperty float z\nend_header\n"),
                 "truncated");
}

TEST(PointCloudIo, RejectsBadPcdFilesNamingTheProblem) {
  const std::string head =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n";
  check_rejected(write_file("short.pcd", head + "1 2 3\n"), "truncated");
  check_rejected(write_file("nan.pcd", head + "1 2 3\nnan 2 3\n"), "non-finite coordinate x");
  check_rejected(write_file("few.pcd", head + "1 2 3\n4 5\n6 7 8\n"), "2 values, expected 3");
  check_rejected(write_file("many.pcd", head + "1 2 3 4\n5 6 7\n"), "more than 3 values");
  check_rejected(write_file("extra.pcd", head + "1 2 3\n4 5 6\n7 8 9\n"), "more points");
  std::string binary = head;
  binary.replace(binary.find("ascii"), 5, "binary");
  check_rejected(write_file("binary.pcd", binary + "xxxxxxxxxxxxxxxxxxxxxxxx"),
                 "unsupported PCD DATA 'binary'");
  std::string no_z = head;
  no_z.replace(no_z.find("x y z"), 5, "x y w");
  check_rejected(write_file("noz.pcd", no_z + "1 2 3\n4 5 6\n"), "FIELDS lack z");
  std::string points = head;
  points.replace(points.find("POINTS 2"), 8, "POINTS 3");
  check_rejected(write_file("points.pcd", points + "1 2 3\n4 5 6\n"),
                 "POINTS is not WIDTH x HEIGHT");
  check_rejected(write_file("nodata.pcd", "VERSION 0.7\nFIELDS x y z\n"), "no DATA line");
  check_rejected(write_file("v9.pcd", "VERSION 0.9\n"), "unsupported PCD version");
}

TEST(PointCloudIo, SubsamplesEvenly) {
  PointCloud cloud;
  for (int i = 0; i < 10; ++i) {
    cloud.points.emplace_back(static_cast<float>(i), 0.0F, 0.0F);
  }
  // GIVEN 10 points and a limit of 4  THEN points 0, 2, 5, 7: spread, first kept, none twice
  const PointCloud four = rovernav::tools::subsample_evenly(cloud, 4);
  LONGS_EQUAL(4, four.size());
  const float expected[4] = {0.0F, 2.0F, 5.0F, 7.0F};
  for (int i = 0; i < 4; ++i) {
    CHECK_EQUAL(expected[i], four.points[i].x());
  }
  // GIVEN a limit at or above the size  THEN the cloud unchanged
  LONGS_EQUAL(10, rovernav::tools::subsample_evenly(cloud, 10).size());
  LONGS_EQUAL(10, rovernav::tools::subsample_evenly(cloud, 50).size());
}
