#pragma once
// Shared fixtures of the camera tests: file reading and a strongly distorted wide camera.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "fsw/camera/cahvor.hpp"

namespace rovernav::camera::test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

//! A 120-degree (pinhole-equivalent) 256 x 243 camera looking along +x of the rover frame, with
//! strong barrel distortion (r1 = -0.05, r2 = 0.003: about 22 px at the image edge).
inline PinholeSpec wide_spec() {
  PinholeSpec s;
  s.centre_m = Eigen::Vector3d(0.2, 0.05, 0.5);
  s.axis = Eigen::Vector3d(1.0, 0.0, 0.0);
  s.right = Eigen::Vector3d(0.0, -1.0, 0.0);
  s.down = Eigen::Vector3d(0.0, 0.0, -1.0);
  s.fx_px = 128.0 / std::tan(60.0 * M_PI / 180.0);
  s.fy_px = s.fx_px;
  s.cx_px = 127.5;
  s.cy_px = 121.0;
  s.r0 = 0.0;
  s.r1 = -0.05;
  s.r2 = 0.003;
  s.width_px = 256;
  s.height_px = 243;
  return s;
}

inline Cahvor wide_camera() {
  return cahvor_from_pinhole(wide_spec());
}

}  // namespace rovernav::camera::test
