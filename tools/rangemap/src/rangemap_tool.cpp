#include "rangemap_tool/rangemap_tool.hpp"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "fsw/camera/cahvor.hpp"
#include "fsw/config/config.hpp"
#include "fsw/config/rangemap_config.hpp"
#include "fsw/rangemap/camera_rig.hpp"
#include "fsw/rangemap/generator.hpp"
#include "fsw/stereo/epipolar.hpp"
#include "tools/common/cahvor_file.hpp"
#include "tools/common/file_io.hpp"

namespace rovernav::rangemap_tool {

namespace {

constexpr const char* kProgram = "rovernav-rangemap";

// The tool's static pipeline and map (images up to 1024 x 1024, no heap in the pipeline).
rangemap::ToolRangeMapGenerator g_generator;
rangemap::ToolRangeMap g_map;

void print_help(std::ostream& out) {
  const rangemap::GeneratorConfig d = rangemap::default_generator_config(256, 243);
  out << "usage: " << kProgram
      << " --left L.pgm --right R.pgm\n"
         "       (--cam-left L.cahvor --cam-right R.cahvor [--range MIN_M,MAX_M]\n"
         "        | --rectified --disparity MIN,MAX)\n"
         "       [--level 16|8|4|2|1] [--threshold 0.8] [--danger M] [--ground X0,Y0,X1,Y1]\n"
         "       [--roi X0,Y0,X1,Y1] [--band ROWS,COLS] [--no-lr-check] [--no-uniqueness]\n"
         "       [--uniqueness R] [--lr-tolerance PX] [--min-stddev G] [--no-half-window]\n"
         "       [--half-window S] [--no-subpixel-cancel]\n"
         "       [--out-ply map.ply] [--out-matches matches.csv] [--out-overlay overlay.pgm]\n"
         "\n"
         "Makes a range map of a stereo pair with the flight pipeline (fsw/rangemap, paper\n"
         "section 2.1): Haar wavelet texture signatures of the left image, interest points where\n"
         "the texture leaves the ground's band, at stepsize 16 over the region of interest; 7x7\n"
         "normalised cross-correlation along the epipolar curve, accepted above the threshold,\n"
         "with a uniqueness test, a half-window test and a left-right check; subpixel\n"
         "refinement (eq. (5)) with its pull toward whole pixels cancelled;\n"
         "triangulation; then adaptive refinement: around each point nearer than the danger\n"
         "distance the area stepsize^2 is searched again at stepsize/2, down to the level asked.\n"
         "Pixels: x = column, y = row, integers at pixel centres, (0, 0) the top-left pixel.\n"
         "\n"
         "Inputs\n"
         "  --left FILE, --right FILE   the pair, binary 8-bit PGM (P5), same size, at most "
      << config::kToolImageMaxWidthPx << "x" << config::kToolImageMaxHeightPx
      << "\n"
         "  --cam-left FILE, --cam-right FILE\n"
         "                      CAHVOR models (JPL text) of the pair, in the rover frame (m);\n"
         "                      their Dimensions must be the images' size. The epipolar curve\n"
         "                      is the pixel's ray projected through the other model's lens;\n"
         "                      points are triangulated\n"
         "  --range MIN_M,MAX_M search between these distances from the left camera, 0 < MIN <\n"
         "                      MAX (default "
      << config::kMinRangeM << "," << config::kMaxRangeM
      << ", the rover's); points outside are dropped\n"
         "  --rectified         the pair is rectified, epipolar lines are rows; no calibration:\n"
         "                      nothing is triangulated (no --out-ply), every interesting point\n"
         "                      is refined\n"
         "  --disparity MIN,MAX with --rectified: xl - xr searched, MIN <= MAX, |MIN|, |MAX| "
         "below\n"
         "                      the image width (pixels)\n"
         "\n"
         "Options\n"
         "  --level N           the final stepsize: 16, 8, 4, 2 or 1 (default "
      << static_cast<int>(d.final_step_px)
      << ")\n"
         "  --threshold S       accept a match when its correlation S exceeds this, 0 < S < 1\n"
         "                      (default "
      << d.match.threshold
      << ")\n"
         "  --danger M          refine points nearer than this to the left camera (m, default "
      << d.danger_distance_m
      << ");\n"
         "                      ignored with --rectified\n"
         "  --ground X0,Y0,X1,Y1  the region assumed to be ground (pixels, X1 and Y1 excluded),\n"
         "                      tiled by 16x16 windows; default the middle third of the bottom\n"
         "                      32 rows\n"
         "  --roi X0,Y0,X1,Y1   where interest points are searched (default the whole image; 8 px\n"
         "                      borders are always left out)\n"
         "  --band ROWS,COLS    search this many rows and columns either side of the epipolar\n"
         "                      curve (default "
      << config::kEpipolarRowBandPx << "," << config::kEpipolarColBandPx
      << " with camera models, 0,0 with --rectified)\n"
         "  --no-lr-check       skip the left-right consistency check\n"
         "  --no-uniqueness     skip the uniqueness test\n"
         "  --uniqueness R      reject when a distinct second peak scores R times the best or\n"
         "                      more, 0 < R <= 1 (default "
      << d.match.uniqueness_ratio
      << ")\n"
         "  --lr-tolerance PX   the back match must land within PX pixels of the start (default "
      << d.match.left_right_tolerance_px
      << ")\n"
         "  --min-stddev G      windows whose intensity spread is below G grey levels are not\n"
         "                      correlated (default "
      << d.match.min_stddev_grey
      << ")\n"
         "  --no-half-window    skip the half-window test: each textured half (left, right, top,\n"
         "                      bottom 7x4) of the matched window must correlate too, which\n"
         "                      rejects windows that straddle a depth edge\n"
         "  --half-window S     the score each half must reach (default "
      << d.match.half_window_threshold
      << ")\n"
         "  --no-subpixel-cancel  eq. (5) alone: do not fit again to scores half a pixel off\n"
         "                      and average (Shimizu and Okutomi's error cancelling)\n"
         "  -h, --help          this text\n"
         "\n"
         "Outputs (each written whole through a temporary file, or not at all)\n"
         "  --out-ply FILE      the points, binary little-endian PLY, float x y z in metres\n"
         "  --out-matches FILE  CSV with the header xl_px,yl_px,xr_px,yr_px,score,level: one row\n"
         "                      per accepted match, the right pixel to subpixel precision, the\n"
         "                      score S, the stepsize of the level that found it\n"
         "  --out-overlay FILE  the left image (PGM) with a white cross on every accepted point,\n"
         "                      bigger for coarser levels\n"
         "The summary (candidates, accepted, rejected by reason, time) goes to standard output.\n"
         "\n"
         "Exit status: 0 done; 1 bad input (the message names the file and the problem); 2 bad\n"
         "command line; 3 an output could not be written (none is left behind).\n";
}

std::optional<double> parse_number(const std::string& text) {
  if (text.empty()) {
    return std::nullopt;
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
    return std::nullopt;
  }
  return v;
}

std::optional<std::vector<double>> parse_list(const std::string& text, std::size_t count) {
  std::vector<double> values;
  std::string cell;
  std::istringstream in(text);
  while (std::getline(in, cell, ',')) {
    const std::optional<double> v = parse_number(cell);
    if (!v) {
      return std::nullopt;
    }
    values.push_back(*v);
  }
  if (values.size() != count || (!text.empty() && text.back() == ',')) {
    return std::nullopt;
  }
  return values;
}

bool all_integers(const std::vector<double>& v) {
  for (double x : v) {
    if (x != std::floor(x) || x < 0.0 || x > 65535.0) {
      return false;
    }
  }
  return true;
}

struct Options {
  std::string left;
  std::string right;
  std::string cam_left;
  std::string cam_right;
  std::string out_ply;
  std::string out_matches;
  std::string out_overlay;
  bool rectified = false;
  std::optional<std::vector<double>> range;
  std::optional<std::vector<double>> disparity;
  std::optional<std::vector<double>> ground;
  std::optional<std::vector<double>> roi;
  std::optional<std::vector<double>> band;
  std::optional<double> danger;
  std::optional<double> uniqueness_ratio;
  std::optional<double> lr_tolerance;
  std::optional<double> min_stddev;
  std::optional<double> half_window;
  bool half_window_test = true;
  bool subpixel_cancel = true;
  double threshold = config::kCorrelationThreshold;
  int level = config::kFinalStepPx;
  bool left_right_check = true;
  bool uniqueness = true;
  bool help = false;
};

// Parses the command line; false with *message set on a usage error.
bool parse_options(int argc, const char* const* argv, Options* o, std::string* message) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&](std::string* v) -> bool {
      if (i + 1 >= argc) {
        *message = arg + " needs a value";
        return false;
      }
      *v = argv[++i];
      return true;
    };
    const auto list = [&](std::size_t n, const char* what,
                          std::optional<std::vector<double>>* out) -> bool {
      std::string v;
      if (!value(&v)) {
        return false;
      }
      *out = parse_list(v, n);
      if (!*out) {
        *message = arg + ": expected " + what + ", got '" + v + "'";
        return false;
      }
      return true;
    };
    std::string v;
    if (arg == "-h" || arg == "--help") {
      o->help = true;
    } else if (arg == "--left") {
      if (!value(&o->left))
        return false;
    } else if (arg == "--right") {
      if (!value(&o->right))
        return false;
    } else if (arg == "--cam-left") {
      if (!value(&o->cam_left))
        return false;
    } else if (arg == "--cam-right") {
      if (!value(&o->cam_right))
        return false;
    } else if (arg == "--out-ply") {
      if (!value(&o->out_ply))
        return false;
    } else if (arg == "--out-matches") {
      if (!value(&o->out_matches))
        return false;
    } else if (arg == "--out-overlay") {
      if (!value(&o->out_overlay))
        return false;
    } else if (arg == "--rectified") {
      o->rectified = true;
    } else if (arg == "--no-lr-check") {
      o->left_right_check = false;
    } else if (arg == "--no-uniqueness") {
      o->uniqueness = false;
    } else if (arg == "--no-half-window") {
      o->half_window_test = false;
    } else if (arg == "--no-subpixel-cancel") {
      o->subpixel_cancel = false;
    } else if (arg == "--range") {
      if (!list(2, "MIN_M,MAX_M", &o->range))
        return false;
    } else if (arg == "--disparity") {
      if (!list(2, "MIN,MAX", &o->disparity))
        return false;
    } else if (arg == "--ground") {
      if (!list(4, "X0,Y0,X1,Y1 (pixels)", &o->ground))
        return false;
    } else if (arg == "--roi") {
      if (!list(4, "X0,Y0,X1,Y1 (pixels)", &o->roi))
        return false;
    } else if (arg == "--band") {
      if (!list(2, "ROWS,COLS", &o->band))
        return false;
    } else if (arg == "--danger" || arg == "--threshold" || arg == "--level" ||
               arg == "--uniqueness" || arg == "--lr-tolerance" || arg == "--min-stddev" ||
               arg == "--half-window") {
      if (!value(&v))
        return false;
      const std::optional<double> x = parse_number(v);
      if (!x) {
        *message = arg + ": expected a number, got '" + v + "'";
        return false;
      }
      if (arg == "--danger") {
        o->danger = *x;
      } else if (arg == "--uniqueness") {
        o->uniqueness_ratio = *x;
      } else if (arg == "--lr-tolerance") {
        o->lr_tolerance = *x;
      } else if (arg == "--min-stddev") {
        o->min_stddev = *x;
      } else if (arg == "--half-window") {
        o->half_window = *x;
      } else if (arg == "--threshold") {
        o->threshold = *x;
      } else {
        o->level = static_cast<int>(*x);
        if (static_cast<double>(o->level) != *x) {
          o->level = 0;
        }
      }
    } else {
      *message = "unknown option '" + arg + "'";
      return false;
    }
  }
  if (o->help) {
    return true;
  }
  if (o->left.empty() || o->right.empty()) {
    *message = "--left and --right are required";
    return false;
  }
  const bool calibrated = !o->cam_left.empty() || !o->cam_right.empty();
  if (calibrated == o->rectified) {
    *message = "give either --cam-left and --cam-right, or --rectified";
    return false;
  }
  if (calibrated && (o->cam_left.empty() || o->cam_right.empty())) {
    *message = "--cam-left and --cam-right go together";
    return false;
  }
  if (o->rectified && !o->disparity) {
    *message = "--rectified needs --disparity MIN,MAX";
    return false;
  }
  if (!o->rectified && o->disparity) {
    *message = "--disparity goes with --rectified (with camera models use --range)";
    return false;
  }
  if (o->rectified && o->range) {
    *message = "--range needs camera models (with --rectified use --disparity)";
    return false;
  }
  if (o->rectified && !o->out_ply.empty()) {
    *message = "--out-ply needs camera models: a --rectified pair has no metric points";
    return false;
  }
  if (o->level != 16 && o->level != 8 && o->level != 4 && o->level != 2 && o->level != 1) {
    *message = "--level: expected 16, 8, 4, 2 or 1";
    return false;
  }
  if (!(o->threshold > 0.0 && o->threshold < 1.0)) {
    *message = "--threshold: expected a correlation score between 0 and 1 (exclusive)";
    return false;
  }
  if (o->uniqueness_ratio && !(*o->uniqueness_ratio > 0.0 && *o->uniqueness_ratio <= 1.0)) {
    *message = "--uniqueness: expected a ratio in (0, 1]";
    return false;
  }
  if (o->lr_tolerance && !(*o->lr_tolerance >= 0.0 && *o->lr_tolerance <= 16.0 &&
                           *o->lr_tolerance == std::floor(*o->lr_tolerance))) {
    *message = "--lr-tolerance: expected a whole number of pixels, 0..16";
    return false;
  }
  if (o->min_stddev && !(*o->min_stddev >= 0.0 && *o->min_stddev < 128.0)) {
    *message = "--min-stddev: expected grey levels in [0, 128)";
    return false;
  }
  if (o->half_window && !(*o->half_window >= -1.0 && *o->half_window < 1.0)) {
    *message = "--half-window: expected a correlation score in [-1, 1)";
    return false;
  }
  if (o->danger && !(*o->danger >= 0.0)) {
    *message = "--danger: expected a distance >= 0 m";
    return false;
  }
  if (o->range && !((*o->range)[0] > 0.0 && (*o->range)[1] > (*o->range)[0])) {
    *message = "--range: expected 0 < MIN_M < MAX_M";
    return false;
  }
  if (o->disparity && (*o->disparity)[0] > (*o->disparity)[1]) {
    *message = "--disparity: MIN is above MAX";
    return false;
  }
  if (o->band && !all_integers(*o->band)) {
    *message = "--band: expected two whole numbers of pixels >= 0";
    return false;
  }
  for (const auto* rect : {&o->ground, &o->roi}) {
    if (*rect &&
        (!all_integers(**rect) || (**rect)[2] <= (**rect)[0] || (**rect)[3] <= (**rect)[1])) {
      *message = std::string(rect == &o->ground ? "--ground" : "--roi") +
                 ": expected whole pixels with X0 < X1 and Y0 < Y1";
      return false;
    }
  }
  return true;
}

imaging::PixelRect to_rect(const std::vector<double>& v) {
  return imaging::PixelRect{static_cast<std::uint16_t>(v[0]), static_cast<std::uint16_t>(v[1]),
                            static_cast<std::uint16_t>(v[2]), static_cast<std::uint16_t>(v[3])};
}

std::string size_text(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

double ms(std::uint64_t ns) {
  return static_cast<double>(ns) / 1e6;
}

void print_summary(std::ostream& out, const Options& o, const tools::GreyImage& img,
                   const rangemap::RangeMap& map, const rangemap::RangeMapGenerator& gen,
                   double total_ms) {
  const rangemap::RangeMapStats& s = map.stats();
  char line[256];
  out << kProgram << ": " << o.left << " + " << o.right << ", "
      << size_text(img.width_px, img.height_px)
      << (o.rectified ? ", rectified" : ", calibrated (CAHVOR)") << ", Level " << o.level
      << ", threshold " << o.threshold << "\n";
  const imaging::GroundBand& g = gen.texture().ground();
  std::snprintf(line, sizeof(line),
                "ground: %u windows, signature H %.1f V %.1f D %.1f, band +-%.1f/%.1f/%.1f\n",
                static_cast<unsigned>(g.windows), g.mean.q4[0] / 16.0, g.mean.q4[1] / 16.0,
                g.mean.q4[2] / 16.0, (g.high.q4[0] - g.mean.q4[0]) / 16.0,
                (g.high.q4[1] - g.mean.q4[1]) / 16.0, (g.high.q4[2] - g.mean.q4[2]) / 16.0);
  out << line;
  out << "examined: " << s.examined << " grid positions\n";
  std::snprintf(line, sizeof(line), "candidates: %u  accepted: %u (%.1f %%)  rejected: %u\n",
                s.candidates, s.accepted,
                s.candidates > 0 ? 100.0 * s.accepted / s.candidates : 0.0, s.total_rejected());
  out << line;
  for (std::size_t r = 0; r < rangemap::kRejectReasonCount; ++r) {
    std::snprintf(line, sizeof(line), "  rejected %-22s %u\n",
                  rangemap::reject_reason_name(static_cast<rangemap::RejectReason>(r)),
                  s.rejected[r]);
    out << line;
  }
  out << "by level (stepsize: candidates/accepted):";
  const int steps[rangemap::kLevelCount] = {16, 8, 4, 2, 1};
  for (std::size_t l = 0; l < rangemap::kLevelCount && steps[l] >= o.level; ++l) {
    out << "  " << steps[l] << ": " << s.candidates_by_level[l] << "/" << s.accepted_by_level[l];
  }
  out << "\n";
  std::snprintf(line, sizeof(line), "time: %.1f ms (", total_ms);
  out << line;
  for (std::size_t k = 0; k < rangemap::kStageCount; ++k) {
    std::snprintf(line, sizeof(line), "%s%s %.1f", k == 0 ? "" : ", ",
                  rangemap::stage_name(static_cast<rangemap::Stage>(k)), ms(s.stage_ns[k]));
    out << line;
  }
  out << " ms)\n";
}

}  // namespace

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  Options o;
  std::string message;
  if (!parse_options(argc, argv, &o, &message)) {
    err << kProgram << ": " << message << " (see --help)\n";
    return kExitUsage;
  }
  if (o.help) {
    print_help(out);
    return kExitOk;
  }
  const auto fail = [&](const std::string& text) {
    err << kProgram << ": " << text << "\n";
    return kExitBadInput;
  };

  tools::GreyImage left;
  tools::GreyImage right;
  if (!tools::read_pgm(o.left, &left, &message) || !tools::read_pgm(o.right, &right, &message)) {
    return fail(message);
  }
  if (left.width_px != right.width_px || left.height_px != right.height_px) {
    return fail(o.left + " and " + o.right + " differ in size (" +
                size_text(left.width_px, left.height_px) + " and " +
                size_text(right.width_px, right.height_px) + ")");
  }
  if (left.width_px > config::kToolImageMaxWidthPx ||
      left.height_px > config::kToolImageMaxHeightPx) {
    return fail(o.left + ": " + size_text(left.width_px, left.height_px) +
                " is larger than the tool's " +
                size_text(config::kToolImageMaxWidthPx, config::kToolImageMaxHeightPx));
  }
  const auto w = static_cast<std::uint16_t>(left.width_px);
  const auto h = static_cast<std::uint16_t>(left.height_px);

  rangemap::GeneratorConfig cfg = rangemap::default_generator_config(w, h);
  cfg.final_step_px = static_cast<std::uint8_t>(o.level);
  cfg.match.threshold = o.threshold;
  cfg.match.left_right_check = o.left_right_check;
  cfg.match.uniqueness_test = o.uniqueness;
  if (o.uniqueness_ratio) {
    cfg.match.uniqueness_ratio = *o.uniqueness_ratio;
  }
  if (o.lr_tolerance) {
    cfg.match.left_right_tolerance_px = static_cast<std::uint16_t>(*o.lr_tolerance);
  }
  if (o.min_stddev) {
    cfg.match.min_stddev_grey = *o.min_stddev;
  }
  cfg.match.half_window_test = o.half_window_test;
  cfg.match.subpixel_error_cancel = o.subpixel_cancel;
  if (o.half_window) {
    cfg.match.half_window_threshold = *o.half_window;
  }
  cfg.refine_all = o.rectified;
  if (o.danger) {
    cfg.danger_distance_m = *o.danger;
  }
  for (const auto* rect : {&o.ground, &o.roi}) {
    if (*rect && ((**rect)[2] > w || (**rect)[3] > h)) {
      return fail(std::string(rect == &o.ground ? "--ground" : "--roi") + " reaches outside the " +
                  size_text(w, h) + " image of " + o.left);
    }
  }
  if (o.ground) {
    cfg.texture.ground = to_rect(*o.ground);
    if (cfg.texture.ground.x1_px - cfg.texture.ground.x0_px < cfg.texture.ground_window_px ||
        cfg.texture.ground.y1_px - cfg.texture.ground.y0_px < cfg.texture.ground_window_px) {
      return fail("--ground must hold at least one " +
                  size_text(cfg.texture.ground_window_px, cfg.texture.ground_window_px) +
                  " window");
    }
  }
  if (o.roi) {
    cfg.roi = to_rect(*o.roi);
  }

  stereo::RectifiedGeometry rectified;
  rangemap::CameraRig rig;
  const stereo::EpipolarGeometry* geometry = nullptr;
  const rangemap::Triangulator* triangulator = nullptr;
  if (o.rectified) {
    const double dmin = (*o.disparity)[0];
    const double dmax = (*o.disparity)[1];
    if (std::fabs(dmin) >= w || std::fabs(dmax) >= w) {
      std::ostringstream range;
      range << dmin << "," << dmax;
      return fail("--disparity " + range.str() + " does not fit the " + std::to_string(w) +
                  " px wide images of " + o.left);
    }
    const std::uint16_t rows = o.band ? static_cast<std::uint16_t>((*o.band)[0]) : 0;
    const std::uint16_t cols = o.band ? static_cast<std::uint16_t>((*o.band)[1]) : 0;
    if (!rectified.configure(stereo::RectifiedConfig{dmin, dmax, rows, cols})) {
      return fail("--disparity: not a usable range");
    }
    geometry = &rectified;
  } else {
    camera::Cahvor cl{};
    camera::Cahvor cr{};
    if (!tools::read_cahvor_file(o.cam_left, &cl, &message) ||
        !tools::read_cahvor_file(o.cam_right, &cr, &message)) {
      return fail(message);
    }
    for (const auto* m : {&cl, &cr}) {
      if (m->width_px != w || m->height_px != h) {
        return fail((m == &cl ? o.cam_left : o.cam_right) + ": the model's Dimensions " +
                    size_text(m->width_px, m->height_px) + " differ from the images' " +
                    size_text(w, h));
      }
    }
    rangemap::CameraRigConfig rc = rangemap::default_camera_rig_config(cl, cr);
    if (o.range) {
      rc.min_range_m = (*o.range)[0];
      rc.max_range_m = (*o.range)[1];
    }
    if (o.band) {
      rc.row_band_px = static_cast<std::uint16_t>((*o.band)[0]);
      rc.col_band_px = static_cast<std::uint16_t>((*o.band)[1]);
    }
    if (!rig.configure(rc)) {
      return fail(o.cam_left + ", " + o.cam_right +
                  ": not a usable stereo pair (same centre, or no fundamental matrix)");
    }
    cfg.min_range_m = rc.min_range_m;
    cfg.max_range_m = rc.max_range_m;
    geometry = &rig;
    triangulator = &rig;
  }
  if (!g_generator.configure(cfg)) {
    return fail("the range-map configuration was refused (check --ground, --roi, --level)");
  }

  const auto start = std::chrono::steady_clock::now();
  const rangemap::GenerateStatus status = g_generator.generate(
      imaging::GreyView{left.pixels.data(), w, h}, imaging::GreyView{right.pixels.data(), w, h},
      *geometry, triangulator, &g_map);
  const double total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (status != rangemap::GenerateStatus::kOk) {
    return fail(o.left + ": " + rangemap::generate_status_name(status));
  }

  // Outputs: each whole or not at all; on a failure the ones already written are removed.
  std::vector<std::string> written;
  const auto write = [&](const std::string& path, const std::string& bytes) {
    if (path.empty()) {
      return true;
    }
    if (!tools::write_file_atomically(path, bytes, &message)) {
      return false;
    }
    written.push_back(path);
    return true;
  };
  bool ok = write(o.out_ply, o.out_ply.empty() ? std::string() : points_ply(g_map)) &&
            write(o.out_matches, o.out_matches.empty() ? std::string() : matches_csv(g_map));
  if (ok && !o.out_overlay.empty()) {
    ok = tools::write_pgm(o.out_overlay, overlay(left, g_map), &message);
    if (ok) {
      written.push_back(o.out_overlay);
    }
  }
  if (!ok) {
    for (const std::string& path : written) {
      std::remove(path.c_str());
    }
    err << kProgram << ": " << message << "\n";
    return kExitOutputFailed;
  }
  print_summary(out, o, left, g_map, g_generator, total_ms);
  for (const std::string& path : written) {
    out << "wrote " << path << "\n";
  }
  return kExitOk;
}

}  // namespace rovernav::rangemap_tool
