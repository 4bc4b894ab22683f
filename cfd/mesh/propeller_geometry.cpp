#include "cfd/mesh/propeller_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "freerun/json_input.hpp"
#include "freerun/propulsion.hpp"
#include "freerun/units.hpp"

namespace freerun::cfd {
namespace {

std::string row_text(std::size_t i, double r) {
  return "row " + std::to_string(i) + ", r/R = " + format_number(r);
}

}  // namespace

PropellerDefinition parse_propeller_definition(const nlohmann::json& j, const std::string& file,
                                               Diagnostics& diag) {
  JsonObjectReader r(j, file, "", diag);
  PropellerDefinition p;
  p.file = file;
  const std::string tag = r.string("freerun");
  r.require(tag == "propeller", "freerun", "the file type \"propeller\"", "\"" + tag + "\"");
  p.name = r.string("name");
  p.blades = r.integer("blades");
  r.require(p.blades >= 2 && p.blades <= 12, "blades", "a blade count from 2 to 12",
            std::to_string(p.blades));
  p.diameter = r.quantity("diameter", Dimension::length);
  r.require(p.diameter > 0, "diameter_m", "a diameter > 0", format_number(p.diameter));
  p.rotation = r.choice("rotation", {"right", "left"}) == "left" ? Handedness::left : Handedness::right;

  auto hub = r.object("hub");
  p.hub.diameter_ratio = hub.number("diameter_ratio");
  hub.require(p.hub.diameter_ratio > 0 && p.hub.diameter_ratio < 1, "diameter_ratio",
              "a hub diameter ratio d_h/D in (0, 1)", format_number(p.hub.diameter_ratio));
  p.hub.upstream_length_over_D = hub.number("upstream_length_over_D");
  p.hub.downstream_length_over_D = hub.number("downstream_length_over_D");
  p.hub.cap_length_over_D = hub.number("cap_length_over_D");
  hub.require(p.hub.upstream_length_over_D > 0, "upstream_length_over_D", "a length > 0",
              format_number(p.hub.upstream_length_over_D));
  hub.require(p.hub.downstream_length_over_D > 0, "downstream_length_over_D", "a length > 0",
              format_number(p.hub.downstream_length_over_D));
  hub.require(p.hub.cap_length_over_D > 0 &&
                  p.hub.cap_length_over_D <= std::min(p.hub.upstream_length_over_D,
                                                      p.hub.downstream_length_over_D),
              "cap_length_over_D", "an end-cap length > 0 and not above either hub length",
              format_number(p.hub.cap_length_over_D));
  hub.finish();

  auto rows = r.object_array("blade");
  r.require(rows.size() >= 2, "blade", "a blade table of at least 2 rows",
            std::to_string(rows.size()) + " rows");
  std::optional<SectionForm> form;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    auto& row = rows[i];
    BladeStation s;
    s.r_over_R = row.number("r_over_R");
    s.chord_over_D = row.number("chord_over_D");
    s.pitch_over_D = row.number("pitch_over_D");
    s.skew = row.quantity("skew", Dimension::angle);
    s.rake_over_D = row.number("rake_over_D");
    const std::string name = row.choice("section", section_form_names());
    s.section.form = section_form_from_name(name).value_or(SectionForm::naca66_dtrc_a08);
    s.section.thickness = row.number("thickness_over_chord");
    if (s.section.form == SectionForm::naca66_dtrc_a08) {
      s.section.camber = row.number("camber_over_chord");
      row.require(std::abs(s.section.camber) < 0.2, "camber_over_chord",
                  "a camber f/c in (-0.2, 0.2) (" + row_text(i, s.r_over_R) + ")",
                  format_number(s.section.camber));
    } else {
      s.section.thickness_position = row.number("thickness_position_over_chord");
      row.require(s.section.thickness_position > 0 && s.section.thickness_position < 1,
                  "thickness_position_over_chord",
                  "a position of maximum thickness b/c in (0, 1) (" + row_text(i, s.r_over_R) + ")",
                  format_number(s.section.thickness_position));
    }
    const bool tip = s.r_over_R == 1.0;
    row.require(s.r_over_R > 0 && s.r_over_R <= 1, "r_over_R", "a radius r/R in (0, 1] (row " + std::to_string(i) + ")",
                format_number(s.r_over_R));
    if (i > 0)
      row.require(s.r_over_R > p.stations.back().r_over_R, "r_over_R",
                  "radii in increasing order: r/R above the previous row's " +
                      format_number(p.stations.back().r_over_R) + " (row " + std::to_string(i) + ")",
                  format_number(s.r_over_R));
    if (i + 1 == rows.size())
      row.require(tip, "r_over_R", "the last row at the tip, r/R = 1 (row " + std::to_string(i) + ")",
                  format_number(s.r_over_R));
    row.require(tip ? s.chord_over_D >= 0 : s.chord_over_D > 0, "chord_over_D",
                std::string(tip ? "a chord c/D >= 0 at the tip" : "a chord c/D > 0 inside the blade") + " (" +
                    row_text(i, s.r_over_R) + ")",
                format_number(s.chord_over_D));
    row.require(s.pitch_over_D > 0, "pitch_over_D",
                "a pitch P/D > 0 (" + row_text(i, s.r_over_R) + ")", format_number(s.pitch_over_D));
    row.require(std::abs(s.skew) < 80 * deg, "skew_deg",
                "a skew angle within +-80 deg (" + row_text(i, s.r_over_R) + ")",
                format_number(to_deg(s.skew)));
    row.require(std::abs(s.rake_over_D) < 1, "rake_over_D",
                "a rake/D within +-1 (" + row_text(i, s.r_over_R) + ")", format_number(s.rake_over_D));
    row.require(s.section.thickness > 0 && s.section.thickness < 0.5, "thickness_over_chord",
                "a thickness t/c in (0, 0.5) (" + row_text(i, s.r_over_R) + ")",
                format_number(s.section.thickness));
    if (form && row.has("section") && section_form_from_name(name))
      row.require(*form == s.section.form, "section",
                  "the section form of the blade's other rows, \"" + section_form_name(*form) +
                      "\" (one form per blade; " + row_text(i, s.r_over_R) + ")",
                  "\"" + name + "\"");
    if (!form && section_form_from_name(name)) form = s.section.form;
    row.finish();
    p.stations.push_back(s);
  }
  if (auto ow = r.optional_object("open_water")) {
    OpenWaterSeries o;
    o.J_min = ow->number("J_min");
    o.J_max = ow->number("J_max");
    ow->require(o.J_min >= 0, "J_min", "a smallest advance ratio >= 0", format_number(o.J_min));
    ow->require(o.J_max > o.J_min, "J_max", "a largest advance ratio above J_min = " + format_number(o.J_min),
                format_number(o.J_max));
    o.J = ow->number_array("J");
    ow->require(!o.J.empty(), "J", "at least one advance ratio", "an empty list");
    for (std::size_t i = 0; i < o.J.size(); ++i)
      ow->require(o.J[i] >= o.J_min && o.J[i] <= o.J_max, "J",
                  "advance ratios within the case's range [" + format_number(o.J_min) + ", " +
                      format_number(o.J_max) + "] (entry " + std::to_string(i) + ")",
                  format_number(o.J[i]));
    o.reynolds_07R = ow->number("reynolds_07R");
    ow->require(o.reynolds_07R > 0, "reynolds_07R", "a chord Reynolds number at 0.7 R > 0",
                format_number(o.reynolds_07R));
    ow->finish();
    p.open_water = o;
  }
  r.finish();
  return p;
}

PropellerDefinition read_propeller_definition(const std::string& file) {
  return load_checked(file, parse_propeller_definition);
}

nlohmann::json to_json(const PropellerDefinition& p) {
  nlohmann::json j;
  j["freerun"] = "propeller";
  j["name"] = p.name;
  j["blades"] = p.blades;
  j["diameter_m"] = p.diameter;
  j["rotation"] = p.rotation == Handedness::right ? "right" : "left";
  j["hub"] = {{"diameter_ratio", p.hub.diameter_ratio},
              {"upstream_length_over_D", p.hub.upstream_length_over_D},
              {"downstream_length_over_D", p.hub.downstream_length_over_D},
              {"cap_length_over_D", p.hub.cap_length_over_D}};
  j["blade"] = nlohmann::json::array();
  for (const auto& s : p.stations) {
    nlohmann::json row{{"r_over_R", s.r_over_R},       {"chord_over_D", s.chord_over_D},
                       {"pitch_over_D", s.pitch_over_D}, {"skew_deg", to_deg(s.skew)},
                       {"rake_over_D", s.rake_over_D},   {"section", section_form_name(s.section.form)},
                       {"thickness_over_chord", s.section.thickness}};
    if (s.section.form == SectionForm::naca66_dtrc_a08) row["camber_over_chord"] = s.section.camber;
    else row["thickness_position_over_chord"] = s.section.thickness_position;
    j["blade"].push_back(row);
  }
  if (p.open_water)
    j["open_water"] = {{"J", p.open_water->J},
                       {"J_min", p.open_water->J_min},
                       {"J_max", p.open_water->J_max},
                       {"reynolds_07R", p.open_water->reynolds_07R}};
  return j;
}

// ---------------------------------------------------------------------------------------
// radial distributions

namespace {
enum Column { chord, pitch, skew, rake, thickness, camber, position, columns };
}

BladeDistribution::BladeDistribution(const PropellerDefinition& p)
    : form_(p.section_form()), y_(columns), d_(columns), r_first_(p.stations.front().r_over_R) {
  for (auto it = p.stations.rbegin(); it != p.stations.rend(); ++it) {
    s_.push_back(std::sqrt(std::max(0.0, 1 - it->r_over_R)));
    const double v[columns] = {it->chord_over_D,      it->pitch_over_D,      it->skew,
                               it->rake_over_D,       it->section.thickness, it->section.camber,
                               it->section.thickness_position};
    for (int c = 0; c < columns; ++c) y_[c].push_back(v[c]);
  }
  for (int c = 0; c < columns; ++c) d_[c] = pchip_slopes(s_, y_[c]);
}

BladeStation BladeDistribution::at(double r_over_R) const {
  const double s = std::sqrt(std::max(0.0, 1 - std::max(r_over_R, r_first_)));
  auto f = [&](int c) { return pchip_eval(s_, y_[c], d_[c], std::clamp(s, s_.front(), s_.back())); };
  BladeStation b;
  b.r_over_R = r_over_R;
  b.chord_over_D = std::max(0.0, f(chord));
  b.pitch_over_D = f(pitch);
  b.skew = f(skew);
  b.rake_over_D = f(rake);
  b.section.form = form_;
  b.section.thickness = f(thickness);
  b.section.camber = f(camber);
  b.section.thickness_position = f(position);
  return b;
}

// ---------------------------------------------------------------------------------------
// surfaces

namespace {

/// Cartesian point of developed-cylinder coordinates (theta in the sense of rotation from
/// blade 1's generator, x aft) at radius r.
Vec3 wrap(double x, double r, double theta, Handedness h) {
  const double side = h == Handedness::right ? 1.0 : -1.0;
  return Vec3(x, side * r * std::sin(theta), r * std::cos(theta));
}

double unwrap_theta(const Vec3& v, Handedness h) {
  const double side = h == Handedness::right ? 1.0 : -1.0;
  return std::atan2(side * v.y(), v.z());
}

/// The 2N section points of a ring, chord units: leading edge, back to the trailing edge,
/// face back to the leading edge (the trailing edge once when it is sharp).
std::vector<SectionPoint> ring_points(const SectionShape& sec, int n) {
  std::vector<double> xi(n + 1);
  for (int i = 0; i <= n; ++i) xi[i] = 0.5 * (1 - std::cos(pi * i / n));
  std::vector<SectionPoint> pts;
  pts.push_back(sec.upper(0));
  const bool sharp = sharp_trailing_edge(sec.form);
  for (int i = 1; i < n; ++i) pts.push_back(sec.upper(xi[i]));
  if (sharp) {
    pts.push_back(sec.upper(1));
  } else {
    pts.push_back(sec.upper(1));
    pts.push_back(sec.lower(1));
  }
  for (int i = n - 1; i >= 1; --i) pts.push_back(sec.lower(xi[i]));
  return pts;
}

/// Positions of a section of the blade at angle offset theta_k.
std::vector<Vec3> place_section(const PropellerDefinition& p, const BladeStation& st,
                                double theta_k, int n) {
  const double D = p.diameter, r = st.r_over_R * p.radius(), c = st.chord_over_D * D;
  const double phi = std::atan2(st.pitch_over_D * D, 2 * pi * r);
  const double s_mid = -r * st.skew, x_mid = st.rake_over_D * D + r * st.skew * std::tan(phi);
  std::vector<Vec3> out;
  for (const auto& q : ring_points(st.section, n)) {
    const double d = (0.5 - q.xi) * c, y = q.y * c;  // toward the LE; toward the back
    const double s = s_mid + d * std::cos(phi) - y * std::sin(phi);
    const double x = x_mid - d * std::sin(phi) - y * std::cos(phi);
    out.push_back(wrap(x, r, theta_k + s / r, p.rotation));
  }
  return out;
}

/// Close a ring (all on the cylinder of radius r) by a cap that follows the cylinder:
/// columns from each back point to the face point of the same xi, each with K - 1 points
/// between them pushed radially onto the cylinder (flat triangles across a thick root
/// section would cut inside it), joined column to column. `reversed` for the root end.
void cap_ring(SurfaceSolid& s, const std::vector<int>& ring, double r, bool sharp, bool reversed) {
  constexpr int K = 6;
  const int m = static_cast<int>(ring.size());
  auto tri = [&](int a, int b, int c) {
    if (reversed) s.triangles.push_back({a, c, b});
    else s.triangles.push_back({a, b, c});
  };
  auto column = [&](int i) {  // back point ring[i] to face point ring[m - i]
    std::vector<int> c{ring[i]};
    const Vec3 a = s.vertices[ring[i]], b = s.vertices[ring[m - i]];
    for (int k = 1; k < K; ++k) {
      Vec3 q = a + (b - a) * (double(k) / K);
      const double rho = std::hypot(q.y(), q.z());
      q.y() *= r / rho, q.z() *= r / rho;
      c.push_back(static_cast<int>(s.vertices.size()));
      s.vertices.push_back(q);
    }
    c.push_back(ring[m - i]);
    return c;
  };
  // columns i = 1 .. last (pairs i + j = m); the blunt trailing-edge face closes the cap
  const int last = sharp ? m / 2 - 1 : (m - 1) / 2 - 1;
  std::vector<int> A = column(1);
  for (int k = 0; k < K; ++k) tri(ring[0], A[k], A[k + 1]);
  for (int i = 2; i <= last; ++i) {
    std::vector<int> B = column(i);
    for (int k = 0; k < K; ++k) {
      tri(A[k], B[k], B[k + 1]);
      tri(A[k], B[k + 1], A[k + 1]);
    }
    A = B;
  }
  if (sharp) {
    const int te = ring[m / 2];
    for (int k = 0; k < K; ++k) tri(A[k], te, A[k + 1]);
  } else {
    const int b0 = ring[(m - 1) / 2], b1 = ring[(m + 1) / 2];
    const int h = K / 2;
    for (int k = 0; k < h; ++k) tri(A[k], b0, A[k + 1]);
    tri(A[h], b0, b1);
    for (int k = h; k < K; ++k) tri(A[k], b1, A[k + 1]);
  }
}

/// The ring radii (r/R) of the blade: stub rings inside the hub, the mapped stations and
/// the table's radii.
std::vector<double> ring_radii(const PropellerDefinition& p, int spanwise) {
  const double r0 = p.stations.front().r_over_R;
  const double rh = p.hub.diameter_ratio;
  const int m = std::max(spanwise, 3);
  std::vector<double> mapped(m);
  for (int j = 0; j < m; ++j) mapped[j] = r0 + (1 - r0) * std::sin(0.5 * pi * j / (m - 1));
  std::vector<double> radii;
  for (const auto& s : p.stations) radii.push_back(s.r_over_R);
  for (int j = 0; j < m; ++j) {
    const double h = std::min(j > 0 ? mapped[j] - mapped[j - 1] : 1.0, j + 1 < m ? mapped[j + 1] - mapped[j] : 1.0);
    double nearest = 1e9;
    for (double t : radii) nearest = std::min(nearest, std::abs(t - mapped[j]));
    if (nearest > 0.3 * h) radii.push_back(mapped[j]);
  }
  std::sort(radii.begin(), radii.end());
  const double r_in = 0.8 * std::min(rh, r0), h0 = mapped[1] - mapped[0];
  const int k = std::max(1, static_cast<int>(std::ceil((r0 - r_in) / h0)));
  for (int i = 0; i < k; ++i) radii.insert(radii.begin() + i, r_in + (r0 - r_in) * i / k);
  return radii;
}

SurfaceSolid make_blade(const PropellerDefinition& p, const BladeDistribution& dist,
                        const std::vector<double>& radii, int k, int n) {
  SurfaceSolid s;
  s.name = "blade_" + std::to_string(k + 1);
  const double theta_k = 2 * pi * k / p.blades;
  std::vector<int> prev;
  for (std::size_t j = 0; j < radii.size(); ++j) {
    const BladeStation st = dist.at(radii[j]);
    const bool last = j + 1 == radii.size();
    if (last && st.chord_over_D <= 0) {  // zero tip chord: fan to the tip point
      const int tip = static_cast<int>(s.vertices.size());
      s.vertices.push_back(place_section(p, st, theta_k, n).front());
      const int m = static_cast<int>(prev.size());
      for (int i = 0; i < m; ++i) s.triangles.push_back({prev[i], prev[(i + 1) % m], tip});
      break;
    }
    const auto pts = place_section(p, st, theta_k, n);
    std::vector<int> ids;
    for (const auto& v : pts) {
      ids.push_back(static_cast<int>(s.vertices.size()));
      s.vertices.push_back(v);
    }
    const bool sharp = sharp_trailing_edge(p.section_form());
    const double r = radii[j] * p.radius();
    if (prev.empty()) {
      cap_ring(s, ids, r, sharp, true);
    } else {
      const int m = static_cast<int>(ids.size());
      for (int i = 0; i < m; ++i) {
        const int a0 = prev[i], b0 = prev[(i + 1) % m], a1 = ids[i], b1 = ids[(i + 1) % m];
        s.triangles.push_back({a0, b0, b1});
        s.triangles.push_back({a0, b1, a1});
      }
    }
    if (last) cap_ring(s, ids, r, sharp, false);
    prev = ids;
  }
  orient_outward(s);
  return s;
}

SurfaceSolid make_hub(const PropellerDefinition& p, int sectors) {
  const double D = p.diameter, rh = p.hub_radius();
  const double xa = -p.hub.upstream_length_over_D * D, xb = p.hub.downstream_length_over_D * D;
  const double cap = p.hub.cap_length_over_D * D;
  const int kc = std::max(4, sectors / 4);
  const double arc = 2 * pi * rh / sectors;
  const int ncyl = std::max(1, static_cast<int>(std::ceil((xb - xa - 2 * cap) / arc)));
  std::vector<std::pair<double, double>> prof;  // (x, r) without the poles
  for (int k = 1; k <= kc; ++k) {
    const double psi = 0.5 * pi * k / kc;
    prof.push_back({xa + cap * (1 - std::cos(psi)), rh * std::sin(psi)});
  }
  for (int k = 1; k < ncyl; ++k) prof.push_back({xa + cap + (xb - xa - 2 * cap) * k / ncyl, rh});
  for (int k = kc; k >= 1; --k) {
    const double psi = 0.5 * pi * k / kc;
    prof.push_back({xb - cap * (1 - std::cos(psi)), rh * std::sin(psi)});
  }
  SurfaceSolid s;
  s.name = "hub";
  s.vertices.push_back(Vec3(xa, 0, 0));
  for (const auto& [x, r] : prof)
    for (int m = 0; m < sectors; ++m) {
      const double a = 2 * pi * m / sectors;
      s.vertices.push_back(Vec3(x, r * std::cos(a), r * std::sin(a)));
    }
  const int stations = static_cast<int>(prof.size());
  const int tail = static_cast<int>(s.vertices.size());
  s.vertices.push_back(Vec3(xb, 0, 0));
  triangulate_revolved(s, 0, 1, stations, sectors, tail);
  orient_outward(s);
  return s;
}

}  // namespace

std::vector<std::vector<Vec3>> blade_rings(const PropellerDefinition& p, const PropellerResolution& res, int k) {
  const int n = std::max(res.chordwise, 4);
  const BladeDistribution dist(p);
  std::vector<std::vector<Vec3>> out;
  for (double r : ring_radii(p, res.spanwise)) {
    const BladeStation st = dist.at(r);
    if (st.chord_over_D <= 0) break;
    out.push_back(place_section(p, st, 2 * pi * k / p.blades, n));
  }
  return out;
}

std::vector<SurfaceSolid> make_propeller_surface(const PropellerDefinition& p,
                                                 const PropellerResolution& res) {
  const int n = std::max(res.chordwise, 4);
  const BladeDistribution dist(p);
  const auto radii = ring_radii(p, res.spanwise);
  std::vector<SurfaceSolid> out;
  for (int k = 0; k < p.blades; ++k) out.push_back(make_blade(p, dist, radii, k, n));

  // The root, from the innermost ring to the hub radius, must lie inside the hub's
  // cylinder (axially clear of the end caps).
  const double D = p.diameter, rh = p.hub_radius();
  const double x_lo = (-p.hub.upstream_length_over_D + p.hub.cap_length_over_D) * D;
  const double x_hi = (p.hub.downstream_length_over_D - p.hub.cap_length_over_D) * D;
  double root_lo = 1e9, root_hi = -1e9;
  for (double r : radii) {
    if (r * p.radius() > rh) break;
    for (const auto& v : place_section(p, dist.at(r), 0, n)) {
      root_lo = std::min(root_lo, v.x());
      root_hi = std::max(root_hi, v.x());
    }
  }
  const double r_first = std::max(p.stations.front().r_over_R * p.radius(), rh);
  for (const auto& v : place_section(p, dist.at(r_first / p.radius()), 0, n)) {
    root_lo = std::min(root_lo, v.x());
    root_hi = std::max(root_hi, v.x());
  }
  if (root_lo < x_lo || root_hi > x_hi)
    throw InputError(p.file, "/hub",
                     "a hub whose cylinder (x/D from " + format_number(x_lo / D) + " to " +
                         format_number(x_hi / D) + ") holds the blade root",
                     "the root spans x/D from " + format_number(root_lo / D) + " to " +
                         format_number(root_hi / D));
  out.push_back(make_hub(p, std::max(48, 2 * n)));
  return out;
}

// ---------------------------------------------------------------------------------------
// measurement

namespace {
struct Point2 {
  double s, x;
};
Point2 operator-(Point2 a, Point2 b) { return {a.s - b.s, a.x - b.x}; }
Point2 operator+(Point2 a, Point2 b) { return {a.s + b.s, a.x + b.x}; }
Point2 operator*(double k, Point2 a) { return {k * a.s, k * a.x}; }
double dot(Point2 a, Point2 b) { return a.s * b.s + a.x * b.x; }
double norm(Point2 a) { return std::sqrt(dot(a, a)); }

/// The closed curve where the cylinder of radius r cuts the surface, in order (3D points).
std::vector<Vec3> cylinder_cut(const SurfaceSolid& s, double r) {
  const double tol = 1e-10 * std::max(r, 1e-3);
  std::vector<double> rho(s.vertices.size());
  for (std::size_t i = 0; i < rho.size(); ++i) {
    const double d = std::hypot(s.vertices[i].y(), s.vertices[i].z()) - r;
    rho[i] = std::abs(d) < tol ? 0.0 : d;
  }
  using Key = std::pair<int, int>;  // (vertex, -1) or the edge (lo, hi)
  std::map<Key, int> index;
  std::vector<Vec3> pts;
  std::vector<std::vector<int>> adj;
  auto node = [&](int u, int v) {  // u inside (rho < 0), v outside (rho >= 0)
    const Key k = rho[v] == 0 ? Key{v, -1} : Key{std::min(u, v), std::max(u, v)};
    auto it = index.find(k);
    if (it != index.end()) return it->second;
    const double t = rho[u] / (rho[u] - rho[v]);
    pts.push_back(s.vertices[u] + t * (s.vertices[v] - s.vertices[u]));
    adj.emplace_back();
    return index[k] = static_cast<int>(pts.size()) - 1;
  };
  for (const auto& t : s.triangles) {
    int ends[2], n = 0;
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      const bool ia = rho[a] < 0, ib = rho[b] < 0;
      if (ia == ib) continue;
      ends[n++] = ia ? node(a, b) : node(b, a);
    }
    if (n == 2 && ends[0] != ends[1]) {
      adj[ends[0]].push_back(ends[1]);
      adj[ends[1]].push_back(ends[0]);
    }
  }
  for (const auto& a : adj)
    if (a.size() != 2) return {};
  std::vector<Vec3> loop;
  if (pts.empty()) return loop;
  std::vector<char> seen(pts.size(), 0);
  int prev = -1, cur = 0;
  while (!seen[cur]) {
    seen[cur] = 1;
    loop.push_back(pts[cur]);
    const int next = adj[cur][0] != prev ? adj[cur][0] : adj[cur][1];
    prev = cur;
    cur = next;
  }
  if (loop.size() != pts.size()) return {};  // more than one loop
  return loop;
}

/// Intersections (normal coordinate q) of the closed polygon with the line p = p0.
std::pair<double, double> upper_lower(const std::vector<double>& pp, const std::vector<double>& qq, double p0) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const std::size_t n = pp.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const double a = pp[i], b = pp[j];
    if ((a - p0) * (b - p0) > 0) continue;
    const double q = a == b ? qq[i] : qq[i] + (qq[j] - qq[i]) * (p0 - a) / (b - a);
    lo = std::min(lo, q);
    hi = std::max(hi, q);
    if (a == b) lo = std::min(lo, qq[j]), hi = std::max(hi, qq[j]);
  }
  return {hi, lo};
}
}  // namespace

std::optional<MeasuredSection> measure_blade_section(const SurfaceSolid& blade, int blade_index,
                                                     const PropellerDefinition& p, double r) {
  const auto loop = cylinder_cut(blade, r);
  if (loop.size() < 4) return std::nullopt;
  const double theta_k = 2 * pi * blade_index / p.blades;
  std::vector<Point2> P;
  for (const auto& v : loop) {
    double th = unwrap_theta(v, p.rotation) - theta_k;
    th = std::remainder(th, 2 * pi);
    P.push_back({r * th, v.x()});
  }
  const int n = static_cast<int>(P.size());
  // the two points farthest apart: the ends of the section
  int ia = 0, ib = 0;
  double best = -1;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (const double d = norm(P[i] - P[j]); d > best) best = d, ia = i, ib = j;
  if (P[ia].s < P[ib].s) std::swap(ia, ib);  // ia: the leading end (ahead in rotation)
  Point2 e = (1.0 / best) * (P[ia] - P[ib]);
  int le = ia, te = ib;
  for (int i = 0; i < n; ++i) {
    if (dot(P[i], e) > dot(P[le], e)) le = i;
    if (dot(P[i], e) < dot(P[te], e)) te = i;
  }
  Point2 TE = P[te];
  {  // a blunt trailing edge: the neighbour across the face, nearly normal to the chord
    int other = -1;
    double cmin = 0.5;
    for (int nb : {(te + 1) % n, (te + n - 1) % n}) {
      const Point2 d = P[nb] - P[te];
      const double c = std::abs(dot(d, e)) / std::max(norm(d), 1e-300);
      if (c < cmin) cmin = c, other = nb;
    }
    if (other >= 0) TE = 0.5 * (P[te] + P[other]);
  }
  const Point2 LE = P[le];
  MeasuredSection m;
  m.points = n;
  m.chord = norm(LE - TE);
  e = (1.0 / m.chord) * (LE - TE);
  const Point2 nb{e.x, -e.s};  // toward the back
  m.pitch_angle = std::atan2(-e.x, e.s);
  m.pitch = 2 * pi * r * std::tan(m.pitch_angle);
  std::vector<double> pp(n), qq(n);
  for (int i = 0; i < n; ++i) {
    pp[i] = dot(LE - P[i], e);
    qq[i] = dot(P[i] - LE, nb);
  }
  double tmax = -1, fmax = -std::numeric_limits<double>::infinity(), bpos = 0;
  for (int i = 0; i < n; ++i) {
    if (pp[i] <= 0 || pp[i] >= m.chord) continue;
    const auto [hi, lo] = upper_lower(pp, qq, pp[i]);
    if (hi - lo > tmax) tmax = hi - lo, bpos = pp[i];
    fmax = std::max(fmax, 0.5 * (hi + lo));
  }
  m.thickness = tmax;
  m.camber = fmax;
  m.thickness_position = bpos / m.chord;
  const Point2 mid = 0.5 * (LE + TE);
  m.skew = -mid.s / r;
  m.rake = mid.x - r * m.skew * std::tan(m.pitch_angle);
  double smin = 1e9, smax = -1e9;
  for (const auto& q : P) smin = std::min(smin, q.s), smax = std::max(smax, q.s);
  m.angular_extent = (smax - smin) / r;
  for (int i = 0; i < n; ++i) m.area += P[i].s * P[(i + 1) % n].x - P[(i + 1) % n].s * P[i].x;
  m.area = 0.5 * std::abs(m.area);
  return m;
}

double SectionCheckRow::max_error() const {
  return std::max({std::abs(chord_error), std::abs(pitch_angle_error), std::abs(thickness_error),
                   std::abs(camber_error)});
}

std::vector<SectionCheckRow> check_sections(const PropellerDefinition& p,
                                            const std::vector<SurfaceSolid>& solids) {
  std::vector<SectionCheckRow> rows;
  const double D = p.diameter;
  for (const auto& st : p.stations) {
    if (st.chord_over_D <= 0) continue;
    const double r = st.r_over_R * p.radius();
    const auto m = measure_blade_section(solids.at(0), 0, p, r);
    if (!m) throw std::runtime_error("the cylinder r/R = " + format_number(st.r_over_R) + " does not cut " + solids[0].name + " in one loop");
    SectionCheckRow row;
    row.r_over_R = st.r_over_R;
    row.table = st;
    row.measured = *m;
    const double c = st.chord_over_D * D, phi = std::atan2(st.pitch_over_D * D, 2 * pi * r);
    const double t = st.section.thickness * c;
    const double f = st.section.form == SectionForm::naca66_dtrc_a08 ? st.section.camber * c : 0.5 * t;
    row.chord_error = 100 * (m->chord - c) / D;
    row.pitch_angle_error = 100 * (m->pitch_angle - phi) * c / D;
    row.pitch_error = 100 * (m->pitch - st.pitch_over_D * D) / D;
    row.thickness_error = 100 * (m->thickness - t) / D;
    row.camber_error = 100 * (m->camber - f) / D;
    row.skew_error = 100 * (m->skew - st.skew) * r / D;
    row.rake_error = 100 * (m->rake - st.rake_over_D * D) / D;
    rows.push_back(row);
  }
  return rows;
}

namespace {
/// Nodes and weights for the integral over r in [r_h, R] of f(r) dr: r = R (1 - s^2),
/// dr = 2 R s ds, Simpson's rule in s (the tip node, where the factor s vanishes, dropped).
std::vector<std::pair<double, double>> tip_quadrature(const PropellerDefinition& p, int intervals) {
  const double R = p.radius(), sh = std::sqrt(1 - p.hub_radius() / R);
  const int m = std::max(2, intervals + intervals % 2);
  std::vector<std::pair<double, double>> q;
  for (int i = 1; i <= m; ++i) {
    const double s = sh * i / m;
    const double w = i == m ? 1 : (i % 2 ? 4 : 2);
    q.push_back({R * (1 - s * s), w * 2 * R * s * sh / m / 3});
  }
  return q;
}
}  // namespace

AreaRatios area_ratios_from_surface(const SurfaceSolid& blade, const PropellerDefinition& p,
                                    int intervals) {
  const double A0 = pi * p.radius() * p.radius();
  double ce = 0, cp = 0;
  for (const auto& [r, w] : tip_quadrature(p, intervals)) {
    const auto m = measure_blade_section(blade, 0, p, r);
    if (!m) return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    ce += w * m->chord;
    cp += w * r * m->angular_extent;
  }
  return {p.blades * ce / A0, p.blades * cp / A0};
}

AreaRatios area_ratios_from_table(const PropellerDefinition& p, int intervals) {
  const BladeDistribution dist(p);
  const double A0 = pi * p.radius() * p.radius(), D = p.diameter;
  double ce = 0, cp = 0;
  for (const auto& [r, w] : tip_quadrature(p, intervals)) {
    const auto st = dist.at(r / p.radius());
    ce += w * st.chord_over_D * D;
    cp += w * st.chord_over_D * D * std::cos(std::atan2(st.pitch_over_D * D, 2 * pi * r));
  }
  return {p.blades * ce / A0, p.blades * cp / A0};
}

}  // namespace freerun::cfd
