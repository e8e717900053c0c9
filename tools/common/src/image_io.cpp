// PGM (P5) and PFM (Pf) readers and writers.
#include "tools/common/image_io.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "tools/common/file_io.hpp"

namespace rovernav::tools {

namespace {

constexpr std::size_t kMaxImageFileBytes = std::size_t{1} << 32;

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// Reads the whitespace- and comment-separated tokens of a Netpbm-style header.
class HeaderReader {
 public:
  explicit HeaderReader(const std::string& data) : data_(data) {}

  // The next token (skipping whitespace and `#` comments up to the line end); empty at the end.
  std::string token() {
    for (;;) {
      while (pos_ < data_.size() && is_space(data_[pos_])) {
        ++pos_;
      }
      if (pos_ < data_.size() && data_[pos_] == '#') {
        while (pos_ < data_.size() && data_[pos_] != '\n') {
          ++pos_;
        }
        continue;
      }
      break;
    }
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !is_space(data_[pos_]) && data_[pos_] != '#') {
      ++pos_;
    }
    return data_.substr(start, pos_ - start);
  }

  // Consumes the single whitespace character that ends the header; false if there is none.
  bool end_of_header() {
    if (pos_ < data_.size() && is_space(data_[pos_])) {
      ++pos_;
      return true;
    }
    return false;
  }

  std::size_t position() const { return pos_; }

 private:
  const std::string& data_;
  std::size_t pos_ = 0;
};

// A positive decimal integer no larger than limit; false otherwise.
bool to_int(const std::string& token, long limit, long* value) {
  if (token.empty() || token.size() > 10) {
    return false;
  }
  long v = 0;
  for (char c : token) {
    if (c < '0' || c > '9') {
      return false;
    }
    v = v * 10 + (c - '0');
  }
  if (v < 1 || v > limit) {
    return false;
  }
  *value = v;
  return true;
}

bool fail(std::string* error, const std::string& path, const std::string& problem) {
  *error = path + ": " + problem;
  return false;
}

bool read_size(HeaderReader* header, const std::string& path, const char* format, int* width,
               int* height, std::string* error) {
  long w = 0;
  long h = 0;
  const std::string wt = header->token();
  if (!to_int(wt, kMaxImageSidePx, &w)) {
    return fail(error, path,
                std::string("bad ") + format + " header: width '" + wt + "' is not 1.." +
                    std::to_string(kMaxImageSidePx));
  }
  const std::string ht = header->token();
  if (!to_int(ht, kMaxImageSidePx, &h)) {
    return fail(error, path,
                std::string("bad ") + format + " header: height '" + ht + "' is not 1.." +
                    std::to_string(kMaxImageSidePx));
  }
  *width = static_cast<int>(w);
  *height = static_cast<int>(h);
  return true;
}

bool host_is_little_endian() {
  const std::uint32_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

}  // namespace

bool read_pgm(const std::string& path, GreyImage* out, std::string* error) {
  std::string data;
  if (!read_file(path, &data, error, kMaxImageFileBytes)) {
    return false;
  }
  return parse_pgm(data, path, out, error);
}

bool parse_pgm(const std::string& data, const std::string& path, GreyImage* out,
               std::string* error) {
  const std::string magic = data.substr(0, 2);
  if (magic == "P2") {
    return fail(error, path, "ASCII PGM (P2) is not supported; need binary PGM (P5)");
  }
  if (magic == "P6" || magic == "P3") {
    return fail(error, path, "colour PPM (" + magic + ") is not supported; need grey PGM (P5)");
  }
  if (magic != "P5" || data.size() < 3 || !is_space(data[2])) {
    return fail(error, path, "not a binary PGM (P5) file");
  }
  HeaderReader header(data);
  header.token();  // the magic
  GreyImage image;
  if (!read_size(&header, path, "PGM", &image.width_px, &image.height_px, error)) {
    return false;
  }
  long maxval = 0;
  const std::string mt = header.token();
  if (!to_int(mt, 65535, &maxval)) {
    return fail(error, path, "bad PGM header: maxval '" + mt + "' is not 1..255");
  }
  if (maxval > 255) {
    return fail(error, path,
                "16-bit PGM (maxval " + mt + ") is not supported; need 8-bit (maxval <= 255)");
  }
  if (!header.end_of_header()) {
    return fail(error, path, "bad PGM header: no whitespace after maxval");
  }
  const std::size_t count =
      static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px);
  const std::size_t available = data.size() - header.position();
  if (available < count) {
    return fail(error, path,
                "truncated: " + std::to_string(available) + " of " + std::to_string(count) +
                    " pixel bytes (" + std::to_string(image.width_px) + " x " +
                    std::to_string(image.height_px) + ")");
  }
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(data.data() + header.position());
  image.pixels.assign(bytes, bytes + count);
  for (std::size_t i = 0; i < count; ++i) {
    if (image.pixels[i] > maxval) {
      return fail(error, path,
                  "pixel " + std::to_string(image.pixels[i]) + " at (" +
                      std::to_string(i % static_cast<std::size_t>(image.width_px)) + ", " +
                      std::to_string(i / static_cast<std::size_t>(image.width_px)) +
                      ") exceeds maxval " + mt);
    }
  }
  *out = std::move(image);
  return true;
}

bool write_pgm(const std::string& path, const GreyImage& image, std::string* error) {
  const std::size_t count =
      static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px);
  if (image.width_px < 1 || image.height_px < 1 || image.pixels.size() != count) {
    return fail(error, path,
                "not written: image of " + std::to_string(image.width_px) + " x " +
                    std::to_string(image.height_px) + " px holds " +
                    std::to_string(image.pixels.size()) + " pixels");
  }
  std::string data =
      "P5\n" + std::to_string(image.width_px) + " " + std::to_string(image.height_px) + "\n255\n";
  data.append(reinterpret_cast<const char*>(image.pixels.data()), count);
  return write_file_atomically(path, data, error);
}

bool read_pfm(const std::string& path, FloatImage* out, std::string* error) {
  std::string data;
  if (!read_file(path, &data, error, kMaxImageFileBytes)) {
    return false;
  }
  return parse_pfm(data, path, out, error);
}

bool parse_pfm(const std::string& data, const std::string& path, FloatImage* out,
               std::string* error) {
  const std::string magic = data.substr(0, 2);
  if (magic == "PF") {
    return fail(error, path, "colour PFM (PF) is not supported; need grey PFM (Pf)");
  }
  if (magic != "Pf" || data.size() < 3 || !is_space(data[2])) {
    return fail(error, path, "not a grey PFM (Pf) file");
  }
  HeaderReader header(data);
  header.token();
  FloatImage image;
  if (!read_size(&header, path, "PFM", &image.width_px, &image.height_px, error)) {
    return false;
  }
  const std::string st = header.token();
  char* end = nullptr;
  const double scale = std::strtod(st.c_str(), &end);
  if (st.empty() || end != st.c_str() + st.size() || !std::isfinite(scale) || scale == 0.0) {
    return fail(error, path, "bad PFM header: scale '" + st + "' is not a non-zero number");
  }
  if (!header.end_of_header()) {
    return fail(error, path, "bad PFM header: no whitespace after the scale");
  }
  const std::size_t count =
      static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px);
  const std::size_t available = data.size() - header.position();
  if (available < 4 * count) {
    return fail(error, path,
                "truncated: " + std::to_string(available) + " of " + std::to_string(4 * count) +
                    " data bytes (" + std::to_string(image.width_px) + " x " +
                    std::to_string(image.height_px) + " floats)");
  }
  const bool swap = (scale < 0.0) != host_is_little_endian();
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data() + header.position());
  image.values.resize(count);
  const std::size_t width = static_cast<std::size_t>(image.width_px);
  for (std::size_t i = 0; i < count; ++i) {
    unsigned char b[4];
    std::memcpy(b, bytes + 4 * i, 4);
    if (swap) {
      std::swap(b[0], b[3]);
      std::swap(b[1], b[2]);
    }
    float v = 0.0f;
    std::memcpy(&v, b, 4);
    // File row r (from the bottom) is image row height - 1 - r.
    const std::size_t file_row = i / width;
    const std::size_t row = static_cast<std::size_t>(image.height_px) - 1 - file_row;
    image.values[row * width + i % width] = v;
  }
  *out = std::move(image);
  return true;
}

bool write_pfm(const std::string& path, const FloatImage& image, std::string* error) {
  const std::size_t count =
      static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px);
  if (image.width_px < 1 || image.height_px < 1 || image.values.size() != count) {
    return fail(error, path,
                "not written: image of " + std::to_string(image.width_px) + " x " +
                    std::to_string(image.height_px) + " px holds " +
                    std::to_string(image.values.size()) + " values");
  }
  std::string data =
      "Pf\n" + std::to_string(image.width_px) + " " + std::to_string(image.height_px) + "\n-1.0\n";
  const bool swap = !host_is_little_endian();
  const std::size_t width = static_cast<std::size_t>(image.width_px);
  for (int row = image.height_px - 1; row >= 0; --row) {
    for (std::size_t x = 0; x < width; ++x) {
      unsigned char b[4];
      std::memcpy(b, &image.values[static_cast<std::size_t>(row) * width + x], 4);
      if (swap) {
        std::swap(b[0], b[3]);
        std::swap(b[1], b[2]);
      }
      data.append(reinterpret_cast<const char*>(b), 4);
    }
  }
  return write_file_atomically(path, data, error);
}

}  // namespace rovernav::tools
