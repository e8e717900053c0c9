// Instructions per propagation step and per vision update of the state estimator (section 3).
// Single-call sections count one call; "x1000" sections count 1000 calls (divide by 1000).
#include <cstdio>

#include "fsw/config/config.hpp"
#include "fsw/estimation/estimator.hpp"
#include "instr_section.hpp"

namespace {

using rovernav::estimation::Estimator;
using rovernav::estimation::VisionStatus;
using rovernav::geometry::Pose2;

constexpr double kForwardRad = rovernav::config::kForwardStepM / rovernav::config::kWheelRadiusM;
constexpr double kTurnRad = rovernav::config::kTurnStepRad * rovernav::config::kHalfWheelBaseM /
                            rovernav::config::kWheelRadiusM;

// Keeps the optimiser from dropping results.
volatile double g_sink = 0.0;

}  // namespace

int main() {
  static Estimator e;
  rovernav::estimation::FilterConfig c = rovernav::estimation::default_filter_config();
  c.p0_diag = rovernav::estimation::Vector3(1e-4, 1e-4, 1e-5);
  if (!e.configure(c)) {
    return 1;
  }
  e.propagate(kForwardRad, kForwardRad);  // leave the start's zeros behind
  {
    rovernav::bench::InstrSection s("estimation: propagate, 1 tick (1 substep)");
    e.propagate(0.02, 0.021);
  }
  {
    rovernav::bench::InstrSection s("estimation: propagate x1000 ticks");
    for (int i = 0; i < 1000; ++i) {
      e.propagate(0.02, 0.021);
    }
  }
  {
    rovernav::bench::InstrSection s("estimation: propagate, 20 cm drive (7 substeps)");
    e.propagate(kForwardRad, kForwardRad);
  }
  {
    rovernav::bench::InstrSection s("estimation: propagate, 10 deg turn in place");
    e.propagate(-kTurnRad, kTurnRad);
  }
  e.set_vision_reference();
  e.propagate(kForwardRad, kForwardRad);
  const Pose2 motion{rovernav::config::kForwardStepM, 0.002, 0.001};
  VisionStatus status = VisionStatus::kInvalidInput;
  {
    rovernav::bench::InstrSection s("estimation: update_vision, used");
    status = e.update_vision(motion).status;
  }
  if (status != VisionStatus::kUsed) {
    return 2;
  }
  {
    rovernav::bench::InstrSection s("estimation: update_vision x1000, used");
    for (int i = 0; i < 1000; ++i) {
      g_sink = g_sink + e.update_vision(Pose2{0.001, 0.0, 0.0}).mahalanobis_sq;
    }
  }
  e.propagate(kForwardRad, kForwardRad);
  {
    rovernav::bench::InstrSection s("estimation: update_vision, rejected");
    status = e.update_vision(Pose2{2.0, 1.0, 0.5}).status;
  }
  if (status != VisionStatus::kRejected) {
    return 3;
  }
  std::printf(
      "estimation: vision used %u, rejected %u, substeps %u; x1000 sections: divide by "
      "1000\n",
      e.counters().vision_used, e.counters().vision_rejected, e.counters().substeps);
  return 0;
}
