#pragma once
// Image files for the host tools: binary 8-bit PGM (P5) and grey PFM (Pf). Errors name the file
// and the problem ("<path>: <problem>"); writes are atomic (see file_io.hpp).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rovernav::tools {

//! An 8-bit grey image, row-major, top row first.
struct GreyImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> pixels;  //!< width_px * height_px values

  //! The pixel at column x, row y (unchecked).
  std::uint8_t at(int x_px, int y_px) const {
    return pixels[static_cast<std::size_t>(y_px) * static_cast<std::size_t>(width_px) +
                  static_cast<std::size_t>(x_px)];
  }
};

//! A float image, row-major, top row first (as displayed, whatever the file's order).
struct FloatImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<float> values;  //!< width_px * height_px values; +inf kept (Middlebury: unknown)

  //! The value at column x, row y (unchecked).
  float at(int x_px, int y_px) const {
    return values[static_cast<std::size_t>(y_px) * static_cast<std::size_t>(width_px) +
                  static_cast<std::size_t>(x_px)];
  }
};

//! Largest width or height the readers accept.
constexpr int kMaxImageSidePx = 32768;

//! Reads a binary PGM (P5) with maxval <= 255 (values as stored, not rescaled); header comments
//! are skipped; P2, P6, 16-bit, truncated or malformed files are refused.
bool read_pgm(const std::string& path, GreyImage* out, std::string* error);

//! read_pgm on a file's bytes, `name` standing for the path in messages (read_pgm calls it); on
//! failure *out is unchanged.
bool parse_pgm(const std::string& data, const std::string& name, GreyImage* out,
               std::string* error);

//! Writes a binary PGM (P5, maxval 255) atomically.
bool write_pgm(const std::string& path, const GreyImage& image, std::string* error);

//! Reads a grey PFM (Pf): the scale's sign gives the byte order (negative: little endian), rows
//! are stored bottom to top and returned top to bottom; colour (PF) or truncated files are refused.
bool read_pfm(const std::string& path, FloatImage* out, std::string* error);

//! read_pfm on a file's bytes, `name` standing for the path in messages (read_pfm calls it); on
//! failure *out is unchanged.
bool parse_pfm(const std::string& data, const std::string& name, FloatImage* out,
               std::string* error);

//! Writes a grey PFM atomically (little endian, scale -1, rows bottom to top as the format says).
bool write_pfm(const std::string& path, const FloatImage& image, std::string* error);

}  // namespace rovernav::tools
