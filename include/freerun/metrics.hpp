#pragma once
// ITTC manoeuvring metrics (ITTC 2002, 7.5-04-02-01; physics.md section 7), extracted
// from a trajectory whoever produced it (reduced model, CFD, experiment).
//
// Turning circle, measured from the execute point p0 and heading psi0, as multiples of L:
//   advance_L            distance along the original course when the heading has changed 90 deg
//   transfer_L           distance normal to it, towards the turn, at 90 deg
//   tactical_diameter_L  transfer at 180 deg
//   turning_radius_L     steady turning radius: least-squares circle through the path over
//                        the last full 360 deg of heading change (or from 180 deg on if the
//                        run is shorter than 540 deg)
//   radius_at_180_L      the seed's "turning radius at 180 deg": radius of curvature of the
//                        path (V / course rate) when the heading has changed 180 deg
// Zig-zag a/b: reversals where the heading (pitch) change first reaches +-b;
//   time_to_execute_s    execute to first reversal (ITTC "initial turning time")
//   overshoot1_deg/2     largest heading (pitch) change beyond b after reversal 1 and 2
//   period_s             first to third reversal (one full cycle of the rudder)
// Straight line: mean speed, rpm, thrust and plane angles over the last quarter of the run.
// Crossings are found by cubic Hermite interpolation between samples.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "freerun/manoeuvre.hpp"
#include "freerun/trajectory.hpp"

namespace freerun {

struct MetricsRequest {
  ManoeuvreType type = ManoeuvreType::straight_line;
  double execute_time = 0.0;
  int direction = 1;            ///< turn/first zig-zag side: -1 port (or dive), +1 starboard (rise)
  double zigzag_change = 0.0;   ///< b, rad
  double reference_length = 1.0;
  double initial_speed = 0.0;
};

MetricsRequest metrics_request(const Manoeuvre& m, double reference_length);

/// Metrics as JSON; keys carry their units (`advance_L`, `overshoot1_deg`, ...). A metric
/// the run is too short for is null, with a note in "missing".
nlohmann::json compute_metrics(const Trajectory& tr, const MetricsRequest& req);

/// A fixed-width table of the metrics of several runs, one column per run.
std::string metrics_table(const std::vector<std::string>& names,
                          const std::vector<nlohmann::json>& metrics);

/// Algebraic-then-geometric least-squares circle through points (x, y): centre, radius.
struct Circle {
  double xc = 0, yc = 0, R = 0, rms = 0;
};
Circle fit_circle(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace freerun
