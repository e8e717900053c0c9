#include "replay/replay.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "fsw/config/config.hpp"
#include "fsw/config/estimation_config.hpp"
#include "fsw/estimation/estimator.hpp"
#include "replay/steps_csv.hpp"
#include "tools/common/csv.hpp"

namespace rovernav::replay {

namespace {

constexpr const char* kProgram = "rovernav-replay";
constexpr const char* kInputHeader = kStepsHeader;
constexpr const char* kOutputHeader =
    "step,x_m,y_m,theta_rad,p_xx,p_yy,p_tt,dr_x_m,dr_y_m,dr_theta_rad,vision";

void print_help(std::ostream& out) {
  out << "usage: " << kProgram
      << " --input steps.csv [--wheel-radius M] [--half-base M] [--q QX,QY,QT]\n"
         "       [--r RX,RY,RT | --gains GX,GY,GT] [--start X,Y,THETA] [--p0 PX,PY,PT]\n"
         "       [--no-gate] --out states.csv\n"
         "\n"
         "Runs the rover's Kalman filter (fsw/estimation, paper section 3) over recorded motion\n"
         "steps: each row's wheel rotations are integrated (eqs. (8)-(13)), then its vision "
         "motion,\n"
         "if any, is fused (eqs. (14)-(17)) unless the Mahalanobis gate rejects it. Dead "
         "reckoning\n"
         "alone is carried beside the filter. Use it to tune Q and the gains on telemetry.\n"
         "\n"
         "Input (--input), CSV with the header\n"
         "  "
      << kInputHeader
      << "\n"
         "  one row per motion step (blank lines are skipped); step is an integer, increasing\n"
         "  from row to row; dphi_*_rad: mean wheel rotation of that side since the previous row\n"
         "  (rad, forward positive, at most "
      << config::kEstimationMaxWheelRotationPerCallRad
      << " in one row);\n"
         "  vision_*: the rover's motion measured by range-map registration, in the rover frame\n"
         "  (x forward, y left, theta CCW) at the previous vision row (or the start),\n"
         "  all three empty when the step has no vision update. After a rejected vision row the\n"
         "  filter takes that row's pose as the new vision reference (the sequencer starts a new\n"
         "  reference map), so the next vision row still measures from the previous vision row.\n"
         "\n"
         "Output (--out), CSV with the header\n"
         "  "
      << kOutputHeader
      << "\n"
         "  the filtered pose (m, m, rad, world frame) and the diagonal of its covariance\n"
         "  (m^2, m^2, rad^2) after the step, the dead-reckoned pose, and what became of the\n"
         "  step's vision motion: used, rejected or none. The file is written only when the\n"
         "  whole input is valid (through a temporary file renamed into place).\n"
         "\n"
         "Options\n"
         "  --input FILE        the motion steps (required)\n"
         "  --out FILE          the filtered states (required)\n"
         "  --wheel-radius M    wheel radius R, > 0 (default "
      << config::kWheelRadiusM
      << ")\n"
         "  --half-base M       half the wheel base B, > 0 (default "
      << config::kHalfWheelBaseM
      << ")\n"
         "  --q QX,QY,QT        process noise per rad of wheel rotation psi, >= 0\n"
         "                      (m^2/rad, m^2/rad, rad^2/rad; default "
      << config::kEstimationDefaultQxxPerPsi << "," << config::kEstimationDefaultQyyPerPsi << ","
      << config::kEstimationDefaultQttPerPsi
      << ")\n"
         "  --r RX,RY,RT        vision motion variance, > 0 (m^2, m^2, rad^2; rover frame)\n"
         "  --gains GX,GY,GT    gains G = sqrt(R/Q) per axis, > 0, so R = G^2 Q (default "
      << config::kEstimationDefaultGainX << "," << config::kEstimationDefaultGainY << ","
      << config::kEstimationDefaultGainTheta
      << ");\n"
         "                      a larger G trusts the wheels more. --r and --gains exclude\n"
         "                      each other\n"
         "  --start X,Y,THETA   initial pose (m, m, rad; default 0,0,0)\n"
         "  --p0 PX,PY,PT       initial covariance diagonal, >= 0 (m^2, m^2, rad^2; default "
         "0,0,0)\n"
         "  --no-gate           fuse every vision motion (default: reject Mahalanobis distance\n"
         "                      squared above "
      << config::kEstimationDefaultGateChi2
      << ", chi-square 3 dof, p = 0.001)\n"
         "  -h, --help          this text\n"
         "\n"
         "Exit status: 0 written; 1 bad input file (the message names file and line); 2 bad\n"
         "command line; 3 the output could not be written.\n";
}

using tools::trim;

// A finite number written out in full (no trailing characters), or nothing.
std::optional<double> parse_number(const std::string& text) {
  double v = 0.0;
  if (!tools::parse_number(trim(text), &v)) {
    return std::nullopt;
  }
  return v;
}

std::optional<estimation::Vector3> parse_triple(const std::string& text) {
  const std::vector<std::string> parts = tools::split_fields(text);
  if (parts.size() != 3) {
    return std::nullopt;
  }
  estimation::Vector3 v;
  for (int i = 0; i < 3; ++i) {
    const std::optional<double> x = parse_number(parts[static_cast<std::size_t>(i)]);
    if (!x) {
      return std::nullopt;
    }
    v(i) = *x;
  }
  return v;
}

struct Options {
  std::string input;
  std::string out;
  estimation::FilterConfig filter;
  bool r_given = false;
  bool gains_given = false;
};

// Parses the command line into options; false (with a message) on a usage error.
bool parse_options(int argc, const char* const* argv, Options* o, bool* help, std::ostream& err) {
  *help = false;
  o->filter = estimation::default_filter_config();
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      *help = true;
      return true;
    }
    if (arg == "--no-gate") {
      o->filter.gate_enabled = false;
      continue;
    }
    const bool takes_value = arg == "--input" || arg == "--out" || arg == "--wheel-radius" ||
                             arg == "--half-base" || arg == "--q" || arg == "--r" ||
                             arg == "--gains" || arg == "--start" || arg == "--p0";
    if (!takes_value) {
      err << kProgram << ": unknown option '" << arg << "' (see --help)\n";
      return false;
    }
    if (i + 1 >= argc) {
      err << kProgram << ": " << arg << " needs a value (see --help)\n";
      return false;
    }
    const std::string value = argv[++i];
    if (arg == "--input") {
      o->input = value;
    } else if (arg == "--out") {
      o->out = value;
    } else if (arg == "--wheel-radius" || arg == "--half-base") {
      const std::optional<double> v = parse_number(value);
      if (!v || *v <= 0.0) {
        err << kProgram << ": " << arg << " must be a positive number of metres, got '" << value
            << "'\n";
        return false;
      }
      (arg == "--wheel-radius" ? o->filter.wheel_radius_m : o->filter.half_base_m) = *v;
    } else {
      const std::optional<estimation::Vector3> v = parse_triple(value);
      if (!v) {
        err << kProgram << ": " << arg << " needs three numbers separated by commas, got '" << value
            << "'\n";
        return false;
      }
      if (arg == "--start") {
        o->filter.initial_pose = geometry::Pose2{(*v)(0), (*v)(1), (*v)(2)};
        continue;
      }
      const bool positive = arg == "--r" || arg == "--gains";
      if (positive ? !((*v)(0) > 0.0 && (*v)(1) > 0.0 && (*v)(2) > 0.0)
                   : !((*v)(0) >= 0.0 && (*v)(1) >= 0.0 && (*v)(2) >= 0.0)) {
        err << kProgram << ": " << arg << " values must be " << (positive ? "> 0" : ">= 0")
            << " (a variance cannot be negative), got '" << value << "'\n";
        return false;
      }
      if (arg == "--q") {
        o->filter.q_per_psi = *v;
      } else if (arg == "--p0") {
        o->filter.p0_diag = *v;
      } else if (arg == "--r") {
        o->filter.r_spec = estimation::MeasurementNoiseSpec::kVariances;
        o->filter.r_diag = *v;
        o->r_given = true;
      } else {
        o->filter.r_spec = estimation::MeasurementNoiseSpec::kGains;
        o->filter.gains = *v;
        o->gains_given = true;
      }
    }
  }
  if (o->r_given && o->gains_given) {
    err << kProgram << ": give either --r or --gains, not both\n";
    return false;
  }
  if (o->input.empty() || o->out.empty()) {
    err << kProgram << ": --input and --out are required (see --help)\n";
    return false;
  }
  const estimation::ConfigStatus status = estimation::check_config(o->filter);
  if (status != estimation::ConfigStatus::kOk) {
    err << kProgram << ": filter configuration refused: " << estimation::config_status_name(status)
        << (status == estimation::ConfigStatus::kBadMeasurementNoise &&
                    o->filter.r_spec == estimation::MeasurementNoiseSpec::kGains
                ? " (R = G^2 Q from the gains needs every Q entry > 0; or give --r)"
                : "")
        << "\n";
    return false;
  }
  return true;
}

std::string format_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.10g", v == 0.0 ? 0.0 : v);  // no "-0"
  return buf;
}

// Writes the text to path through a temporary file in the same folder, renamed into place.
bool write_atomically(const std::string& path, const std::string& text, std::ostream& err) {
  const std::string tmp = path + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      err << kProgram << ": " << path << ": cannot create the temporary file " << tmp << "\n";
      return false;
    }
    out << text;
    out.flush();
    if (!out) {
      err << kProgram << ": " << path << ": write failed\n";
      out.close();
      std::remove(tmp.c_str());
      return false;
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    err << kProgram << ": " << path << ": cannot rename " << tmp << " into place\n";
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

}  // namespace

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  Options options;
  bool help = false;
  if (!parse_options(argc, argv, &options, &help, err)) {
    return kExitUsage;
  }
  if (help) {
    print_help(out);
    return kExitOk;
  }
  std::vector<Step> steps;
  if (!read_steps_file(options.input, &steps, err)) {
    return kExitBadInput;
  }

  estimation::Estimator filter;
  if (!filter.configure(options.filter)) {
    err << kProgram << ": filter configuration refused\n";  // check_config passed: not expected
    return kExitUsage;
  }
  std::ostringstream text;
  text << kOutputHeader << "\n";
  for (const Step& s : steps) {
    filter.propagate(s.dphi_left_rad, s.dphi_right_rad);
    const char* vision = "none";
    if (s.has_vision) {
      const estimation::VisionOutcome outcome = filter.update_vision(s.vision);
      if (outcome.status == estimation::VisionStatus::kUsed) {
        vision = "used";
      } else if (outcome.status == estimation::VisionStatus::kRejected) {
        vision = "rejected";
        filter.set_vision_reference();  // the sequencer takes this step's map as the reference
      } else {
        err << kProgram << ": " << options.input << ": step " << s.step
            << ": the vision motion could not be fused (numerically unusable)\n";
        return kExitBadInput;
      }
    }
    const geometry::Pose2 x = filter.state();
    const estimation::Matrix3& p = filter.covariance();
    const geometry::Pose2 dr = filter.dead_reckoning();
    text << s.step << ',' << format_number(x.x_m) << ',' << format_number(x.y_m) << ','
         << format_number(x.theta_rad) << ',' << format_number(p(0, 0)) << ','
         << format_number(p(1, 1)) << ',' << format_number(p(2, 2)) << ',' << format_number(dr.x_m)
         << ',' << format_number(dr.y_m) << ',' << format_number(dr.theta_rad) << ',' << vision
         << "\n";
  }
  if (!write_atomically(options.out, text.str(), err)) {
    return kExitOutputFailed;
  }
  const estimation::Counters& c = filter.counters();
  const geometry::Pose2 x = filter.state();
  const geometry::Pose2 dr = filter.dead_reckoning();
  out << kProgram << ": " << steps.size() << " steps, vision used " << c.vision_used
      << ", rejected " << c.vision_rejected << "; final filtered " << format_number(x.x_m) << ' '
      << format_number(x.y_m) << ' ' << format_number(x.theta_rad) << ", dead reckoning "
      << format_number(dr.x_m) << ' ' << format_number(dr.y_m) << ' ' << format_number(dr.theta_rad)
      << " -> " << options.out << "\n";
  return kExitOk;
}

}  // namespace rovernav::replay
