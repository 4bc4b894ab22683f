#include "freerun/metrics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <optional>
#include <sstream>

#include "freerun/units.hpp"

namespace freerun {

MetricsRequest metrics_request(const Manoeuvre& m, double L) {
  MetricsRequest r;
  r.type = m.type;
  r.execute_time = m.execute_time;
  r.reference_length = L;
  r.initial_speed = m.initial_speed;
  if (m.type == ManoeuvreType::turning_circle) r.direction = m.rudder < 0 ? -1 : 1;
  if (m.type == ManoeuvreType::zigzag || m.type == ManoeuvreType::vertical_zigzag) {
    r.direction = m.first_sign;
    r.zigzag_change = m.zigzag_change;
  }
  return r;
}

Circle fit_circle(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  Circle c;
  if (n < 3) return c;
  // Kasa: x^2 + y^2 + D x + E y + F = 0, linear least squares
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd b(n);
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) mx += x[i] / n, my += y[i] / n;
  for (std::size_t i = 0; i < n; ++i) {
    const double X = x[i] - mx, Y = y[i] - my;
    A(i, 0) = X;
    A(i, 1) = Y;
    A(i, 2) = 1;
    b(i) = -(X * X + Y * Y);
  }
  Eigen::Vector3d s = A.colPivHouseholderQr().solve(b);
  double xc = -s(0) / 2, yc = -s(1) / 2, R = std::sqrt(std::max(0.0, xc * xc + yc * yc - s(2)));
  // Gauss-Newton on the geometric distances
  for (int it = 0; it < 20; ++it) {
    Eigen::MatrixXd Jm(n, 3);
    Eigen::VectorXd res(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = x[i] - mx - xc, dy = y[i] - my - yc, d = std::hypot(dx, dy);
      res(i) = d - R;
      Jm(i, 0) = -dx / d;
      Jm(i, 1) = -dy / d;
      Jm(i, 2) = -1;
    }
    Eigen::Vector3d step = Jm.colPivHouseholderQr().solve(-res);
    xc += step(0);
    yc += step(1);
    R += step(2);
    if (step.norm() < 1e-12 * (1 + R)) break;
  }
  double ss = 0;
  for (std::size_t i = 0; i < n; ++i) ss += std::pow(std::hypot(x[i] - mx - xc, y[i] - my - yc) - R, 2);
  c.xc = xc + mx;
  c.yc = yc + my;
  c.R = R;
  c.rms = std::sqrt(ss / n);
  return c;
}

namespace {

// Time derivatives of x, y, psi, theta at the samples: from the velocities when the
// producer wrote them, else by finite differences.
struct Derivatives {
  std::vector<double> x, y, psi, theta;
};

Derivatives derivatives(const std::vector<TrajectorySample>& s) {
  const std::size_t n = s.size();
  Derivatives d;
  d.x.resize(n);
  d.y.resize(n);
  d.psi.resize(n);
  d.theta.resize(n);
  bool have_nu = true;
  for (const auto& x : s) have_nu = have_nu && x.nu.head<3>().norm() > 0;
  auto fd = [&](std::size_t i, const std::function<double(const TrajectorySample&)>& f) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(n - 1, i + 1);
    return (f(s[b]) - f(s[a])) / (s[b].t - s[a].t);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (have_nu) {
      const Vec3 pd = rotation_NB(s[i].euler) * s[i].nu.head<3>();
      const Vec3 ed = euler_rates(s[i].euler, s[i].nu.tail<3>());
      d.x[i] = pd.x();
      d.y[i] = pd.y();
      d.psi[i] = ed.z();
      d.theta[i] = ed.y();
    } else {
      d.x[i] = fd(i, [](const auto& q) { return q.p_N.x(); });
      d.y[i] = fd(i, [](const auto& q) { return q.p_N.y(); });
      d.psi[i] = fd(i, [](const auto& q) { return q.euler.psi; });
      d.theta[i] = fd(i, [](const auto& q) { return q.euler.theta; });
    }
  }
  return d;
}

double hermite(double t0, double t1, double y0, double y1, double d0, double d1, double t) {
  const double h = t1 - t0, s = (t - t0) / h;
  return (1 + 2 * s) * (1 - s) * (1 - s) * y0 + s * (1 - s) * (1 - s) * h * d0 +
         s * s * (3 - 2 * s) * y1 + s * s * (s - 1) * h * d1;
}

struct Crossing {
  double t = 0;
  std::size_t i = 0;  // interval [i, i+1]
  double x = 0, y = 0;
};

// First upward crossing of g(sample) = 0 after index `from`, where g is a linear function
// of the interpolated value v (psi or theta): g = sign * (v - v0) - target.
std::optional<Crossing> find_crossing(const std::vector<TrajectorySample>& s, const Derivatives& d,
                                      std::size_t from, bool use_theta, int sign, double v0,
                                      double target) {
  auto val = [&](std::size_t i) { return use_theta ? s[i].euler.theta : s[i].euler.psi; };
  auto der = [&](std::size_t i) { return use_theta ? d.theta[i] : d.psi[i]; };
  for (std::size_t i = from; i + 1 < s.size(); ++i) {
    const double g0 = sign * (val(i) - v0) - target, g1 = sign * (val(i + 1) - v0) - target;
    if (g0 < 0 && g1 >= 0) {
      double a = s[i].t, b = s[i + 1].t;
      auto g = [&](double t) {
        return sign * (hermite(s[i].t, s[i + 1].t, val(i), val(i + 1), der(i), der(i + 1), t) - v0) - target;
      };
      for (int k = 0; k < 100; ++k) {
        const double m = 0.5 * (a + b);
        (g(m) < 0 ? a : b) = m;
      }
      Crossing c;
      c.t = 0.5 * (a + b);
      c.i = i;
      c.x = hermite(s[i].t, s[i + 1].t, s[i].p_N.x(), s[i + 1].p_N.x(), d.x[i], d.x[i + 1], c.t);
      c.y = hermite(s[i].t, s[i + 1].t, s[i].p_N.y(), s[i + 1].p_N.y(), d.y[i], d.y[i + 1], c.t);
      return c;
    }
  }
  return std::nullopt;
}

std::size_t index_at(const std::vector<TrajectorySample>& s, double t) {
  std::size_t i = 0;
  while (i + 1 < s.size() && s[i + 1].t <= t) ++i;
  return i;
}

// Value of a sample quantity interpolated linearly at time t.
double at_time(const std::vector<TrajectorySample>& s, double t,
               const std::function<double(const TrajectorySample&)>& f) {
  const std::size_t i = index_at(s, t);
  if (i + 1 >= s.size()) return f(s.back());
  const double w = (t - s[i].t) / (s[i + 1].t - s[i].t);
  return (1 - w) * f(s[i]) + w * f(s[i + 1]);
}

nlohmann::json null_or(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json compute_metrics(const Trajectory& tr, const MetricsRequest& req) {
  nlohmann::json out;
  const auto& s = tr.samples;
  out["type"] = std::string(manoeuvre_type_name(req.type));
  std::vector<std::string> missing;
  if (s.size() < 3) {
    out["missing"] = {"trajectory has fewer than 3 samples"};
    return out;
  }
  const double L = req.reference_length;
  const Derivatives d = derivatives(s);
  const std::size_t i0 = index_at(s, req.execute_time);
  // state at execute, interpolated
  const double te = req.execute_time;
  const Vec3 p0(at_time(s, te, [](const TrajectorySample& q) { return q.p_N.x(); }),
                at_time(s, te, [](const TrajectorySample& q) { return q.p_N.y(); }),
                at_time(s, te, [](const TrajectorySample& q) { return q.p_N.z(); }));
  const double psi0 = at_time(s, te, [](const TrajectorySample& q) { return q.euler.psi; });
  const double theta0 = at_time(s, te, [](const TrajectorySample& q) { return q.euler.theta; });
  const double U0 = at_time(s, te, [](const TrajectorySample& q) { return q.nu.head<3>().norm(); });
  out["approach_speed_mps"] = U0;

  // depth and pitch keeping after execute (every manoeuvre)
  double dz = 0, dth = 0, droll = 0;
  for (std::size_t i = i0; i < s.size(); ++i) {
    dz = std::max(dz, std::abs(s[i].p_N.z() - p0.z()));
    dth = std::max(dth, std::abs(s[i].euler.theta - theta0));
    droll = std::max(droll, std::abs(s[i].euler.phi));
  }
  out["max_depth_change_m"] = dz;
  out["max_pitch_change_deg"] = to_deg(dth);
  out["max_roll_deg"] = to_deg(droll);

  const Vec3 ahead(std::cos(psi0), std::sin(psi0), 0);
  const Vec3 side = req.direction * Vec3(-std::sin(psi0), std::cos(psi0), 0);

  if (req.type == ManoeuvreType::turning_circle) {
    std::optional<double> adv, trn, tac, rad, r180, t90, t180;
    if (auto c = find_crossing(s, d, i0, false, req.direction, psi0, pi / 2)) {
      const Vec3 dp(c->x - p0.x(), c->y - p0.y(), 0);
      adv = dp.dot(ahead) / L;
      trn = dp.dot(side) / L;
      t90 = c->t - te;
    } else {
      missing.push_back("heading change of 90 deg not reached");
    }
    if (auto c = find_crossing(s, d, i0, false, req.direction, psi0, pi)) {
      const Vec3 dp(c->x - p0.x(), c->y - p0.y(), 0);
      tac = dp.dot(side) / L;
      t180 = c->t - te;
      // radius of curvature V / course rate at 180 deg, course rate by central differences
      auto course = [&](std::size_t i) { return std::atan2(d.y[i], d.x[i]); };
      const std::size_t i = c->i;
      if (i >= 1 && i + 2 < s.size()) {
        auto rate = [&](std::size_t k) {
          double dc = wrap_angle(course(k + 1) - course(k - 1));
          return dc / (s[k + 1].t - s[k - 1].t);
        };
        const double w = (c->t - s[i].t) / (s[i + 1].t - s[i].t);
        const double chi_dot = (1 - w) * rate(i) + w * rate(i + 1);
        const double V = std::hypot((1 - w) * d.x[i] + w * d.x[i + 1], (1 - w) * d.y[i] + w * d.y[i + 1]);
        r180 = V / std::abs(chi_dot) / L;
      }
    } else {
      missing.push_back("heading change of 180 deg not reached");
    }
    // steady turn: the last full 360 deg (or from 180 deg) of heading change
    const double total = req.direction * (s.back().euler.psi - psi0);
    double start_change = total >= 3 * pi ? total - 2 * pi : (total >= 1.5 * pi ? pi : -1);
    if (start_change > 0) {
      std::vector<double> xs, ys;
      double sumU = 0, sumr = 0, sumb = 0, sumphi = 0, sumth = 0, sumn = 0, sumT = 0;
      std::size_t n = 0;
      for (std::size_t i = i0; i < s.size(); ++i) {
        if (req.direction * (s[i].euler.psi - psi0) < start_change) continue;
        xs.push_back(s[i].p_N.x());
        ys.push_back(s[i].p_N.y());
        sumU += s[i].nu.head<3>().norm();
        sumr += s[i].nu(5);
        sumb += std::atan2(-s[i].nu(1), s[i].nu(0));
        sumphi += s[i].euler.phi;
        sumth += s[i].euler.theta;
        sumn += s[i].rps;
        sumT += s[i].thrust;
        ++n;
      }
      const Circle circ = fit_circle(xs, ys);
      rad = circ.R / L;
      out["turning_circle_fit_rms_L"] = circ.rms / L;
      out["steady_window_heading_change_deg"] = {to_deg(start_change), to_deg(total)};
      out["steady_speed_mps"] = sumU / n;
      out["steady_speed_ratio"] = sumU / n / U0;
      out["steady_yaw_rate_degps"] = to_deg(sumr / n);
      out["steady_drift_deg"] = to_deg(sumb / n);
      out["steady_roll_deg"] = to_deg(sumphi / n);
      out["steady_pitch_deg"] = to_deg(sumth / n);
      out["steady_rpm"] = sumn / n * 60.0;
      out["steady_thrust_N"] = sumT / n;
    } else {
      missing.push_back("steady turning radius needs at least 270 deg of heading change");
    }
    out["advance_L"] = null_or(adv);
    out["transfer_L"] = null_or(trn);
    out["tactical_diameter_L"] = null_or(tac);
    out["turning_radius_L"] = null_or(rad);
    out["radius_at_180_L"] = null_or(r180);
    out["time_to_90_s"] = null_or(t90);
    out["time_to_180_s"] = null_or(t180);
  } else if (req.type == ManoeuvreType::zigzag || req.type == ManoeuvreType::vertical_zigzag) {
    const bool vertical = req.type == ManoeuvreType::vertical_zigzag;
    const double v0 = vertical ? 0.0 : psi0;
    std::vector<double> rev;
    std::vector<std::size_t> rev_i;
    int sign = req.direction;
    std::size_t from = i0;
    while (auto c = find_crossing(s, d, from, vertical, sign, v0, req.zigzag_change)) {
      rev.push_back(c->t);
      rev_i.push_back(c->i + 1);
      from = c->i + 1;
      sign = -sign;
    }
    out["reversal_times_s"] = rev;
    std::optional<double> tte, os1, os2, per, ttc1;
    if (!rev.empty()) tte = rev[0] - te;
    // overshoot k: the largest change beyond b, on the side of swing k, between reversal
    // k and reversal k+1 (or the end)
    auto overshoot = [&](std::size_t k, std::optional<double>& t_peak) -> std::optional<double> {
      if (k >= rev.size()) return std::nullopt;
      const int sg = (k % 2 == 0) ? req.direction : -req.direction;
      const std::size_t a = rev_i[k], b = k + 1 < rev.size() ? rev_i[k + 1] : s.size();
      if (k + 1 >= rev.size()) {
        // the swing must have turned back to count as complete
        bool back = false;
        double best = -1e9;
        for (std::size_t i = a; i < b; ++i) {
          const double v = sg * ((vertical ? s[i].euler.theta : s[i].euler.psi) - v0);
          if (v > best) best = v;
          else if (v < best - 1e-9) back = true;
        }
        if (!back) return std::nullopt;
      }
      double best = -1e9;
      std::size_t ib = a;
      for (std::size_t i = a; i < b; ++i) {
        const double v = sg * ((vertical ? s[i].euler.theta : s[i].euler.psi) - v0);
        if (v > best) best = v, ib = i;
      }
      // refine the peak with a parabola through the neighbours
      if (ib > 0 && ib + 1 < s.size()) {
        auto f = [&](std::size_t i) { return sg * ((vertical ? s[i].euler.theta : s[i].euler.psi) - v0); };
        const double ym = f(ib - 1), y0 = f(ib), yp = f(ib + 1);
        const double den = ym - 2 * y0 + yp;
        if (den < 0) {
          const double off = 0.5 * (ym - yp) / den;
          best = y0 - 0.25 * (ym - yp) * off;
          t_peak = s[ib].t + off * (s[ib + 1].t - s[ib].t);
        } else {
          t_peak = s[ib].t;
        }
      }
      return best - req.zigzag_change;
    };
    std::optional<double> tp1, tp2;
    if (auto o = overshoot(0, tp1)) os1 = to_deg(*o);
    if (auto o = overshoot(1, tp2)) os2 = to_deg(*o);
    if (tp1 && !rev.empty()) ttc1 = *tp1 - rev[0];
    if (rev.size() >= 3) per = rev[2] - rev[0];
    if (rev.size() < 3) missing.push_back("fewer than 3 reversals: period not available");
    out["time_to_execute_s"] = null_or(tte);
    out["overshoot1_deg"] = null_or(os1);
    out["overshoot2_deg"] = null_or(os2);
    out["time_to_check1_s"] = null_or(ttc1);
    out["period_s"] = null_or(per);
    if (tte) out["time_to_execute_nondim"] = *tte * U0 / L;
    if (per) out["period_nondim"] = *per * U0 / L;
  } else {
    // straight line / scripted: last quarter of the run
    const double t_end = s.back().t, t_start = t_end - 0.25 * (t_end - te);
    double U = 0, n = 0, T = 0, ds = 0, z = 0, th = 0;
    std::size_t k = 0;
    for (const auto& x : s) {
      if (x.t < t_start) continue;
      U += x.nu.head<3>().norm();
      n += x.rps;
      T += x.thrust;
      ds += x.actual.delta_s;
      z += x.p_N.z() - p0.z();
      th += x.euler.theta;
      ++k;
    }
    out["speed_mps"] = U / k;
    out["rpm"] = n / k * 60.0;
    out["thrust_N"] = T / k;
    out["delta_s_mean_deg"] = to_deg(ds / k);
    out["depth_change_mean_m"] = z / k;
    out["pitch_mean_deg"] = to_deg(th / k);
  }
  if (!missing.empty()) out["missing"] = missing;
  return out;
}

std::string metrics_table(const std::vector<std::string>& names,
                          const std::vector<nlohmann::json>& metrics) {
  std::vector<std::string> keys;
  for (const auto& m : metrics)
    for (auto it = m.begin(); it != m.end(); ++it) {
      if (!it->is_number() && !it->is_null()) continue;
      if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) keys.push_back(it.key());
    }
  // the headline ITTC metrics first
  const std::vector<std::string> first = {"advance_L", "transfer_L", "tactical_diameter_L",
                                          "turning_radius_L", "radius_at_180_L", "overshoot1_deg",
                                          "overshoot2_deg", "time_to_execute_s", "period_s",
                                          "speed_mps", "rpm", "thrust_N"};
  std::stable_sort(keys.begin(), keys.end(), [&](const std::string& a, const std::string& b) {
    auto ia = std::find(first.begin(), first.end(), a), ib = std::find(first.begin(), first.end(), b);
    return ia < ib;
  });
  std::size_t w0 = 8;
  for (const auto& k : keys) w0 = std::max(w0, k.size());
  std::vector<std::size_t> w;
  for (const auto& n : names) w.push_back(std::max<std::size_t>(10, n.size()));
  std::ostringstream s;
  s << std::left << std::setw(w0) << "metric";
  for (std::size_t i = 0; i < names.size(); ++i) s << "  " << std::right << std::setw(w[i]) << names[i];
  s << "\n";
  for (const auto& k : keys) {
    s << std::left << std::setw(w0) << k;
    for (std::size_t i = 0; i < metrics.size(); ++i) {
      s << "  " << std::right << std::setw(w[i]);
      if (metrics[i].contains(k) && metrics[i][k].is_number()) {
        std::ostringstream v;
        v << std::fixed << std::setprecision(std::abs(metrics[i][k].get<double>()) >= 100 ? 1 : 3)
          << metrics[i][k].get<double>();
        s << v.str();
      } else {
        s << "-";
      }
    }
    s << "\n";
  }
  return s.str();
}

}  // namespace freerun
