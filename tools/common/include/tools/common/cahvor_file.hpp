#pragma once
// CAHVOR model files for the host tools, wrapping fsw/camera's parser and writer. Header-only so
// that tools_common itself does not depend on a flight component: a user links fsw_camera.
#include <string>

#include "fsw/camera/cahvor.hpp"
#include "fsw/config/camera_config.hpp"
#include "tools/common/file_io.hpp"

namespace rovernav::tools {

//! Reads a CAHVOR (or CAHV) model file; on failure *error = "<path>[:<line>]: <problem>".
inline bool read_cahvor_file(const std::string& path, camera::Cahvor* model, std::string* error) {
  constexpr std::size_t kMaxModelFileBytes = std::size_t{1} << 20;
  std::string text;
  if (!read_file(path, &text, error, kMaxModelFileBytes)) {
    return false;
  }
  std::uint32_t line = 0;
  const camera::ParseStatus status = camera::parse_cahvor(text.data(), text.size(), model, &line);
  if (status == camera::ParseStatus::kOk) {
    return true;
  }
  const char* detail = "";
  switch (status) {
    case camera::ParseStatus::kNotCahvor:
      detail = " (need a `Model = CAHVOR` or `Model = CAHV` line)";
      break;
    case camera::ParseStatus::kMissingField:
      detail = " (need Dimensions, C, A, H, V, and O, R for CAHVOR)";
      break;
    case camera::ParseStatus::kBadNumber:
      detail = " (need three finite decimal numbers)";
      break;
    case camera::ParseStatus::kBadDimensions:
      detail = " (need `Dimensions = W H`, integers 1..65535)";
      break;
    case camera::ParseStatus::kInconsistent:
      detail = " (A and O unit, H, V, A independent, O towards A, each field once)";
      break;
    case camera::ParseStatus::kOk:
      break;
  }
  *error = path + (line != 0 ? ":" + std::to_string(line) : std::string()) + ": " +
           camera::parse_status_name(status) + detail;
  return false;
}

//! Writes a model in JPL's text format atomically; on failure *error names the file.
inline bool write_cahvor_file(const std::string& path, const camera::Cahvor& model,
                              std::string* error) {
  char text[config::kCahvorTextCapacity];
  const std::size_t length = camera::write_cahvor(model, text, sizeof(text));
  if (length == 0) {
    *error = path + ": the model does not fit the text buffer (non-finite value?)";
    return false;
  }
  return write_file_atomically(path, std::string(text, length), error);
}

}  // namespace rovernav::tools
