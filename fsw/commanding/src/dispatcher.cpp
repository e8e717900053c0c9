#include "fsw/commanding/dispatcher.hpp"

#include "platform/critical_section.hpp"
#include "platform/time.hpp"

namespace rovernav::commanding {
namespace {
using platform::Severity;
using telemetry::AckOutcome;

//! Slots the map's chunks leave free for acknowledgements, events and records.
constexpr std::size_t kSlotsKeptFromMap = 4;
static_assert(config::kTelemetryQueueSlots > kSlotsKeptFromMap, "a map chunk needs a slot");

estimation::FilterConfig tuned(const estimation::FilterConfig& now, const FilterArgs& f) {
  estimation::FilterConfig c = now;
  c.q_per_psi = estimation::Vector3(f.q_per_psi[0], f.q_per_psi[1], f.q_per_psi[2]);
  c.turn_noise_separate = f.turn_noise_separate;
  c.q_turn_per_psi =
      estimation::Vector3(f.q_turn_per_psi[0], f.q_turn_per_psi[1], f.q_turn_per_psi[2]);
  c.r_spec = f.r_from_gains ? estimation::MeasurementNoiseSpec::kGains
                            : estimation::MeasurementNoiseSpec::kVariances;
  c.r_diag = estimation::Vector3(f.r_diag[0], f.r_diag[1], f.r_diag[2]);
  c.gains = estimation::Vector3(f.gains[0], f.gains[1], f.gains[2]);
  c.drive_slip = f.drive_slip;
  c.turn_slip = f.turn_slip;
  c.veer_rad_per_m = f.veer_rad_per_m;
  c.gate_enabled = f.gate_enabled;
  c.gate_chi2 = f.gate_chi2;
  return c;
}

}  // namespace

bool CommandDispatcher::connect(const DispatcherPorts& ports) {
  connected_ = ports.sequencer != nullptr && ports.guidance != nullptr &&
               ports.estimator != nullptr && ports.localiser != nullptr &&
               ports.range_map != nullptr && ports.registration != nullptr &&
               ports.ingest != nullptr && ports.queue != nullptr && ports.telemetry != nullptr;
  ports_ = connected_ ? ports : DispatcherPorts{};
  stats_ = DispatchStats{};
  records_seen_ = connected_ ? ports_.sequencer->records() : 0U;
  map_requested_ = false;
  map_streaming_ = false;
  map_ = nullptr;
  was_idle_ = true;
  housekeeping_due_ = false;
  if (connected_) {
    publish_snapshot();  // housekeeping before the first background step reports the boot state
  }
  return connected_;
}

bool CommandDispatcher::step() {
  if (!connected_) {
    return false;
  }
  execute_pending();
  bool more = false;
  navigation::Sequencer& sequencer = *ports_.sequencer;
  if (map_streaming_ && sequencer.phase() == navigation::Phase::kAcquire) {
    // The rover stands until the map is out: the next pair would be mapped over it.
    more = send_map_chunks();
  } else {
    more = sequencer.step();
    if (sequencer.records() != records_seen_) {  // a new record, or a new mission's reset
      records_seen_ = sequencer.records();
      if (records_seen_ > 0U) {
        report_record();
      }
    }
    if (map_streaming_) {
      (void)send_map_chunks();
    }
  }
  publish_snapshot();
  return more || ports_.queue->size() > 0U;
}

void CommandDispatcher::execute_pending() {
  if (ports_.ingest->take_stop()) {
    ports_.sequencer->request_stop();
  }
  Command command{};
  for (std::size_t n = 0; n < config::kCommandQueueCapacity && ports_.queue->pop(&command); ++n) {
    const Reason reason = execute(command);
    if (reason == Reason::kNone) {
      ++stats_.completed;
      acknowledge(ports_.telemetry, command, AckOutcome::kCompleted, Reason::kNone);
      events::raise(kEventCommandCompleted, Severity::kInfo,
                    static_cast<std::int32_t>(command.function),
                    static_cast<std::int32_t>(command.packet_sequence));
    } else {
      ++stats_.failed;
      acknowledge(ports_.telemetry, command, AckOutcome::kFailed, reason);
      events::raise(kEventCommandFailed, Severity::kWarning,
                    static_cast<std::int32_t>(command.function), static_cast<std::int32_t>(reason));
    }
  }
}

Reason CommandDispatcher::execute(const Command& c) {
  // The mode may have changed since the ingest accepted the command.
  const Reason mode = mode_check(c, *ports_.sequencer, *ports_.guidance);
  if (mode != Reason::kNone) {
    return mode;
  }
  const double* v = c.values;
  bool ok = true;
  switch (c.function) {
    case Function::kNoOp:
    case Function::kStop:  // acted on by the ingest
      break;
    case Function::kSetGoal:
      ok = ports_.guidance->set_goal(v[0], v[1]);
      break;
    case Function::kAddObstacle:
      ok = ports_.guidance->add_obstacle(
          planning::Obstacle{c.obstacle_kind == 0U ? planning::ObstacleKind::kCylinder
                                                   : planning::ObstacleKind::kEllipse,
                             v[0], v[1], v[2], c.obstacle_kind == 0U ? v[2] : v[3], v[4]},
          ports_.estimator->state());
      break;
    case Function::kClearObstacles:
      ports_.guidance->clear_obstacles();
      break;
    case Function::kListObstacles:
      list_obstacles();
      break;
    case Function::kSetMode:
      if (c.mode == static_cast<std::uint8_t>(guidance::Mode::kIdle)) {
        ports_.sequencer->request_stop();  // the step under way finishes first
      } else {
        ok = ports_.sequencer->start(static_cast<guidance::Mode>(c.mode), c.count);
      }
      housekeeping_due_ = true;
      break;
    case Function::kSetFilter:
      ok = ports_.estimator->retune(tuned(ports_.estimator->config(), c.filter)) &&
           ports_.registration->set_noise_reference_matches(c.filter.noise_reference_matches);
      break;
    case Function::kSetRangeMap:
      ok = ports_.range_map->set_refinement(c.level_px, v[0]);
      break;
    case Function::kSetLandmarks:
      ok = ports_.localiser->set_min_sightings(c.count);
      break;
    case Function::kSetPoseMargin:
      ok = ports_.guidance->set_pose_margin(c.values[0]);
      break;
    case Function::kRequestRangeMap:
      map_requested_ = true;
      break;
    case Function::kSetPose:
      ok = ports_.estimator->reset_pose(geometry::Pose2{v[0], v[1], v[2]},
                                        estimation::Vector3(v[3], v[4], v[5]));
      break;
    case Function::kSetWorkspace:
      ok = ports_.guidance->set_workspace(planning::Workspace{v[0], v[1], v[2], v[3]});
      break;
    case Function::kAddLandmark:
      ok = ports_.localiser->add_landmark(localisation::Landmark{v[0], v[1], v[2]});
      break;
    case Function::kAddLineLandmark:
      ok = ports_.localiser->add_line_landmark(
          localisation::LineLandmark{v[0], v[1], v[2], v[3], v[4]});
      break;
    case Function::kClearLandmarks:
      ports_.localiser->clear_landmarks();
      break;
    case Function::kClearSafeMode:
      ok = ports_.sequencer->clear_safe_mode();
      housekeeping_due_ = true;
      break;
  }
  return ok ? Reason::kNone : Reason::kRefused;
}

void CommandDispatcher::report_record() {
  const navigation::IterationRecord& r = ports_.sequencer->last_record();
  telemetry::NavigationRecord p{};
  p.board_time_ns = r.time_ns;
  p.iteration = r.iteration;
  p.filtered_x_m = r.filtered.x_m;
  p.filtered_y_m = r.filtered.y_m;
  p.filtered_theta_rad = r.filtered.theta_rad;
  p.p_xx_m2 = r.p_xx_m2;
  p.p_yy_m2 = r.p_yy_m2;
  p.p_tt_rad2 = r.p_tt_rad2;
  p.dead_reckoned_x_m = r.dead_reckoned.x_m;
  p.dead_reckoned_y_m = r.dead_reckoned.y_m;
  p.dead_reckoned_theta_rad = r.dead_reckoned.theta_rad;
  p.vision = static_cast<std::uint8_t>(r.vision);
  p.failure = static_cast<std::uint8_t>(r.failure);
  p.motion_measured = r.motion_measured ? 1U : 0U;
  p.level_px = r.level_px;
  p.vision_dx_m = r.vision_motion.x_m;
  p.vision_dy_m = r.vision_motion.y_m;
  p.vision_dtheta_rad = r.vision_motion.theta_rad;
  p.wheel_dx_m = r.wheel_motion.x_m;
  p.wheel_dy_m = r.wheel_motion.y_m;
  p.wheel_dtheta_rad = r.wheel_motion.theta_rad;
  p.reference_iteration = r.reference_iteration;
  p.range_points = r.range_points;
  p.icp_iterations = r.icp_iterations;
  p.icp_matched_fraction = r.icp_matched_fraction;
  p.icp_mu_m = r.icp_mu_m;
  p.icp_matches = r.icp_matches;
  p.vision_noise_scale = r.vision_noise_scale;
  p.mahalanobis_sq = r.mahalanobis_sq;
  p.landmark_fixes = r.landmark_fixes;
  p.relocalised = r.relocalised ? 1U : 0U;
  p.step = static_cast<std::uint8_t>(r.step);
  p.range_map_ns = r.costs[navigation::Stage::kRangeMap];
  p.registration_ns = r.costs[navigation::Stage::kRegistration];
  p.filter_ns = r.costs[navigation::Stage::kFilter];
  p.planning_ns = r.costs[navigation::Stage::kPlanning];
  if (ports_.telemetry->send(telemetry::PacketClass::kNavigation, config::kApidNavigation, p)) {
    ++stats_.records_sent;
  }
  if (map_requested_ && !map_streaming_) {
    map_ = ports_.sequencer->latest_map();
    if (map_ != nullptr) {
      map_requested_ = false;
      map_streaming_ = true;
      map_iteration_ = r.iteration;
      map_next_point_ = 0;
    }
  }
}

bool CommandDispatcher::send_map_chunks() {
  const std::size_t total = map_->size();
  while (map_next_point_ < total && ports_.telemetry->free_slots() > kSlotsKeptFromMap) {
    const std::size_t count = (total - map_next_point_ < config::kRangeMapPointsPerChunk)
                                  ? total - map_next_point_
                                  : config::kRangeMapPointsPerChunk;
    std::uint8_t user[telemetry::kRangeMapChunkBytes];
    ccsds::WireWriter out(user, sizeof user);
    telemetry::encode(
        telemetry::RangeMapChunkHeader{map_iteration_, static_cast<std::uint16_t>(total),
                                       static_cast<std::uint16_t>(map_next_point_),
                                       static_cast<std::uint8_t>(count), 0},
        out);
    for (std::size_t i = 0; i < count; ++i) {
      const rangemap::RangePoint& q = map_->at(map_next_point_ + i);
      telemetry::encode(
          telemetry::RangeMapPoint{q.x.raw(), q.y.raw(), q.z.raw(), q.xr.raw(), q.yr.raw(),
                                   q.score_q15, static_cast<std::uint16_t>(q.xl_px),
                                   static_cast<std::uint16_t>(q.yl_px),
                                   static_cast<std::uint8_t>(q.level_px)},
          out);
    }
    if (!ports_.telemetry->push(telemetry::PacketClass::kRangeMap, config::kApidRangeMap, user,
                                out.written())) {
      break;
    }
    map_next_point_ += count;
    ++stats_.map_chunks_sent;
  }
  if (map_next_point_ >= total) {
    map_streaming_ = false;
    map_ = nullptr;
    return true;
  }
  return false;  // wait for the link to drain the queue
}

void CommandDispatcher::list_obstacles() {
  const planning::ObstacleMap& held = ports_.guidance->obstacles();
  for (std::size_t i = 0; i < held.size(); ++i) {
    const planning::Obstacle& o = held.at(i);
    telemetry::ObstaclePacket p{static_cast<std::uint8_t>(i),
                                static_cast<std::uint8_t>(held.size()),
                                static_cast<std::uint8_t>(o.kind),
                                0,
                                o.x_m,
                                o.y_m,
                                o.a_m,
                                o.b_m,
                                o.tilt_rad};
    (void)ports_.telemetry->send(telemetry::PacketClass::kObstacle, config::kApidObstacle, p);
  }
}

void CommandDispatcher::publish_snapshot() {
  const navigation::Sequencer& s = *ports_.sequencer;
  const navigation::NavigationStats& n = s.stats();
  const localisation::LocaliserStats& l = ports_.localiser->stats();
  const estimation::Matrix3& p = ports_.estimator->covariance();
  const geometry::Pose2 filtered = ports_.estimator->state();
  const geometry::Pose2 dr = ports_.estimator->dead_reckoning();
  telemetry::Housekeeping h{};
  h.mode =
      static_cast<std::uint8_t>(s.finished() ? guidance::Mode::kIdle : ports_.guidance->mode());
  h.phase = static_cast<std::uint8_t>(s.phase());
  h.step = static_cast<std::uint8_t>(
      s.phase() == navigation::Phase::kMoving ? s.last_record().step : motion::StepKind::kNone);
  h.goal_reached = s.goal_reached() ? 1U : 0U;
  h.safe_mode = s.safe_mode() ? 1U : 0U;
  h.safe_mode_fault = static_cast<std::uint8_t>(s.safe_mode_reason());
  h.iteration = s.iteration();
  h.records = s.records();
  h.filtered_x_m = filtered.x_m;
  h.filtered_y_m = filtered.y_m;
  h.filtered_theta_rad = filtered.theta_rad;
  h.dead_reckoned_x_m = dr.x_m;
  h.dead_reckoned_y_m = dr.y_m;
  h.dead_reckoned_theta_rad = dr.theta_rad;
  h.p_xx_m2 = p(0, 0);
  h.p_xy_m2 = p(0, 1);
  h.p_xt_m_rad = p(0, 2);
  h.p_yy_m2 = p(1, 1);
  h.p_yt_m_rad = p(1, 2);
  h.p_tt_rad2 = p(2, 2);
  h.vision_used = n.vision_used;
  h.vision_rejected = n.vision_rejected;
  using F = navigation::VisionFailure;
  h.vision_failed_acquire = n.vision_failed[static_cast<std::size_t>(F::kAcquire)];
  h.vision_failed_range_map = n.vision_failed[static_cast<std::size_t>(F::kRangeMap)];
  h.vision_failed_thin_map = n.vision_failed[static_cast<std::size_t>(F::kThinMap)];
  h.vision_failed_registration = n.vision_failed[static_cast<std::size_t>(F::kRegistration)];
  h.vision_failed_implausible = n.vision_failed[static_cast<std::size_t>(F::kImplausible)];
  h.turns_left = n.turns_left;
  h.turns_right = n.turns_right;
  h.forwards = n.forwards;
  h.steps_stalled = n.steps_stalled;
  h.landmark_fixes = l.landmark_fixes;
  h.landmark_rejected = l.landmark_rejected;
  h.landmark_inconsistent = l.landmark_inconsistent;
  h.landmark_lone_far = l.landmark_lone_far;
  h.landmark_lone_unseen = l.landmark_lone_unseen;
  h.line_fixes = l.line_fixes;
  h.line_rejected = l.line_rejected;
  h.lost_wall_maps = l.lost_wall_maps;
  h.relocalisations = l.relocalisations;
  h.commands_completed = stats_.completed;
  h.commands_failed = stats_.failed;
  const bool idle = s.finished();
  const platform::CriticalSection lock;
  snapshot_ = h;
  if (idle && !was_idle_) {
    housekeeping_due_ = true;  // the mission ended: its final counts go down now
  }
  was_idle_ = idle;
}

telemetry::Housekeeping CommandDispatcher::snapshot() const {
  const platform::CriticalSection lock;
  return snapshot_;
}

bool CommandDispatcher::take_housekeeping_due() {
  const platform::CriticalSection lock;
  const bool due = housekeeping_due_;
  housekeeping_due_ = false;
  return due;
}

bool Housekeeper::connect(const HousekeeperPorts& ports) {
  connected_ = ports.dispatcher != nullptr && ports.ingest != nullptr &&
               ports.scheduler != nullptr && ports.telemetry != nullptr &&
               ports.downlink != nullptr;
  ports_ = connected_ ? ports : HousekeeperPorts{};
  return connected_;
}

void Housekeeper::run(std::uint32_t tick) {
  if (!connected_) {
    return;
  }
  const bool due = ports_.dispatcher->take_housekeeping_due();
  if (!due && tick % config::kHousekeepingPeriodTicks != 0U) {
    return;
  }
  telemetry::Housekeeping h = ports_.dispatcher->snapshot();
  h.board_time_ns = platform::monotonic_ns();
  const sched::SchedulerStats& s = ports_.scheduler->stats();
  h.ticks = s.ticks;
  h.slipped_ticks = s.slipped_ticks;
  h.tick_overruns = s.tick_overruns;
  h.background_steps = s.background_steps;
  const IngestStats& in = ports_.ingest->stats();
  h.commands_accepted = in.accepted;
  h.commands_rejected = in.rejected;
  h.commands_completed += in.stops;
  h.frames_bad = in.frames_bad;
  const telemetry::QueueStats q = ports_.telemetry->stats();
  for (std::uint32_t d : q.dropped) {
    h.telemetry_dropped += d;
  }
  h.telemetry_dropped += q.refused;
  h.events_lost = ports_.downlink->events_lost();
  (void)ports_.telemetry->send(telemetry::PacketClass::kHousekeeping, config::kApidHousekeeping, h);
}

}  // namespace rovernav::commanding
