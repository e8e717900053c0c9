#pragma once
// The rover's telecommands: function codes, their arguments, and the one codec the flight
// software and the ground tool share. A command is the user data of a space packet on APID
// config::kApidCommand:
//   security header (CCSDS 355.0-B SDLS shape): key id u16, anti-replay sequence number u32
//   function code u8, then that code's arguments, big-endian, fixed length per code
//   MAC: HMAC-SHA-256 truncated to 128 bits over every packet byte before it
// and the packet's CRC-16 follows. Decoding checks, in order: the packet (length, CRC, APID,
// type), the key, the MAC, the anti-replay number, the function code, the argument length, and
// every argument's finiteness and physical range; the first failure is the reason.
#include <cstddef>
#include <cstdint>

#include "fsw/auth/replay_window.hpp"
#include "fsw/ccsds/cuc_time.hpp"
#include "fsw/config/link_config.hpp"

namespace rovernav::commanding {

//! Function codes (one byte after the security header).
enum class Function : std::uint8_t {
  kNoOp = 0x01,             //!< no arguments; acknowledged and completed
  kSetGoal = 0x02,          //!< x_m, y_m (world)
  kAddObstacle = 0x03,      //!< kind, x_m, y_m, a_m, b_m, tilt_rad (world)
  kClearObstacles = 0x04,   //!< every obstacle the planner holds
  kListObstacles = 0x05,    //!< one obstacle packet per obstacle held
  kSetMode = 0x06,          //!< mode (0 idle, 1 reactive, 2 go-to-goal), max_iterations
  kStop = 0x07,             //!< motors off at the next tick, then idle
  kSetFilter = 0x08,        //!< Q, R (or gains), mean slip, gate, R's scale reference
  kSetRangeMap = 0x09,      //!< level_px, danger_distance_m
  kSetLandmarks = 0x0A,     //!< min_sightings (agreeing sightings to fuse)
  kRequestRangeMap = 0x0B,  //!< the next range map, in chunk packets
  kSetPose = 0x0C,          //!< x_m, y_m, theta_rad, P0 diagonal (idle only)
  kSetWorkspace = 0x0D,     //!< x_min_m, y_min_m, x_max_m, y_max_m
  kAddLandmark = 0x0E,      //!< x_m, y_m, radius_m (a surveyed rock)
  kAddLineLandmark = 0x0F,  //!< x0_m, y0_m, x1_m, y1_m, radius_m (a wall or row)
  kClearLandmarks = 0x10,   //!< every landmark the localiser holds
  kClearSafeMode = 0x11,    //!< leave fault protection's safe mode (idle, in safe mode only)
  kSetPoseMargin = 0x12,    //!< sigmas the planner grows obstacles by for the pose's uncertainty
};

//! "no_op", "set_goal", ...; "?" for an unknown code.
const char* function_name(Function function);
//! Parses a name from function_name(); false when unknown.
bool parse_function_name(const char* name, Function* function);

//! Why a command was refused (acknowledgement reason); kNone when it was not.
enum class Reason : std::uint8_t {
  kNone = 0,
  kBadPacket = 1,        //!< length, version, flags or CRC of the space packet
  kWrongApid = 2,        //!< not config::kApidCommand
  kNotTelecommand = 3,   //!< the type bit says telemetry
  kUnknownKey = 4,       //!< no key loaded for the key id
  kBadMac = 5,           //!< the MAC does not match (unauthenticated or wrong key)
  kReplayed = 6,         //!< anti-replay number not above the last accepted one
  kUnknownFunction = 7,  //!< function code not in Function
  kBadLength = 8,        //!< argument bytes differ from the function's layout
  kNotFinite = 9,        //!< an argument is NaN or infinite
  kOutOfRange = 10,      //!< an argument is outside its physical range
  kWrongMode = 11,       //!< not allowed in the rover's current mode
  kQueueFull = 12,       //!< the command queue cannot take it now
  kRefused = 13,         //!< the component refused it when it was executed
  kCount = 14,
};

//! "none", "bad_packet", ...
const char* reason_name(Reason reason);

//! Set-filter arguments: the operator's tuning (estimation::FilterConfig's noise and slip).
struct FilterArgs {
  double q_per_psi[3];       //!< m^2/rad, m^2/rad, rad^2/rad; >= 0
  bool turn_noise_separate;  //!< turns in place integrate q_turn_per_psi
  double q_turn_per_psi[3];  //!< as q_per_psi
  bool r_from_gains;         //!< R from gains (eq. 16) instead of r_diag
  double r_diag[3];          //!< m^2, m^2, rad^2; > 0 unless r_from_gains
  double gains[3];           //!< sqrt(rad); > 0 when r_from_gains
  double drive_slip;         //!< [0, 1)
  double turn_slip;          //!< [0, 1)
  double veer_rad_per_m;     //!< |.| <= kMaxVeerRadPerM
  bool gate_enabled;         //!< Mahalanobis gate on vision motions
  double gate_chi2;          //!< > 0
  //! pairs at which R is unscaled; 0: R is not scaled by the registration's pairs.
  std::uint32_t noise_reference_matches;
};

//! One decoded, validated command.
struct Command {
  Function function;
  std::uint16_t key_id;
  std::uint32_t auth_sequence;    //!< anti-replay number
  std::uint16_t packet_sequence;  //!< the packet's 14-bit sequence count (acknowledgements)
  std::uint8_t obstacle_kind;     //!< kAddObstacle: 0 cylinder, 1 ellipse
  std::uint8_t mode;              //!< kSetMode: 0 idle, 1 reactive, 2 go-to-goal
  std::uint8_t level_px;          //!< kSetRangeMap: 16, 8, 4, 2 or 1
  std::uint32_t count;            //!< kSetMode: max iterations; kSetLandmarks: min sightings
  double values[6];               //!< the function's doubles, in its layout's order
  FilterArgs filter;              //!< kSetFilter
};

//! Argument bytes of each function's layout; 0 for an unknown code (and for argument-less ones).
std::size_t argument_bytes(Function function);
//! True for a code in Function.
bool function_known(std::uint8_t code);

//! The keys the ingest verifies MACs with, one per key id (config::kMaxAuthKeyIds).
class KeyTable {
 public:
  KeyTable() = default;
  //! Loads `key` (config::kAuthKeyBytes bytes) for `key_id`; false for a bad id.
  bool load(std::uint16_t key_id, const std::uint8_t* key);
  //! Forgets every key.
  void clear();
  //! The key of `key_id`, or null when none is loaded.
  const std::uint8_t* key(std::uint16_t key_id) const;

 private:
  std::uint8_t keys_[config::kMaxAuthKeyIds][config::kAuthKeyBytes] = {};
  bool loaded_[config::kMaxAuthKeyIds] = {};
};

//! What decoding one packet gave.
struct DecodeResult {
  Reason reason = Reason::kNone;  //!< kNone: `command` holds a valid command
  //! The packet's sequence count and function code as far as they could be read (for the
  //! acknowledgement of a refusal); function 0 when unread.
  std::uint16_t packet_sequence = 0;
  std::uint16_t key_id = 0;         //!< once the security header was read
  std::uint32_t auth_sequence = 0;  //!< once the security header was read
  std::uint8_t function_code = 0;
  std::uint8_t argument_index = 0;  //!< kNotFinite / kOutOfRange: which argument, from 0
};

//! Decodes and validates the space packet `bytes[0, size)`. On success records its anti-replay
//! number in `replay`; on any refusal nothing in `replay` changes and `command` is untouched.
DecodeResult decode_command(const std::uint8_t* bytes, std::size_t size, const KeyTable& keys,
                            auth::ReplayWindow& replay, Command& command);

//! Builds the authenticated packet of `command` (its function, key id, anti-replay number and
//! arguments) with `packet_sequence` and `time` into `out`; 0 when it does not fit or `key` is
//! null. The ground's half of the codec; arguments are written as given, unvalidated.
std::size_t encode_command(const Command& command, std::uint16_t packet_sequence,
                           const ccsds::CucTime& time, const std::uint8_t* key, std::uint8_t* out,
                           std::size_t capacity);

//! A command of `function` with every argument zeroed.
Command make_command(Function function);

}  // namespace rovernav::commanding
