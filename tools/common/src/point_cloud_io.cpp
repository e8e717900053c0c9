#include "tools/common/point_cloud_io.hpp"

#include "tools/common/file_io.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace rovernav::tools {

namespace {

bool fail(const std::string& path, const std::string& problem, std::string* error) {
  if (error != nullptr) {
    *error = path + ": " + problem;
  }
  return false;
}

std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  std::string word;
  while (in >> word) {
    words.push_back(word);
  }
  return words;
}

bool parse_uint64(const std::string& text, std::uint64_t* value) {
  if (text.empty() || text[0] == '-' || text[0] == '+') {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (errno != 0 || end != text.c_str() + text.size()) {
    return false;
  }
  *value = v;
  return true;
}

// One whitespace-separated token of a text body, NUL-terminated in a small buffer.
class Tokenizer {
 public:
  Tokenizer(const char* begin, const char* end) : p_(begin), end_(end) {}
  // False at the end of the data; `*too_long` when a token does not fit the buffer.
  bool next(const char** token, bool* too_long) {
    while (p_ < end_ && is_space(*p_)) {
      ++p_;
    }
    if (p_ == end_) {
      return false;
    }
    std::size_t n = 0;
    *too_long = false;
    while (p_ < end_ && !is_space(*p_)) {
      if (n + 1U < sizeof(buffer_)) {
        buffer_[n++] = *p_;
      } else {
        *too_long = true;
      }
      ++p_;
    }
    buffer_[n] = '\0';
    *token = buffer_;
    return true;
  }
  // True when a line break comes before the next token (or the end).
  bool at_line_end() {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r')) {
      ++p_;
    }
    return p_ == end_ || *p_ == '\n';
  }

 private:
  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  }
  const char* p_;
  const char* end_;
  char buffer_[128];
};

bool parse_number(const char* token, double* value) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(token, &end);
  if (end == token || *end != '\0') {
    return false;
  }
  *value = v;  // ERANGE gives +-HUGE_VAL or a denormal; finiteness is checked by the caller
  return true;
}

bool to_finite_float(double v, float* out) {
  if (!std::isfinite(v) || std::fabs(v) > static_cast<double>(std::numeric_limits<float>::max())) {
    return false;
  }
  *out = static_cast<float>(v);
  return true;
}

// ---------------------------------------------------------------------------------------------
// PLY

enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

bool ply_type_from_name(const std::string& name, PlyType* type) {
  struct Entry {
    const char* name;
    PlyType type;
  };
  static const Entry kTypes[] = {
      {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},       {"uchar", PlyType::kUint8},
      {"uint8", PlyType::kUint8},    {"short", PlyType::kInt16},     {"int16", PlyType::kInt16},
      {"ushort", PlyType::kUint16},  {"uint16", PlyType::kUint16},   {"int", PlyType::kInt32},
      {"int32", PlyType::kInt32},    {"uint", PlyType::kUint32},     {"uint32", PlyType::kUint32},
      {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32}, {"double", PlyType::kFloat64},
      {"float64", PlyType::kFloat64}};
  for (const Entry& entry : kTypes) {
    if (name == entry.name) {
      *type = entry.type;
      return true;
    }
  }
  return false;
}

std::size_t ply_type_size(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 0;
}

bool ply_type_is_integer(PlyType type) {
  return type != PlyType::kFloat32 && type != PlyType::kFloat64;
}

// Decodes a little-endian value of `type` at `p` (which holds at least its size).
double decode_le(const unsigned char* p, PlyType type) {
  std::uint64_t bits = 0;
  const std::size_t size = ply_type_size(type);
  for (std::size_t i = 0; i < size; ++i) {
    bits |= static_cast<std::uint64_t>(p[i]) << (8U * i);
  }
  switch (type) {
    case PlyType::kInt8:
      return static_cast<double>(static_cast<std::int8_t>(bits));
    case PlyType::kUint8:
      return static_cast<double>(static_cast<std::uint8_t>(bits));
    case PlyType::kInt16:
      return static_cast<double>(static_cast<std::int16_t>(bits));
    case PlyType::kUint16:
      return static_cast<double>(static_cast<std::uint16_t>(bits));
    case PlyType::kInt32:
      return static_cast<double>(static_cast<std::int32_t>(bits));
    case PlyType::kUint32:
      return static_cast<double>(static_cast<std::uint32_t>(bits));
    case PlyType::kFloat32: {
      const std::uint32_t word = static_cast<std::uint32_t>(bits);
      float f = 0.0F;
      std::memcpy(&f, &word, sizeof f);
      return static_cast<double>(f);
    }
    case PlyType::kFloat64: {
      double d = 0.0;
      std::memcpy(&d, &bits, sizeof d);
      return d;
    }
  }
  return 0.0;
}

struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyType type = PlyType::kFloat32;      // scalar type, or list item type
  PlyType count_type = PlyType::kUint8;  // list count type
  int coordinate = -1;                   // 0, 1, 2 for x, y, z of the vertex element
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { kAscii, kBinaryLittleEndian };

// Parses the header; `*body` is the offset of the first data byte.
bool parse_ply_header(const std::string& path, const std::string& bytes, PlyFormat* format,
                      std::vector<PlyElement>* elements, std::size_t* body, std::string* error) {
  std::size_t pos = 0;
  bool have_format = false;
  bool first = true;
  std::size_t line_number = 0;
  while (true) {
    if (pos >= bytes.size()) {
      return fail(path, "PLY header has no end_header line (truncated?)", error);
    }
    std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) {
      return fail(path, "PLY header has no end_header line (truncated?)", error);
    }
    std::string line = bytes.substr(pos, eol - pos);
    pos = eol + 1U;
    ++line_number;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    const std::string where = "PLY header line " + std::to_string(line_number) + ": ";
    if (first) {
      if (line != "ply") {
        return fail(path, "not a PLY file (the first line is not 'ply')", error);
      }
      first = false;
      continue;
    }
    const std::vector<std::string> words = split_words(line);
    if (words.empty()) {
      continue;
    }
    const std::string& key = words[0];
    if (key == "comment" || key == "obj_info") {
      continue;
    }
    if (key == "format") {
      if (words.size() != 3U) {
        return fail(path, where + "malformed format line", error);
      }
      if (words[1] == "ascii") {
        *format = PlyFormat::kAscii;
      } else if (words[1] == "binary_little_endian") {
        *format = PlyFormat::kBinaryLittleEndian;
      } else if (words[1] == "binary_big_endian") {
        return fail(path, "binary_big_endian PLY is not supported", error);
      } else {
        return fail(path, where + "unknown PLY format '" + words[1] + "'", error);
      }
      if (words[2] != "1.0") {
        return fail(path, where + "unsupported PLY version '" + words[2] + "'", error);
      }
      have_format = true;
    } else if (key == "element") {
      std::uint64_t count = 0;
      if (words.size() != 3U || !parse_uint64(words[2], &count)) {
        return fail(path, where + "malformed element line", error);
      }
      PlyElement element;
      element.name = words[1];
      element.count = count;
      elements->push_back(element);
    } else if (key == "property") {
      if (elements->empty()) {
        return fail(path, where + "property before any element", error);
      }
      PlyProperty property;
      if (words.size() == 5U && words[1] == "list") {
        property.is_list = true;
        if (!ply_type_from_name(words[2], &property.count_type) ||
            !ply_type_is_integer(property.count_type) ||
            !ply_type_from_name(words[3], &property.type)) {
          return fail(path, where + "bad list property types", error);
        }
        property.name = words[4];
      } else if (words.size() == 3U) {
        if (!ply_type_from_name(words[1], &property.type)) {
          return fail(path, where + "unknown property type '" + words[1] + "'", error);
        }
        property.name = words[2];
      } else {
        return fail(path, where + "malformed property line", error);
      }
      elements->back().properties.push_back(property);
    } else if (key == "end_header") {
      break;
    } else {
      return fail(path, where + "unknown header keyword '" + key + "'", error);
    }
  }
  if (!have_format) {
    return fail(path, "PLY header has no format line", error);
  }
  *body = pos;
  // The vertex element must carry scalar x, y and z.
  PlyElement* vertex = nullptr;
  for (PlyElement& element : *elements) {
    if (element.name == "vertex") {
      if (vertex != nullptr) {
        return fail(path, "PLY header declares two vertex elements", error);
      }
      vertex = &element;
    }
  }
  if (vertex == nullptr) {
    return fail(path, "PLY header declares no vertex element", error);
  }
  const char* const kAxes[3] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    int found = 0;
    for (PlyProperty& property : vertex->properties) {
      if (property.name == kAxes[axis]) {
        if (property.is_list) {
          return fail(path, std::string("vertex property ") + kAxes[axis] + " is a list", error);
        }
        property.coordinate = axis;
        ++found;
      }
    }
    if (found != 1) {
      return fail(path,
                  std::string("vertex element ") + (found == 0 ? "lacks" : "repeats") +
                      " property " + kAxes[axis],
                  error);
    }
  }
  return true;
}

std::string item_name(const PlyElement& element, std::uint64_t item) {
  return element.name + " " + std::to_string(item) + " of " + std::to_string(element.count);
}

bool read_ply_ascii(const std::string& path, const std::string& bytes, std::size_t body,
                    const std::vector<PlyElement>& elements, PointCloud* cloud,
                    std::string* error) {
  Tokenizer tokens(bytes.data() + body, bytes.data() + bytes.size());
  const char* token = nullptr;
  bool too_long = false;
  for (const PlyElement& element : elements) {
    const bool is_vertex = element.name == "vertex";
    if (element.properties.empty()) {
      continue;  // its items hold no values (the vertex element has x, y, z)
    }
    for (std::uint64_t item = 0; item < element.count; ++item) {
      float xyz[3] = {0.0F, 0.0F, 0.0F};
      for (const PlyProperty& property : element.properties) {
        std::uint64_t values = 1;
        if (property.is_list) {
          double count = 0.0;
          if (!tokens.next(&token, &too_long)) {
            return fail(path, "truncated: data ends in " + item_name(element, item), error);
          }
          if (too_long || !parse_number(token, &count) || count < 0.0 ||
              count != std::floor(count) || count > 1.0e9) {
            return fail(path, "malformed list count in " + item_name(element, item), error);
          }
          values = static_cast<std::uint64_t>(count);
        }
        for (std::uint64_t v = 0; v < values; ++v) {
          if (!tokens.next(&token, &too_long)) {
            return fail(path, "truncated: data ends in " + item_name(element, item), error);
          }
          double value = 0.0;
          if (too_long || !parse_number(token, &value)) {
            return fail(path,
                        "malformed value '" + std::string(token) + "' of property " +
                            property.name + " in " + item_name(element, item),
                        error);
          }
          if (is_vertex && property.coordinate >= 0 &&
              !to_finite_float(value, &xyz[property.coordinate])) {
            return fail(
                path, "non-finite coordinate " + property.name + " in " + item_name(element, item),
                error);
          }
        }
      }
      if (is_vertex) {
        cloud->points.emplace_back(xyz[0], xyz[1], xyz[2]);
      }
    }
  }
  if (tokens.next(&token, &too_long)) {
    return fail(path, "more data than the header declares", error);
  }
  return true;
}

bool read_ply_binary(const std::string& path, const std::string& bytes, std::size_t body,
                     const std::vector<PlyElement>& elements, PointCloud* cloud,
                     std::string* error) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t pos = body;
  const std::size_t end = bytes.size();
  for (const PlyElement& element : elements) {
    const bool is_vertex = element.name == "vertex";
    bool fixed = true;
    std::size_t item_size = 0;
    for (const PlyProperty& property : element.properties) {
      fixed = fixed && !property.is_list;
      item_size += ply_type_size(property.is_list ? property.count_type : property.type);
    }
    if (fixed && item_size > 0U && element.count > (end - pos) / item_size) {
      return fail(path,
                  "truncated: " + element.name + " needs " + std::to_string(element.count) + " x " +
                      std::to_string(item_size) + " bytes, " + std::to_string(end - pos) +
                      " remain",
                  error);
    }
    if (fixed && !is_vertex) {
      pos += static_cast<std::size_t>(element.count) * item_size;
      continue;
    }
    for (std::uint64_t item = 0; item < element.count; ++item) {
      float xyz[3] = {0.0F, 0.0F, 0.0F};
      for (const PlyProperty& property : element.properties) {
        if (property.is_list) {
          const std::size_t count_size = ply_type_size(property.count_type);
          if (end - pos < count_size) {
            return fail(path, "truncated: data ends in " + item_name(element, item), error);
          }
          const double count = decode_le(data + pos, property.count_type);
          pos += count_size;
          if (count < 0.0) {
            return fail(path, "negative list count in " + item_name(element, item), error);
          }
          const std::size_t skip = static_cast<std::size_t>(count) * ply_type_size(property.type);
          if (end - pos < skip) {
            return fail(path, "truncated: data ends in " + item_name(element, item), error);
          }
          pos += skip;
          continue;
        }
        const std::size_t size = ply_type_size(property.type);
        if (end - pos < size) {
          return fail(path, "truncated: data ends in " + item_name(element, item), error);
        }
        if (is_vertex && property.coordinate >= 0 &&
            !to_finite_float(decode_le(data + pos, property.type), &xyz[property.coordinate])) {
          return fail(path,
                      "non-finite coordinate " + property.name + " in " + item_name(element, item),
                      error);
        }
        pos += size;
      }
      if (is_vertex) {
        cloud->points.emplace_back(xyz[0], xyz[1], xyz[2]);
      }
    }
  }
  if (pos != end) {
    return fail(
        path,
        "more data than the header declares (" + std::to_string(end - pos) + " bytes left over)",
        error);
  }
  return true;
}

// ---------------------------------------------------------------------------------------------
// PCD

bool read_pcd_text(const std::string& path, const std::string& bytes, PointCloud* cloud,
                   std::string* error) {
  std::vector<std::string> fields;
  std::vector<std::string> sizes;
  std::vector<std::string> types;
  std::vector<std::string> counts;
  std::uint64_t width = 0;
  std::uint64_t height = 0;
  std::uint64_t points = 0;
  bool have_version = false;
  bool have_width = false;
  bool have_height = false;
  bool have_points = false;
  std::size_t pos = 0;
  std::size_t line_number = 0;
  bool have_data = false;
  while (pos < bytes.size()) {
    std::size_t eol = bytes.find('\n', pos);
    const bool last = eol == std::string::npos;
    std::string line = bytes.substr(pos, last ? std::string::npos : eol - pos);
    pos = last ? bytes.size() : eol + 1U;
    ++line_number;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    const std::vector<std::string> words = split_words(line);
    if (words.empty() || words[0][0] == '#') {
      continue;
    }
    const std::string where = "PCD header line " + std::to_string(line_number) + ": ";
    const std::string& key = words[0];
    const std::vector<std::string> rest(words.begin() + 1, words.end());
    if (key == "VERSION") {
      // 0.5 and 0.6 headers read like 0.7 ones (VIEWPOINT and COUNT are optional there).
      const bool known =
          rest.size() == 1U && (rest[0] == "0.7" || rest[0] == ".7" || rest[0] == "0.6" ||
                                rest[0] == ".6" || rest[0] == "0.5" || rest[0] == ".5");
      if (!known) {
        return fail(path, where + "unsupported PCD version (0.5 to 0.7 are read)", error);
      }
      have_version = true;
    } else if (key == "FIELDS") {
      fields = rest;
    } else if (key == "SIZE") {
      sizes = rest;
    } else if (key == "TYPE") {
      types = rest;
    } else if (key == "COUNT") {
      counts = rest;
    } else if (key == "WIDTH") {
      have_width = rest.size() == 1U && parse_uint64(rest[0], &width);
      if (!have_width) {
        return fail(path, where + "malformed WIDTH", error);
      }
    } else if (key == "HEIGHT") {
      have_height = rest.size() == 1U && parse_uint64(rest[0], &height);
      if (!have_height) {
        return fail(path, where + "malformed HEIGHT", error);
      }
    } else if (key == "VIEWPOINT") {
      if (rest.size() != 7U) {
        return fail(path, where + "malformed VIEWPOINT", error);
      }
    } else if (key == "POINTS") {
      have_points = rest.size() == 1U && parse_uint64(rest[0], &points);
      if (!have_points) {
        return fail(path, where + "malformed POINTS", error);
      }
    } else if (key == "DATA") {
      if (rest.size() != 1U) {
        return fail(path, where + "malformed DATA", error);
      }
      if (rest[0] != "ascii") {
        return fail(path, "unsupported PCD DATA '" + rest[0] + "' (only ascii)", error);
      }
      have_data = true;
      break;
    } else {
      return fail(path, where + "unknown header keyword '" + key + "'", error);
    }
  }
  if (!have_data) {
    return fail(path, "PCD header has no DATA line (truncated or not a PCD file)", error);
  }
  if (!have_version || fields.empty() || !have_width || !have_height) {
    return fail(path, "PCD header lacks VERSION, FIELDS, WIDTH or HEIGHT", error);
  }
  if (sizes.size() != fields.size() || types.size() != fields.size() ||
      (!counts.empty() && counts.size() != fields.size())) {
    return fail(path, "PCD header: FIELDS, SIZE, TYPE and COUNT differ in length", error);
  }
  if (height != 0U && width > std::numeric_limits<std::uint64_t>::max() / height) {
    return fail(path, "PCD header: WIDTH x HEIGHT overflows", error);
  }
  if (!have_points) {
    points = width * height;
  }
  if (points != width * height) {
    return fail(path, "PCD header: POINTS is not WIDTH x HEIGHT", error);
  }
  // Value columns of each field; where x, y, z sit among the columns of one point.
  std::size_t columns = 0;
  long coordinate_column[3] = {-1, -1, -1};
  const char* const kAxes[3] = {"x", "y", "z"};
  for (std::size_t f = 0; f < fields.size(); ++f) {
    std::uint64_t count = 1;
    if (!counts.empty() && (!parse_uint64(counts[f], &count) || count == 0U || count > 100000U)) {
      return fail(path, "PCD header: bad COUNT of field " + fields[f], error);
    }
    std::uint64_t size = 0;
    const std::string& type = types[f];
    if (!parse_uint64(sizes[f], &size) || !(type == "F" || type == "I" || type == "U") ||
        (type == "F" && size != 4U && size != 8U) ||
        (type != "F" && size != 1U && size != 2U && size != 4U && size != 8U)) {
      return fail(path, "PCD header: bad SIZE/TYPE of field " + fields[f], error);
    }
    for (int axis = 0; axis < 3; ++axis) {
      if (fields[f] == kAxes[axis]) {
        if (coordinate_column[axis] >= 0 || count != 1U) {
          return fail(path, std::string("PCD field ") + kAxes[axis] + " repeated or not scalar",
                      error);
        }
        coordinate_column[axis] = static_cast<long>(columns);
      }
    }
    columns += static_cast<std::size_t>(count);
  }
  for (int axis = 0; axis < 3; ++axis) {
    if (coordinate_column[axis] < 0) {
      return fail(path, std::string("PCD FIELDS lack ") + kAxes[axis], error);
    }
  }
  cloud->points.reserve(static_cast<std::size_t>(
      points < (bytes.size() - pos) / 2U + 1U ? points : (bytes.size() - pos) / 2U + 1U));
  Tokenizer tokens(bytes.data() + pos, bytes.data() + bytes.size());
  const char* token = nullptr;
  bool too_long = false;
  for (std::uint64_t point = 0; point < points; ++point) {
    const std::string which = "point " + std::to_string(point) + " of " + std::to_string(points);
    float xyz[3] = {0.0F, 0.0F, 0.0F};
    for (std::size_t column = 0; column < columns; ++column) {
      if (column > 0U && tokens.at_line_end()) {
        return fail(
            path,
            which + ": " + std::to_string(column) + " values, expected " + std::to_string(columns),
            error);
      }
      if (!tokens.next(&token, &too_long)) {
        return fail(path, "truncated: data ends in " + which, error);
      }
      double value = 0.0;
      if (too_long || !parse_number(token, &value)) {
        return fail(path, which + ": malformed value '" + std::string(token) + "'", error);
      }
      for (int axis = 0; axis < 3; ++axis) {
        if (static_cast<long>(column) == coordinate_column[axis] &&
            !to_finite_float(value, &xyz[axis])) {
          return fail(path, which + ": non-finite coordinate " + kAxes[axis], error);
        }
      }
    }
    if (!tokens.at_line_end()) {
      return fail(path, which + ": more than " + std::to_string(columns) + " values", error);
    }
    cloud->points.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  if (tokens.next(&token, &too_long)) {
    return fail(path, "more points than the header's POINTS", error);
  }
  return true;
}

std::string lower_extension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
    return "";
  }
  std::string ext = path.substr(dot + 1U);
  for (char& c : ext) {
    if (c >= 'A' && c <= 'Z') {
      c = static_cast<char>(c - 'A' + 'a');
    }
  }
  return ext;
}

void append_le32(std::string* out, std::uint32_t word) {
  for (unsigned i = 0; i < 4U; ++i) {
    out->push_back(static_cast<char>((word >> (8U * i)) & 0xFFU));
  }
}

}  // namespace

bool read_ply(const std::string& path, PointCloud* cloud, std::string* error) {
  cloud->points.clear();
  std::string bytes;
  if (!read_file(path, &bytes, error)) {
    return false;
  }
  return parse_ply(bytes, path, cloud, error);
}

bool parse_ply(const std::string& bytes, const std::string& path, PointCloud* cloud,
               std::string* error) {
  cloud->points.clear();
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  std::size_t body = 0;
  if (!parse_ply_header(path, bytes, &format, &elements, &body, error)) {
    return false;
  }
  for (const PlyElement& element : elements) {
    if (element.name == "vertex") {
      // Never reserve more than the bytes could hold (a bogus count must not exhaust memory).
      const std::uint64_t cap = (bytes.size() - body) / 2U + 1U;
      cloud->points.reserve(static_cast<std::size_t>(element.count < cap ? element.count : cap));
    }
  }
  const bool ok = format == PlyFormat::kAscii
                      ? read_ply_ascii(path, bytes, body, elements, cloud, error)
                      : read_ply_binary(path, bytes, body, elements, cloud, error);
  if (!ok) {
    cloud->points.clear();
  }
  return ok;
}

bool read_pcd(const std::string& path, PointCloud* cloud, std::string* error) {
  cloud->points.clear();
  std::string bytes;
  if (!read_file(path, &bytes, error)) {
    return false;
  }
  return parse_pcd(bytes, path, cloud, error);
}

bool parse_pcd(const std::string& bytes, const std::string& path, PointCloud* cloud,
               std::string* error) {
  cloud->points.clear();
  const bool ok = read_pcd_text(path, bytes, cloud, error);
  if (!ok) {
    cloud->points.clear();
  }
  return ok;
}

bool read_point_cloud(const std::string& path, PointCloud* cloud, std::string* error) {
  const std::string ext = lower_extension(path);
  if (ext == "ply") {
    return read_ply(path, cloud, error);
  }
  if (ext == "pcd") {
    return read_pcd(path, cloud, error);
  }
  cloud->points.clear();
  return fail(path, "unknown point-cloud format (expected a .ply or .pcd file)", error);
}

std::string ply_bytes(const Eigen::Vector3f* points, std::size_t count,
                      const std::string& comment) {
  std::string bytes = "ply\nformat binary_little_endian 1.0\ncomment " + comment +
                      "\nelement vertex " + std::to_string(count) +
                      "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  bytes.reserve(bytes.size() + 12U * count);
  for (std::size_t i = 0; i < count; ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      std::uint32_t word = 0;
      const float value = points[i][axis];
      std::memcpy(&word, &value, sizeof word);
      append_le32(&bytes, word);
    }
  }
  return bytes;
}

bool write_ply(const std::string& path, const Eigen::Vector3f* points, std::size_t count,
               std::string* error) {
  if (count > 0U && points == nullptr) {
    return fail(path, "no points given", error);
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (!points[i].allFinite()) {
      return fail(path, "point " + std::to_string(i) + " is not finite", error);
    }
  }
  return write_file_atomically(path, ply_bytes(points, count, "written by rovernav"), error);
}

PointCloud subsample_evenly(const PointCloud& cloud, std::size_t max_points) {
  const std::size_t n = cloud.size();
  if (n <= max_points) {
    return cloud;
  }
  PointCloud out;
  out.points.reserve(max_points);
  for (std::size_t i = 0; i < max_points; ++i) {
    // Point floor(i n / max): evenly spread, first point kept, no index repeated.
    const std::size_t index = static_cast<std::size_t>((static_cast<unsigned long long>(i) * n) /
                                                       static_cast<unsigned long long>(max_points));
    out.points.push_back(cloud.points[index]);
  }
  return out;
}

bool read_stanford_pose(const std::string& conf, const std::string& scan, Eigen::Isometry3d* pose,
                        std::string* error) {
  std::ifstream in(conf);
  if (!in) {
    *error = conf + ": cannot open: " + std::strerror(errno);
    return false;
  }
  std::string word;
  while (in >> word) {
    if (word != "bmesh") {
      continue;
    }
    std::string name;
    double t[3];
    double q[4];
    if (!(in >> name >> t[0] >> t[1] >> t[2] >> q[0] >> q[1] >> q[2] >> q[3])) {
      *error = conf + ": malformed bmesh line";
      return false;
    }
    if (name == scan) {
      *pose = Eigen::Isometry3d::Identity();
      pose->linear() =
          Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix().transpose();
      pose->translation() = Eigen::Vector3d(t[0], t[1], t[2]);
      return true;
    }
  }
  *error = conf + ": no bmesh line for " + scan;
  return false;
}

Eigen::Isometry3d half_of(const Eigen::Isometry3d& truth) {
  const Eigen::AngleAxisd rotation(truth.linear());
  Eigen::Isometry3d half = Eigen::Isometry3d::Identity();
  half.linear() = Eigen::AngleAxisd(0.5 * rotation.angle(), rotation.axis()).toRotationMatrix();
  half.translation() = 0.5 * truth.translation();
  return half;
}

}  // namespace rovernav::tools
