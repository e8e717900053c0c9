#pragma once
// Point-cloud files for the host tools: PLY (ASCII and binary little endian) and PCD v0.7 (ASCII)
// in, binary little-endian PLY out. Only the x, y, z of each point are kept (metres, float).
//
// Readers: every element of a PLY is parsed (other elements such as `range_grid` lists are
// skipped item by item; `comment` and `obj_info` lines are ignored); vertex properties may come in
// any order and any PLY type. PCD fields other than x, y, z (normals, curvature, ...) are skipped.
// Truncated, malformed or over-long files and non-finite coordinates are rejected with a message
// "<file>: <problem>". Writers write to a temporary file beside the target and rename it, so a
// failed write never leaves a partial file.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rovernav::tools {

//! Points in metres; also a registration cloud adaptor (size(), point(i)).
struct PointCloud {
  std::vector<Eigen::Vector3f> points;  //!< x, y, z per point
  //! Number of points.
  std::size_t size() const { return points.size(); }
  //! Point i.
  Eigen::Vector3f point(std::size_t i) const { return points[i]; }
};

//! The pose of scan `scan` in a Stanford `.conf` file (lines "bmesh FILE tx ty tz qx qy qz qw";
//! the common-frame point is R(q)^T p + t); false with `*error` set on failure.
bool read_stanford_pose(const std::string& conf, const std::string& scan, Eigen::Isometry3d* pose,
                        std::string* error);

//! The ground truth with half of its rotation (about the same axis) and translation removed:
//! the start of the real-scan registration checks.
Eigen::Isometry3d half_of(const Eigen::Isometry3d& truth);

//! Reads a .ply or .pcd file (by extension, any case); false with `*error` set on failure.
bool read_point_cloud(const std::string& path, PointCloud* cloud, std::string* error);

//! Reads an ASCII or binary-little-endian PLY file; false with `*error` set on failure.
bool read_ply(const std::string& path, PointCloud* cloud, std::string* error);

//! read_ply on a file's bytes, `name` standing for the path in messages (read_ply calls it); the
//! cloud is empty after a failure.
bool parse_ply(const std::string& bytes, const std::string& name, PointCloud* cloud,
               std::string* error);
//! Reads an ASCII PCD v0.7 file (0.5 and 0.6 headers too); false with `*error` set on failure.
bool read_pcd(const std::string& path, PointCloud* cloud, std::string* error);
//! read_pcd on a file's bytes, `name` standing for the path in messages (read_pcd calls it); the
//! cloud is empty after a failure.
bool parse_pcd(const std::string& bytes, const std::string& name, PointCloud* cloud,
               std::string* error);

//! The bytes of a binary-little-endian PLY file of `count` finite points (float x y z), with a
//! comment line; for writers that commit several files together.
std::string ply_bytes(const Eigen::Vector3f* points, std::size_t count, const std::string& comment);

//! Writes `count` points as binary-little-endian PLY (float x y z), atomically (file_io.hpp's
//! write_file_atomically); false with `*error` set when a point is not finite or the file cannot
//! be written.
bool write_ply(const std::string& path, const Eigen::Vector3f* points, std::size_t count,
               std::string* error);

//! At most `max_points` points spread evenly over `cloud` (every point when it has no more).
PointCloud subsample_evenly(const PointCloud& cloud, std::size_t max_points);

}  // namespace rovernav::tools
