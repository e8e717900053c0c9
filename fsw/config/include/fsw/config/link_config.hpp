#pragma once
// Capacities of the command and telemetry link: CCSDS space packets (fsw/ccsds), their COBS
// framing on byte links, and command authentication (fsw/auth).
#include <cstddef>
#include <cstdint>

#include "fsw/config/planning_config.hpp"

namespace rovernav::config {

// --- Space packets (CCSDS 133.0-B) -----------------------------------------------------------
constexpr std::size_t kMaxPacketBytes = 1024;     //!< bytes; whole packet, bounds every link buffer
constexpr std::size_t kPrimaryHeaderBytes = 6;    //!< bytes; fixed by CCSDS 133.0-B section 4.1.3
constexpr std::size_t kSecondaryHeaderBytes = 6;  //!< bytes; CUC time, 4 coarse + 2 fine
constexpr std::size_t kPacketCrcBytes = 2;  //!< bytes; CRC-16 trailer as PUS packet error control
//! bytes; the user data one packet can carry once its headers and CRC are paid for.
constexpr std::size_t kMaxUserDataBytes =
    kMaxPacketBytes - kPrimaryHeaderBytes - kSecondaryHeaderBytes - kPacketCrcBytes;
static_assert(kMaxPacketBytes <= 65536 + kPrimaryHeaderBytes,
              "the 16-bit packet data length field bounds a packet");
static_assert(kMaxUserDataBytes >= 256, "a packet must carry a useful payload");

// --- COBS framing on byte links ----------------------------------------------------------------
//! bytes; COBS worst case: one code byte per 254 data bytes, one more code, one 0x00 delimiter.
constexpr std::size_t kMaxFrameBytes = kMaxPacketBytes + kMaxPacketBytes / 254 + 2;

// --- Command authentication --------------------------------------------------------------------
constexpr std::size_t kMaxAuthKeyIds = 8;  //!< key ids; anti-replay slots, one per uplink key
constexpr std::size_t kAuthTagBytes = 16;  //!< bytes; HMAC-SHA-256 truncated to 128 bits
static_assert(kAuthTagBytes >= 16, "NIST SP 800-107 advises at least 128 bits of tag");

}  // namespace rovernav::config

namespace rovernav::config {

// --- Application process ids: one per packet kind ----------------------------------------------
constexpr std::uint16_t kApidCommand = 0x040;          //!< telecommands, every function code
constexpr std::uint16_t kApidAck = 0x041;              //!< command acknowledgements (PUS service 1)
constexpr std::uint16_t kApidHousekeeping = 0x042;     //!< periodic health and pose
constexpr std::uint16_t kApidNavigation = 0x043;       //!< one record per navigation iteration
constexpr std::uint16_t kApidEvent = 0x044;            //!< one event per packet
constexpr std::uint16_t kApidRangeMap = 0x045;         //!< range-map points on request, in chunks
constexpr std::uint16_t kApidObstacle = 0x046;         //!< one obstacle per packet on request
constexpr std::uint16_t kMinTelemetryApid = kApidAck;  //!< telemetry APIDs are contiguous
constexpr std::uint16_t kMaxTelemetryApid = kApidObstacle;

// --- Command ingest ----------------------------------------------------------------------------
//! commands; accepted commands waiting for the next stage boundary: a ground pass sends a
//! handful at once (goal, obstacles, mode), and the ingest takes at most a few per tick.
constexpr std::size_t kCommandQueueCapacity = 16;
//! bytes read from the link per tick; above a 115,200 baud UART's 116 bytes per 10 ms tick.
constexpr std::size_t kUplinkBytesPerTick = 256;
//! key bytes; HMAC keys as long as SHA-256's output (RFC 2104 section 3's recommended minimum).
constexpr std::size_t kAuthKeyBytes = 32;

// --- Telemetry output --------------------------------------------------------------------------
//! packets; whole-packet slots waiting for the link (each kMaxPacketBytes): a range-map chunk,
//! a navigation record, housekeeping and a burst of acknowledgements and events fit at once.
constexpr std::size_t kTelemetryQueueSlots = 12;
//! ticks between housekeeping packets: 1 s at the 100 Hz tick.
constexpr std::uint32_t kHousekeepingPeriodTicks = 100;
//! events turned into packets per tick; the event log holds the rest until the next tick.
constexpr std::size_t kEventPacketsPerTick = 2;
//! range-map points per chunk packet: 58 points of 17 bytes and the 10-byte chunk header fill
//! one packet's user data.
constexpr std::size_t kRangeMapPointsPerChunk = 58;

}  // namespace rovernav::config

namespace rovernav::config {

// --- Command argument ranges: each refuses what no rover in a sand pit or on a plain can mean ----
//! m; a traverse's world frame spans kilometres at most, and the planner's grid far less.
constexpr double kMaxCommandCoordinateM = 1000.0;
//! m; an obstacle ellipse's semi-axis: a crater rim or a rock row, not a continent.
constexpr double kMaxCommandSemiAxisM = 50.0;
//! rad; headings and tilts, one turn either side.
constexpr double kMaxCommandAngleRad = 6.283185307179586;
//! m^2 and rad^2; an initial variance: (10 m)^2, well past any surveyed start.
constexpr double kMaxCommandVarianceM2 = 100.0;
constexpr double kMaxCommandVarianceRad2 = 9.869604401089358;  //!< pi^2: heading unknown
//! per unit psi; Q's densities: 1 m^2 per radian of wheel rotation is already no odometry.
constexpr double kMaxCommandProcessNoise = 1.0;
//! m^2 / rad^2 per axis; R's variances: (1 m)^2 and 1 rad^2 are a vision that says nothing.
constexpr double kMaxCommandMeasurementVariance = 1.0;
//! sqrt(rad); the gains of eq. (16) stay within an order of magnitude of the paper's.
constexpr double kMaxCommandGain = 100.0;
//! rad/m; a mean veer of 1 rad per metre would be a turn, not a drive.
constexpr double kMaxCommandVeerRadPerM = 1.0;
//! chi^2 with 3 degrees of freedom; 1000 is past any gate worth having.
constexpr double kMaxCommandGateChi2 = 1000.0;
//! m; the danger distance is within the cameras' useful range.
constexpr double kMaxCommandDangerDistanceM = 10.0;
//! agreeing sightings; no map holds more clusters than the extractor keeps.
constexpr std::uint32_t kMaxCommandMinSightings = 32;
//! standard deviations; the planner's own bound.
constexpr double kMaxCommandPoseMarginSigmas = kMaxPoseUncertaintySigmas;
//! pairs; R's reference count is at most a range map's points.
constexpr std::uint32_t kMaxCommandNoiseReferenceMatches = 16384;

}  // namespace rovernav::config
