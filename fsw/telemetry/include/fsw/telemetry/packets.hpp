#pragma once
// The telemetry packets' user data, defined once. Each layout is a struct and a `layout`
// function that visits its fields in wire order with their names (units in the name); the same
// function encodes (big-endian, CCSDS byte order), decodes, sizes at compile time, and names the
// ground tool's CSV columns. Every field is a fixed-width integer or an IEEE double.
#include <cstddef>
#include <cstdint>

#include "fsw/ccsds/wire.hpp"
#include "fsw/config/link_config.hpp"

namespace rovernav::telemetry {

//! What an acknowledgement says (PUS service 1: acceptance, completion, their failures).
enum class AckOutcome : std::uint8_t {
  kAccepted = 1,   //!< valid and queued
  kRejected = 2,   //!< refused before it changed anything (reason says why)
  kCompleted = 3,  //!< executed
  kFailed = 4,     //!< the component refused it when executed; nothing changed
};

//! "accepted", "rejected", "completed", "failed".
const char* ack_outcome_name(AckOutcome outcome);

//! APID config::kApidAck.
struct Ack {
  std::uint16_t command_sequence;  //!< the command packet's sequence count
  std::uint16_t key_id;
  std::uint32_t auth_sequence;  //!< the command's anti-replay number (0 when unread)
  std::uint8_t function_code;   //!< 0 when unread
  std::uint8_t outcome;         //!< AckOutcome
  std::uint8_t reason;          //!< commanding::Reason
  std::uint8_t argument_index;  //!< the failed argument, for kNotFinite and kOutOfRange
};

template <class Io>
constexpr void layout(Io& io, Ack& p) {
  io("command_sequence", p.command_sequence);
  io("key_id", p.key_id);
  io("auth_sequence", p.auth_sequence);
  io("function_code", p.function_code);
  io("outcome", p.outcome);
  io("reason", p.reason);
  io("argument_index", p.argument_index);
}

//! APID config::kApidHousekeeping, every config::kHousekeepingPeriodTicks and at mode changes.
struct Housekeeping {
  std::uint64_t board_time_ns;
  std::uint8_t mode;          //!< guidance::Mode
  std::uint8_t phase;         //!< navigation::Phase
  std::uint8_t step;          //!< motion::StepKind in progress (0 none)
  std::uint8_t goal_reached;  //!< 1 once the planner declared the goal
  std::uint32_t iteration;    //!< the iteration in progress
  std::uint32_t records;      //!< navigation records made since the mode was set
  double filtered_x_m;        //!< the Kalman filter's pose, world frame
  double filtered_y_m;
  double filtered_theta_rad;
  double dead_reckoned_x_m;  //!< the wheels' pose, world frame
  double dead_reckoned_y_m;
  double dead_reckoned_theta_rad;
  double p_xx_m2;  //!< the filter's covariance, upper triangle
  double p_xy_m2;
  double p_xt_m_rad;
  double p_yy_m2;
  double p_yt_m_rad;
  double p_tt_rad2;
  std::uint32_t ticks;  //!< scheduler
  std::uint32_t slipped_ticks;
  std::uint32_t tick_overruns;
  std::uint32_t background_steps;
  std::uint32_t vision_used;  //!< since the mode was set
  std::uint32_t vision_rejected;
  std::uint32_t vision_failed_acquire;
  std::uint32_t vision_failed_range_map;
  std::uint32_t vision_failed_thin_map;
  std::uint32_t vision_failed_registration;
  std::uint32_t vision_failed_implausible;
  std::uint32_t turns_left;
  std::uint32_t turns_right;
  std::uint32_t forwards;
  std::uint32_t steps_stalled;
  std::uint32_t landmark_fixes;  //!< localiser
  std::uint32_t landmark_rejected;
  std::uint32_t landmark_inconsistent;
  std::uint32_t landmark_lone_far;
  std::uint32_t landmark_lone_unseen;
  std::uint32_t line_fixes;
  std::uint32_t line_rejected;
  std::uint32_t lost_wall_maps;
  std::uint32_t relocalisations;
  std::uint32_t commands_accepted;  //!< link, since boot
  std::uint32_t commands_rejected;
  std::uint32_t commands_completed;
  std::uint32_t commands_failed;
  std::uint32_t frames_bad;         //!< uplink frames COBS refused
  std::uint32_t telemetry_dropped;  //!< packets the full queue dropped
  std::uint32_t events_lost;        //!< events overwritten before they became packets
  std::uint8_t safe_mode;           //!< 1 in fault protection's safe mode
  std::uint8_t safe_mode_fault;     //!< health::Fault that entered it (0 outside it)
};

template <class Io>
constexpr void layout(Io& io, Housekeeping& p) {
  io("board_time_ns", p.board_time_ns);
  io("mode", p.mode);
  io("phase", p.phase);
  io("step", p.step);
  io("goal_reached", p.goal_reached);
  io("iteration", p.iteration);
  io("records", p.records);
  io("filtered_x_m", p.filtered_x_m);
  io("filtered_y_m", p.filtered_y_m);
  io("filtered_theta_rad", p.filtered_theta_rad);
  io("dead_reckoned_x_m", p.dead_reckoned_x_m);
  io("dead_reckoned_y_m", p.dead_reckoned_y_m);
  io("dead_reckoned_theta_rad", p.dead_reckoned_theta_rad);
  io("p_xx_m2", p.p_xx_m2);
  io("p_xy_m2", p.p_xy_m2);
  io("p_xt_m_rad", p.p_xt_m_rad);
  io("p_yy_m2", p.p_yy_m2);
  io("p_yt_m_rad", p.p_yt_m_rad);
  io("p_tt_rad2", p.p_tt_rad2);
  io("ticks", p.ticks);
  io("slipped_ticks", p.slipped_ticks);
  io("tick_overruns", p.tick_overruns);
  io("background_steps", p.background_steps);
  io("vision_used", p.vision_used);
  io("vision_rejected", p.vision_rejected);
  io("vision_failed_acquire", p.vision_failed_acquire);
  io("vision_failed_range_map", p.vision_failed_range_map);
  io("vision_failed_thin_map", p.vision_failed_thin_map);
  io("vision_failed_registration", p.vision_failed_registration);
  io("vision_failed_implausible", p.vision_failed_implausible);
  io("turns_left", p.turns_left);
  io("turns_right", p.turns_right);
  io("forwards", p.forwards);
  io("steps_stalled", p.steps_stalled);
  io("landmark_fixes", p.landmark_fixes);
  io("landmark_rejected", p.landmark_rejected);
  io("landmark_inconsistent", p.landmark_inconsistent);
  io("landmark_lone_far", p.landmark_lone_far);
  io("landmark_lone_unseen", p.landmark_lone_unseen);
  io("line_fixes", p.line_fixes);
  io("line_rejected", p.line_rejected);
  io("lost_wall_maps", p.lost_wall_maps);
  io("relocalisations", p.relocalisations);
  io("commands_accepted", p.commands_accepted);
  io("commands_rejected", p.commands_rejected);
  io("commands_completed", p.commands_completed);
  io("commands_failed", p.commands_failed);
  io("frames_bad", p.frames_bad);
  io("telemetry_dropped", p.telemetry_dropped);
  io("events_lost", p.events_lost);
  io("safe_mode", p.safe_mode);
  io("safe_mode_fault", p.safe_mode_fault);
}

//! APID config::kApidNavigation: one per iteration, taken after the filter update while the
//! rover stands still (navigation::IterationRecord on the wire).
struct NavigationRecord {
  std::uint64_t board_time_ns;  //!< when the record was taken
  std::uint32_t iteration;
  double filtered_x_m;
  double filtered_y_m;
  double filtered_theta_rad;
  double p_xx_m2;
  double p_yy_m2;
  double p_tt_rad2;
  double dead_reckoned_x_m;
  double dead_reckoned_y_m;
  double dead_reckoned_theta_rad;
  std::uint8_t vision;           //!< navigation::VisionStatus
  std::uint8_t failure;          //!< navigation::VisionFailure
  std::uint8_t motion_measured;  //!< registration gave a motion
  std::uint8_t level_px;         //!< the range map's finest level
  double vision_dx_m;            //!< the registered motion, rover frame at the reference
  double vision_dy_m;
  double vision_dtheta_rad;
  double wheel_dx_m;  //!< the filter's prediction since the reference
  double wheel_dy_m;
  double wheel_dtheta_rad;
  std::uint32_t reference_iteration;
  std::uint32_t range_points;
  std::uint32_t icp_iterations;
  double icp_matched_fraction;
  double icp_mu_m;
  std::uint32_t icp_matches;  //!< pairs of the registration's last iteration
  double vision_noise_scale;  //!< scale on R (1 when nothing was fused)
  double mahalanobis_sq;      //!< the vision update's innovation distance squared (0: none)
  std::uint8_t landmark_fixes;
  std::uint8_t relocalised;
  std::uint8_t step;  //!< motion::StepKind chosen: the plan's action
  std::uint8_t spare;
  //! Each stage's cost in board-clock ns; under QEMU's -icount shift=0 one ns is one instruction.
  std::uint64_t range_map_ns;
  std::uint64_t registration_ns;
  std::uint64_t filter_ns;
  std::uint64_t planning_ns;
};

template <class Io>
constexpr void layout(Io& io, NavigationRecord& p) {
  io("board_time_ns", p.board_time_ns);
  io("iteration", p.iteration);
  io("filtered_x_m", p.filtered_x_m);
  io("filtered_y_m", p.filtered_y_m);
  io("filtered_theta_rad", p.filtered_theta_rad);
  io("p_xx_m2", p.p_xx_m2);
  io("p_yy_m2", p.p_yy_m2);
  io("p_tt_rad2", p.p_tt_rad2);
  io("dead_reckoned_x_m", p.dead_reckoned_x_m);
  io("dead_reckoned_y_m", p.dead_reckoned_y_m);
  io("dead_reckoned_theta_rad", p.dead_reckoned_theta_rad);
  io("vision", p.vision);
  io("failure", p.failure);
  io("motion_measured", p.motion_measured);
  io("level_px", p.level_px);
  io("vision_dx_m", p.vision_dx_m);
  io("vision_dy_m", p.vision_dy_m);
  io("vision_dtheta_rad", p.vision_dtheta_rad);
  io("wheel_dx_m", p.wheel_dx_m);
  io("wheel_dy_m", p.wheel_dy_m);
  io("wheel_dtheta_rad", p.wheel_dtheta_rad);
  io("reference_iteration", p.reference_iteration);
  io("range_points", p.range_points);
  io("icp_iterations", p.icp_iterations);
  io("icp_matched_fraction", p.icp_matched_fraction);
  io("icp_mu_m", p.icp_mu_m);
  io("icp_matches", p.icp_matches);
  io("vision_noise_scale", p.vision_noise_scale);
  io("mahalanobis_sq", p.mahalanobis_sq);
  io("landmark_fixes", p.landmark_fixes);
  io("relocalised", p.relocalised);
  io("step", p.step);
  io("spare", p.spare);
  io("range_map_ns", p.range_map_ns);
  io("registration_ns", p.registration_ns);
  io("filter_ns", p.filter_ns);
  io("planning_ns", p.planning_ns);
}

//! APID config::kApidEvent: one event of the system log.
struct EventPacket {
  std::uint32_t event_sequence;  //!< the log's raise count: a gap is a lost event
  std::uint64_t time_ns;
  std::uint16_t id;
  std::uint8_t severity;  //!< platform::Severity
  std::int32_t arg0;
  std::int32_t arg1;
};

template <class Io>
constexpr void layout(Io& io, EventPacket& p) {
  io("event_sequence", p.event_sequence);
  io("time_ns", p.time_ns);
  io("id", p.id);
  io("severity", p.severity);
  io("arg0", p.arg0);
  io("arg1", p.arg1);
}

//! APID config::kApidObstacle: one obstacle the planner holds, answering list_obstacles.
struct ObstaclePacket {
  std::uint8_t index;  //!< from 0
  std::uint8_t count;  //!< obstacles held
  std::uint8_t kind;   //!< planning::ObstacleKind
  std::uint8_t spare;
  double x_m;
  double y_m;
  double a_m;
  double b_m;
  double tilt_rad;
};

template <class Io>
constexpr void layout(Io& io, ObstaclePacket& p) {
  io("index", p.index);
  io("count", p.count);
  io("kind", p.kind);
  io("spare", p.spare);
  io("x_m", p.x_m);
  io("y_m", p.y_m);
  io("a_m", p.a_m);
  io("b_m", p.b_m);
  io("tilt_rad", p.tilt_rad);
}

//! APID config::kApidRangeMap: a chunk header, then `count` points of RangeMapPoint.
struct RangeMapChunkHeader {
  std::uint32_t iteration;     //!< the iteration whose map this is
  std::uint16_t total_points;  //!< points in the whole map
  std::uint16_t first_point;   //!< index of this chunk's first point
  std::uint8_t count;          //!< points in this chunk, <= config::kRangeMapPointsPerChunk
  std::uint8_t spare;
};

template <class Io>
constexpr void layout(Io& io, RangeMapChunkHeader& p) {
  io("iteration", p.iteration);
  io("total_points", p.total_points);
  io("first_point", p.first_point);
  io("count", p.count);
  io("spare", p.spare);
}

//! One range point as stored (rangemap::RangePoint's fixed-point fields).
struct RangeMapPoint {
  std::int16_t x_q12;  //!< rover frame, metres in Q3.12 (1/4096 m)
  std::int16_t y_q12;
  std::int16_t z_q12;
  std::uint16_t xr_q6;  //!< right image pixel, unsigned Q10.6
  std::uint16_t yr_q6;
  std::int16_t score_q15;  //!< correlation score, Q15
  std::uint16_t xl_px;     //!< left image pixel
  std::uint16_t yl_px;
  std::uint8_t level_px;  //!< the mesh level it was correlated at
};

template <class Io>
constexpr void layout(Io& io, RangeMapPoint& p) {
  io("x_q12", p.x_q12);
  io("y_q12", p.y_q12);
  io("z_q12", p.z_q12);
  io("xr_q6", p.xr_q6);
  io("yr_q6", p.yr_q6);
  io("score_q15", p.score_q15);
  io("xl_px", p.xl_px);
  io("yl_px", p.yl_px);
  io("level_px", p.level_px);
}

// --- The visitors ----------------------------------------------------------------------------

//! Counts a layout's wire bytes.
struct Sizer {
  std::size_t bytes = 0;
  template <class T>
  constexpr void operator()(const char* /*name*/, T& /*field*/) {
    bytes += sizeof(T);
  }
};

//! A layout's wire bytes, at compile time.
template <class T>
constexpr std::size_t wire_bytes() {
  Sizer s;
  T t{};
  layout(s, t);
  return s.bytes;
}

//! Writes a layout's fields.
struct Encoder {
  ccsds::WireWriter& out;
  void operator()(const char* /*name*/, std::uint8_t& v) { out.u8(v); }
  void operator()(const char* /*name*/, std::uint16_t& v) { out.u16(v); }
  void operator()(const char* /*name*/, std::uint32_t& v) { out.u32(v); }
  void operator()(const char* /*name*/, std::uint64_t& v) { out.u64(v); }
  void operator()(const char* /*name*/, std::int16_t& v) { out.i16(v); }
  void operator()(const char* /*name*/, std::int32_t& v) { out.i32(v); }
  void operator()(const char* /*name*/, double& v) { out.f64(v); }
};

//! Reads a layout's fields.
struct Decoder {
  ccsds::WireReader& in;
  void operator()(const char* /*name*/, std::uint8_t& v) { v = in.u8(); }
  void operator()(const char* /*name*/, std::uint16_t& v) { v = in.u16(); }
  void operator()(const char* /*name*/, std::uint32_t& v) { v = in.u32(); }
  void operator()(const char* /*name*/, std::uint64_t& v) { v = in.u64(); }
  void operator()(const char* /*name*/, std::int16_t& v) { v = in.i16(); }
  void operator()(const char* /*name*/, std::int32_t& v) { v = in.i32(); }
  void operator()(const char* /*name*/, double& v) { v = in.f64(); }
};

//! Appends `packet`'s fields to `out`.
template <class T>
void encode(T packet, ccsds::WireWriter& out) {
  Encoder e{out};
  layout(e, packet);
}

//! Reads `packet` from `in`; false when the input ran short.
template <class T>
bool decode(ccsds::WireReader& in, T& packet) {
  Decoder d{in};
  layout(d, packet);
  return !in.short_read();
}

//! Reads exactly one `packet` from `bytes[0, size)`; false on any other length.
template <class T>
bool decode_exact(const std::uint8_t* bytes, std::size_t size, T& packet) {
  if (size != wire_bytes<T>()) {
    return false;
  }
  ccsds::WireReader in(bytes, size);
  return decode(in, packet);
}

constexpr std::size_t kRangeMapChunkBytes =
    wire_bytes<RangeMapChunkHeader>() +
    config::kRangeMapPointsPerChunk * wire_bytes<RangeMapPoint>();
static_assert(wire_bytes<Ack>() == 12, "acknowledgement layout");
static_assert(wire_bytes<Housekeeping>() <= config::kMaxUserDataBytes, "housekeeping fits");
static_assert(wire_bytes<NavigationRecord>() <= config::kMaxUserDataBytes, "record fits");
static_assert(wire_bytes<EventPacket>() == 23, "event layout");
static_assert(wire_bytes<RangeMapPoint>() == 17, "range point layout");
static_assert(kRangeMapChunkBytes <= config::kMaxUserDataBytes, "a range-map chunk fits a packet");

}  // namespace rovernav::telemetry
