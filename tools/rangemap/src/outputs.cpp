#include <cstdio>
#include <cstring>
#include <vector>

#include "rangemap_tool/rangemap_tool.hpp"
#include "tools/common/point_cloud_io.hpp"

namespace rovernav::rangemap_tool {

namespace {

void put(tools::GreyImage* img, int x, int y, std::uint8_t v) {
  if (x >= 0 && y >= 0 && x < img->width_px && y < img->height_px) {
    img->pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(img->width_px) +
                static_cast<std::size_t>(x)] = v;
  }
}

}  // namespace

std::string matches_csv(const rangemap::RangeMap& map) {
  std::string csv = "xl_px,yl_px,xr_px,yr_px,score,level\n";
  char row[128];
  for (std::size_t i = 0; i < map.size(); ++i) {
    const rangemap::RangePoint& p = map.at(i);
    const int n =
        std::snprintf(row, sizeof(row), "%u,%u,%.3f,%.3f,%.4f,%u\n", static_cast<unsigned>(p.xl_px),
                      static_cast<unsigned>(p.yl_px), p.xr.to_double(), p.yr.to_double(),
                      p.score_q15 / 32767.0, static_cast<unsigned>(p.level_px));
    csv.append(row, static_cast<std::size_t>(n));
  }
  return csv;
}

std::string points_ply(const rangemap::RangeMap& map) {
  std::vector<Eigen::Vector3f> points(map.size());
  for (std::size_t i = 0; i < map.size(); ++i) {
    points[i] = map.point(i);
  }
  return tools::ply_bytes(points.data(), points.size(), "rovernav range map, metres, rover frame");
}

tools::GreyImage overlay(const tools::GreyImage& left, const rangemap::RangeMap& map) {
  tools::GreyImage img = left;
  // Like the paper's Figs. 3, 5 and 6: a cross per interest point, its arms by level.
  for (std::size_t i = 0; i < map.size(); ++i) {
    const rangemap::RangePoint& p = map.at(i);
    const int arm = p.level_px >= 16 ? 3 : (p.level_px >= 8 ? 2 : (p.level_px >= 4 ? 1 : 0));
    const int x = p.xl_px;
    const int y = p.yl_px;
    for (int k = -arm; k <= arm; ++k) {
      put(&img, x + k, y, 255);
      put(&img, x, y + k, 255);
    }
  }
  return img;
}

}  // namespace rovernav::rangemap_tool
