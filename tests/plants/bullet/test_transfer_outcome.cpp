#include <gtest/gtest.h>

#include "plants/bullet/transfer_outcome.hpp"

namespace handover {
namespace {

// A 2 s trace: WAM2-CLOSE at 0.2 s, both hands on a 1 kg object from 0.4 s, WAM2's pads let go
// of it at 1.5 s, WAM2-OPEN at 1.8 s; WAM1's pads press with `wam1_force_N` from 1.5 s on.
Trace pulled_out_trace(double wam1_force_N) {
  Trace trace;
  std::vector<double> wam1_force, zeros, mass, friction, grip;
  for (int k = 0; k < 20; ++k) {
    TraceSample s;
    s.time_s = 0.1 * k;
    if (k >= 2 && k < 4) s.command = HandCommand::WAM2_CLOSE;
    if (k >= 18) s.command = HandCommand::WAM2_OPEN;
    s.mode = k < 4 ? GraspMode::empty : k < 15 ? GraspMode::both : GraspMode::empty;
    trace.samples.push_back(s);
    wam1_force.push_back(k < 15 ? 60.0 : wam1_force_N);
    zeros.push_back(0.0);
    mass.push_back(1.0);
    friction.push_back(0.8);
    grip.push_back(50.0);
  }
  trace.add_extra_column("wam1_normal_force_N", wam1_force);
  trace.add_extra_column("wam1_stuck_closed", zeros);
  trace.add_extra_column("object_mass_kg", mass);
  trace.add_extra_column("wam2_friction", friction);
  trace.add_extra_column("wam2_grip_force_N", grip);
  return trace;
}

TEST(TransferOutcome, AnObjectDrawnOutOfWam2sHandWhileWam1HoldsItIsStuckNotSlipped) {
  const TransferOutcome held = transfer_outcome(pulled_out_trace(65.0), 9.81, 1.0);
  EXPECT_FALSE(held.transferred);
  EXPECT_EQ(held.failure, "stuck") << held.cause;
  EXPECT_NE(held.cause.find("WAM1 kept the object"), std::string::npos) << held.cause;
  EXPECT_NE(held.cause.find("65 N"), std::string::npos) << held.cause;

  // WAM1's pads off the object too: it slid out of WAM2's hand although mu F = 40 N >= 4.9 N.
  const TransferOutcome slid = transfer_outcome(pulled_out_trace(0.0), 9.81, 1.0);
  EXPECT_EQ(slid.failure, "slipped") << slid.cause;
  EXPECT_NE(slid.cause.find("40.0 N >= m g / 2 = 4.9 N"), std::string::npos) << slid.cause;
}

}  // namespace
}  // namespace handover
