#include "tools/bench/rig_files.hpp"

#include "tools/common/cahvor_file.hpp"

namespace rovernav::bench {

bool write_cahvor_files(const sim::StereoRig& rig, const std::string& left_path,
                        const std::string& right_path, std::string* error) {
  return tools::write_cahvor_file(left_path, rig.left_model(), error) &&
         tools::write_cahvor_file(right_path, rig.right_model(), error);
}

}  // namespace rovernav::bench
