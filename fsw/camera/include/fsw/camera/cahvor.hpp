#pragma once
// CAHVOR camera model (Gennery 1993): projection, unprojection with radial distortion removed
// iteratively, triangulation of a stereo match, and the JPL text format. Pure functions on
// fixed-size Eigen types: no heap, no state, every loop bounded.
//
// Pixel coordinates: x = column (right), y = row (down); integer values are pixel centres, (0, 0)
// is the centre of the top-left pixel. Models are in the rover frame (metres), so points are too.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

namespace rovernav::camera {

//! A CAHVOR model: centre C (m), axis A (unit), H and V (px), distortion axis O (unit), radial R.
struct Cahvor {
  Eigen::Vector3d c;
  Eigen::Vector3d a;
  Eigen::Vector3d h;
  Eigen::Vector3d v;
  Eigen::Vector3d o;
  Eigen::Vector3d r;
  std::uint16_t width_px;
  std::uint16_t height_px;
};

//! Outcome of parsing (and validating) a model.
enum class ParseStatus : std::uint8_t {
  kOk,
  kNotCahvor,      //!< no `Model = CAHVOR` (or `CAHV`) line, or another model type
  kMissingField,   //!< Dimensions, C, A, H, V (and O, R for CAHVOR) not all present
  kBadNumber,      //!< a value is not a finite decimal number, or the count of values is wrong
  kBadDimensions,  //!< Dimensions are not two integers in 1..65535
  kInconsistent,   //!< A or O not unit, H, V, A dependent, O behind A, or a field given twice
};

//! Parses JPL's text format (`Model = CAHVOR = ...`, `Dimensions = W H`, `C = x y z`, A, H, V, O,
//! R); other keys (S, Hs, Theta, ...), rows without `=`, and `#` comments are skipped; a CAHV model
//! gets O = A and R = 0. On failure *error_line (1-based, 0 if not line-specific) tells where.
ParseStatus parse_cahvor(const char* text, std::size_t length, Cahvor* model,
                         std::uint32_t* error_line);

//! A stable name for a status, e.g. "missing field".
const char* parse_status_name(ParseStatus status);

//! Checks a model: kOk, kBadDimensions (zero size) or kInconsistent (see ParseStatus).
ParseStatus validate_cahvor(const Cahvor& m);

//! Parses one decimal `[+-]digits[.digits][(e|E)[+-]digits]` from text[0, length) without strtod
//! (newlib's allocates); false unless it is finite; *consumed = characters used.
bool parse_decimal(const char* text, std::size_t length, double* value, std::size_t* consumed);

//! Projects a point to a pixel (pixel x = column (right), y = row (down)); false when the point is
//! behind the camera or beyond the field where the radial distortion is monotonic. The pixel may
//! lie outside the image: see in_image.
bool project(const Cahvor& m, const Eigen::Vector3d& point, Eigen::Vector2d* pixel);

//! The largest tau (the squared tangent off O) below which the model's radial distortion is
//! monotonic: project() and unproject() compute it per call; callers with many pixels keep it.
double fold_limit_tau(const Cahvor& m);

//! project() given fold_limit_tau(m).
bool project(const Cahvor& m, double fold_tau, const Eigen::Vector3d& point,
             Eigen::Vector2d* pixel);

//! True when the pixel lies on the image: -0.5 <= x < width - 0.5 and likewise for y.
bool in_image(const Cahvor& m, const Eigen::Vector2d& pixel);

//! Ray through a pixel with radial distortion removed iteratively (bounded Newton steps with a
//! convergence test); false if it fails to converge or the pixel lies outside the model's field.
bool unproject(const Cahvor& m, const Eigen::Vector2d& pixel, Eigen::Vector3d* origin,
               Eigen::Vector3d* unit_direction);

//! unproject() given fold_limit_tau(m).
bool unproject(const Cahvor& m, double fold_tau, const Eigen::Vector2d& pixel,
               Eigen::Vector3d* origin, Eigen::Vector3d* unit_direction);

//! Midpoint of the closest approach of the two pixels' rays; false when a pixel cannot be
//! unprojected, the rays are (near) parallel or the point is behind either camera;
//! *ray_gap_m = closest distance between the rays.
bool triangulate(const Cahvor& left, const Cahvor& right, const Eigen::Vector2d& left_px,
                 const Eigen::Vector2d& right_px, Eigen::Vector3d* point, double* ray_gap_m);

//! Pinhole intrinsics and pose, all axes unit and in the rover/world frame.
struct PinholeSpec {
  Eigen::Vector3d centre_m;  //!< camera centre
  Eigen::Vector3d axis;      //!< optical axis (forward)
  Eigen::Vector3d right;     //!< image-right (+x) axis
  Eigen::Vector3d down;      //!< image-down (+y) axis
  double fx_px;              //!< horizontal focal length
  double fy_px;              //!< vertical focal length
  double cx_px;              //!< column of the optical axis
  double cy_px;              //!< row of the optical axis
  double r0;                 //!< radial terms: mu = r0 + r1 tau + r2 tau^2, tau = tan^2 off axis
  double r1;                 //!< (negative: barrel distortion)
  double r2;                 //!< see r0
  std::uint16_t width_px;    //!< image width
  std::uint16_t height_px;   //!< image height
};

//! A model from pinhole intrinsics and a pose (O = A; R = r0, r1, r2); asserts unit axes.
Cahvor cahvor_from_pinhole(const PinholeSpec& spec);

//! Writes the JPL text format (round-trips through parse_cahvor); returns bytes written (no
//! terminating NUL counted, one written when it fits) or 0 when the buffer is too small.
std::size_t write_cahvor(const Cahvor& m, char* buffer, std::size_t capacity);

//! Distance between the two camera centres.
double baseline_m(const Cahvor& left, const Cahvor& right);

//! The linear intrinsics hidden in H and V (Yakimovsky and Cunningham): focal lengths and centre.
struct LinearIntrinsics {
  double hs_px;  //!< horizontal focal length |A x H|
  double vs_px;  //!< vertical focal length |A x V|
  double hc_px;  //!< image centre column A . H
  double vc_px;  //!< image centre row A . V
};

//! The linear intrinsics of a model.
LinearIntrinsics linear_intrinsics(const Cahvor& m);

//! True when both models are valid, have the same dimensions and distinct centres.
bool stereo_pair_valid(const Cahvor& left, const Cahvor& right);

//! The rover's nominal stereo pair from fsw/config/camera_config.hpp (left at +y).
void nominal_stereo_pair(Cahvor* left, Cahvor* right);

//! Built-in test: writes and re-parses both models, projects, unprojects and triangulates a
//! point in front of the pair; true when every step agrees to 1e-6.
bool self_check(const Cahvor& left, const Cahvor& right);

}  // namespace rovernav::camera
