// The phase controller's settings: its rate and latency, the lines that
// trigger its phases, and the timing and strength of the closing and holding.
// A scenario's [control] section.
#pragma once

namespace ndacatch {

struct ControlSettings {
  double rate_hz = 1000.0;
  int latency_ticks = 1;          // frame -> command
  double x1 = 0.33, x2 = 0.15;    // lines 1 and 2 (m); line 3 is the planner's x_c
  double preshape_open_deg = 12.0;  // the pre-shape opens joints 2 and 3 this much from theta_goal
  double close_lead = 0.015;      // s: start closing this long before the predicted arrival (tuned: 10 ms caught 94.8 %, 15 ms 98.0 % of lateral.toml in predictive mode)
  double squeeze_deg = 10.0;      // holding: joints 2 and 3 beyond theta_goal
  double squeeze_delay = 0.0;     // s after the predicted arrival before squeezing
  double hold_time = 0.5;         // s after first contact that "caught" is judged on
  // Arm mode: at the line-2 decision, a ball whose predicted crossing lies
  // farther than this from every candidate the hand can reach from the arm's
  // limits is out of reach (the hand does not try).
  double reach_tolerance = 0.006;  // m

  // Catching levers beyond the seed (predictive and arm modes only: paper
  // mode stays the seed's strategy; docs/catching.md). All off by default. Closing starts close_sigma standard deviations of the
  // predicted arrival time earlier than close_lead alone says.
  double close_sigma = 0.0;
  // Keep re-aiming (candidate and arrival time) from the latest prediction
  // while the fingers close, until the squeeze.
  bool replan_while_closing = false;
  // Grasp choice with a margin: among the candidates within grasp_margin
  // standard deviations of the predicted crossing (and never nearer than the
  // nearest candidate), the one with the highest sigma. 0: the nearest.
  double grasp_margin = 0.0;
  // Finger impedance from catch_impedance_delay after the closing starts on:
  // the fingers' servo bandwidth (Hz) and damping ratio, a softer, more damped
  // finger for the impact and the hold. 0: the servo's own. Arm mode, and
  // predictive mode too with catch_impedance_in_predictive (the fixed hand
  // catches fewer with it: docs/catching.md).
  double catch_bandwidth_hz = 0.0;
  double catch_damping_ratio = 1.0;
  double catch_impedance_delay = 0.0;  // s
  // With the soft catch (where the impedance applies): how far past
  // theta_goal joints 2 and 3 squeeze (deg; 0: squeeze_deg). A soft loop
  // driven 10 deg into the ball walks it out of the grasp over a second
  // (docs/catching.md).
  double catch_squeeze_deg = 0.0;
  bool catch_impedance_in_predictive = false;
  // Arm mode: the arm carries the grasp so that the ball meets it this far
  // (m, world y and z) from the grasp's centre. 0: on the centre.
  double arm_aim_offset_y = 0.0, arm_aim_offset_z = 0.0;
};

}  // namespace ndacatch
