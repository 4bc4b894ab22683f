#include "cfd/mesh/revolution_mesher.hpp"
#include "freerun/resource_limits.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <optional>

#include "cfd/mesh/body_geometry.hpp"
#include "cfd/mesh/mesh_builder.hpp"
#include "freerun/vehicle.hpp"

namespace freerun::cfd {

namespace {
double solve_sinh(double B) {  // sinh(y)/y = B, B > 1
  double y = B < 2.7829681 ? std::sqrt(6 * (B - 1)) * (1 - 0.15 * (B - 1)) : std::log(2 * B * std::log(2 * B)) + 0.5;
  for (int it = 0; it < 100; ++it) {
    const double f = std::sinh(y) / y - B, df = (std::cosh(y) * y - std::sinh(y)) / (y * y);
    const double dy = f / df;
    y -= dy;
    if (y <= 0) y = 1e-6;
    if (std::abs(dy) < 1e-14 * y) break;
  }
  return y;
}
double solve_sin(double B) {  // sin(y)/y = B, 0 < B < 1
  double y = std::sqrt(6 * (1 - B));
  for (int it = 0; it < 100; ++it) {
    const double f = std::sin(y) / y - B, df = (std::cos(y) * y - std::sin(y)) / (y * y);
    const double dy = f / df;
    y -= dy;
    y = std::clamp(y, 1e-8, 3.14159);
    if (std::abs(dy) < 1e-14) break;
  }
  return y;
}

// Elliptic (Winslow) smoothing of the meridian grid with control functions that keep the
// designed point distributions (Thompson, Warsi & Mastin 1985, ch. 6; Thomas & Middlecoff
// 1980): a(x_ss + phi x_s) - 2 b x_st + c(x_tt + psi x_t) = 0 with a = |x_t|^2,
// b = x_s . x_t, c = |x_s|^2, s = i and t = j the grid indices. phi(i) = -s''/s' of the
// arc length along the lower boundary (the far-field distribution is the same), psi(i, j)
// = -t''/t' of the wall-normal distribution of line i, so on a straight, orthogonal grid
// the algebraic grid is the solution and the smoothing only acts where lines bend or fan
// (nose, tail, the axis corners). All four boundaries are held fixed. Line Gauss-Seidel
// along the wall-normal lines (the stiff direction: cells of aspect ratio ~1e3 at the wall),
// in alternating sweep directions.
void smooth_meridian_grid(std::vector<double>& gx, std::vector<double>& gr, int NI, int NJ,
                          const std::vector<double>& sarc, const std::vector<double>& psi, int iterations) {
  auto g = [&](int i, int j) { return i + (NI + 1) * j; };
  std::vector<double> phi(NI + 1, 0.0);
  for (int i = 1; i < NI; ++i) phi[i] = -(sarc[i + 1] - 2 * sarc[i] + sarc[i - 1]) / (0.5 * (sarc[i + 1] - sarc[i - 1]));
  std::vector<double> A(NJ + 1), B(NJ + 1), C(NJ + 1), Dx(NJ + 1), Dr(NJ + 1);
  for (int it = 0; it < iterations; ++it) {
    const bool forward = it % 2 == 0;
    for (int ii = 1; ii < NI; ++ii) {
      const int i = forward ? ii : NI - ii;
      for (int j = 1; j < NJ; ++j) {
        const int k = g(i, j);
        const double xs = 0.5 * (gx[g(i + 1, j)] - gx[g(i - 1, j)]), rs = 0.5 * (gr[g(i + 1, j)] - gr[g(i - 1, j)]);
        const double xt = 0.5 * (gx[g(i, j + 1)] - gx[g(i, j - 1)]), rt = 0.5 * (gr[g(i, j + 1)] - gr[g(i, j - 1)]);
        const double xst = 0.25 * (gx[g(i + 1, j + 1)] - gx[g(i + 1, j - 1)] - gx[g(i - 1, j + 1)] + gx[g(i - 1, j - 1)]);
        const double rst = 0.25 * (gr[g(i + 1, j + 1)] - gr[g(i + 1, j - 1)] - gr[g(i - 1, j + 1)] + gr[g(i - 1, j - 1)]);
        const double a = xt * xt + rt * rt, b = xs * xt + rs * rt, c = xs * xs + rs * rs;
        A[j] = c * (1 - 0.5 * psi[k]);
        B[j] = -2 * (a + c);
        C[j] = c * (1 + 0.5 * psi[k]);
        const double wp = a * (1 + 0.5 * phi[i]), wm = a * (1 - 0.5 * phi[i]);
        Dx[j] = -(wp * gx[g(i + 1, j)] + wm * gx[g(i - 1, j)] - 2 * b * xst);
        Dr[j] = -(wp * gr[g(i + 1, j)] + wm * gr[g(i - 1, j)] - 2 * b * rst);
      }
      // Dirichlet ends
      Dx[1] -= A[1] * gx[g(i, 0)], Dr[1] -= A[1] * gr[g(i, 0)];
      Dx[NJ - 1] -= C[NJ - 1] * gx[g(i, NJ)], Dr[NJ - 1] -= C[NJ - 1] * gr[g(i, NJ)];
      // Thomas algorithm
      for (int j = 2; j < NJ; ++j) {
        const double m = A[j] / B[j - 1];
        B[j] -= m * C[j - 1];
        Dx[j] -= m * Dx[j - 1];
        Dr[j] -= m * Dr[j - 1];
      }
      gx[g(i, NJ - 1)] = Dx[NJ - 1] / B[NJ - 1];
      gr[g(i, NJ - 1)] = Dr[NJ - 1] / B[NJ - 1];
      for (int j = NJ - 2; j >= 1; --j) {
        gx[g(i, j)] = (Dx[j] - C[j] * gx[g(i, j + 1)]) / B[j];
        gr[g(i, j)] = (Dr[j] - C[j] * gr[g(i, j + 1)]) / B[j];
      }
    }
  }
}
// A hull form stretched to a given length and maximum diameter (x and r scaled separately,
// e.g. the 1.44 m x 0.181 m scaled SUBOFF of the thesis, which is not geometrically similar).
class StretchedHull final : public HullForm {
 public:
  StretchedHull(std::unique_ptr<HullForm> base, double length, double diameter)
      : base_(std::move(base)), sx_(length > 0 ? length / base_->length() : 1.0),
        sr_(diameter > 0 ? 0.5 * diameter / base_->max_radius() : 1.0) {}
  std::string name() const override { return base_->name() + " (stretched)"; }
  double length() const override { return sx_ * base_->length(); }
  double radius(double x) const override { return sr_ * base_->radius(x / sx_); }
  double max_radius() const override { return sr_ * base_->max_radius(); }

 private:
  std::unique_ptr<HullForm> base_;
  double sx_, sr_;
};
}  // namespace

std::unique_ptr<HullForm> make_mesh_hull(const RevolutionMeshSpec& s) {
  std::unique_ptr<HullForm> h = s.hull == "geometry" ? std::make_unique<TabulatedHull>(s.offsets_x, s.offsets_r, s.geometry_file)
                                                     : make_hull(s.hull);
  if (s.hull_length <= 0 && s.hull_diameter <= 0) return h;
  return std::make_unique<StretchedHull>(std::move(h), s.hull_length, s.hull_diameter);
}

std::vector<double> vinokur_distribution(int n, double ds0, double ds1) {
  std::vector<double> t(n + 1);
  for (int i = 0; i <= n; ++i) t[i] = double(i) / n;
  if (ds0 > 0 && ds1 > 0) {
    const double s0 = 1.0 / (n * ds0), s1 = 1.0 / (n * ds1);
    const double B = std::sqrt(s0 * s1), A = std::sqrt(s0 / s1);
    if (std::abs(B - 1) < 1e-6) {
      for (int i = 0; i <= n; ++i) {
        const double xi = double(i) / n;
        t[i] = xi / (A + (1 - A) * xi);
      }
      return t;
    }
    const double dy = B > 1 ? solve_sinh(B) : solve_sin(B);
    for (int i = 0; i <= n; ++i) {
      const double xi = double(i) / n;
      const double u = B > 1 ? 0.5 * (1 + std::tanh(dy * (xi - 0.5)) / std::tanh(0.5 * dy))
                             : 0.5 * (1 + std::tan(dy * (xi - 0.5)) / std::tan(0.5 * dy));
      t[i] = u / (A + (1 - A) * u);
    }
    return t;
  }
  const bool at_start = ds0 > 0;
  const double ds = at_start ? ds0 : ds1;
  if (ds <= 0) return t;
  const double B = 1.0 / (n * ds);
  if (std::abs(B - 1) < 1e-6) return t;
  const double dy = B > 1 ? solve_sinh(B) : solve_sin(B);
  if (at_start) {
    for (int i = 0; i <= n; ++i) {
      const double xi = double(i) / n;
      t[i] = B > 1 ? 1 + std::tanh(0.5 * dy * (xi - 1)) / std::tanh(0.5 * dy)
                   : 1 + std::tan(0.5 * dy * (xi - 1)) / std::tan(0.5 * dy);
    }
    return t;
  }
  // when clustering at the end, v was computed for mirrored xi: t(i) = 1 - v(1 - i/n)
  if (!at_start) {
    std::vector<double> u(n + 1);
    for (int i = 0; i <= n; ++i) {
      const double xi = 1.0 - double(i) / n;
      const double v = B > 1 ? 1 + std::tanh(0.5 * dy * (xi - 1)) / std::tanh(0.5 * dy)
                             : 1 + std::tan(0.5 * dy * (xi - 1)) / std::tan(0.5 * dy);
      u[i] = 1.0 - v;
    }
    return u;
  }
  return t;
}

double RevolutionMeshSpec::sector_offset() const {
  if (!sector_centre_deg || topology != "full") return 0.0;
  // centres at (k + o + 0.5) 360 / N; one of them at the angle: o = frac(angle N / 360 - 0.5)
  const double v = *sector_centre_deg * cells_theta / 360.0 - 0.5;
  return v - std::floor(v);
}

namespace {
// Wall-normal distribution of one grid line of length H (fractions of H, 0 to 1) with NJ
// cells: without a band one-sided Vinokur from h1; with a band geometric growth from h1 to
// the band's spacing, uniform to the band's distance, one-sided Vinokur beyond.
std::vector<double> normal_distribution(int NJ, double h1, double H, double band_spacing, double band_distance) {
  if (!(band_spacing > 0) || !(band_distance < 0.5 * H)) return vinokur_distribution(NJ, h1 / H, 0);
  std::vector<double> d{0.0};
  if (h1 < band_spacing) {
    const int n1 = static_cast<int>(std::ceil(std::log(band_spacing / h1) / std::log(1.15)));
    const double g = std::pow(band_spacing / h1, 1.0 / n1);
    double h = h1;
    for (int k = 0; k < n1 && d.back() + h < band_distance; ++k, h *= g) d.push_back(d.back() + h);
  }
  const double rest = band_distance - d.back();
  const int n2 = std::max(1, static_cast<int>(std::ceil(rest / band_spacing - 1e-9)));
  const double h2 = rest / n2;
  const double start = d.back();
  for (int k = 1; k <= n2; ++k) d.push_back(start + k * h2);
  const int n3 = NJ - static_cast<int>(d.size() - 1);
  if (n3 < 2)
    throw std::invalid_argument("cells_normal " + std::to_string(NJ) + " too few for the appendage band (it takes " +
                                std::to_string(d.size() - 1) + " cells, and at least 2 beyond it)");
  const auto t = vinokur_distribution(n3, h2 / (H - band_distance), 0);
  for (int k = 1; k <= n3; ++k) d.push_back(band_distance + t[k] * (H - band_distance));
  for (auto& v : d) v /= H;
  d.back() = 1.0;
  return d;
}
}  // namespace

double CasingSpec::height_at(double x, double y, double r) const {
  if (!present()) return 0;
  if (shape) return shape->height(x, std::asin(std::min(1.0, std::abs(y) / std::max(r, 1e-300))));
  auto blend = [](double t) { return t <= 0 ? 1.0 : t >= 1 ? 0.0 : 0.5 * (1 + std::cos(3.14159265358979 * t)); };
  const double ax = x < full_from ? blend((full_from - x) / taper_fore) : x > full_to ? blend((x - full_to) / taper_aft) : 1.0;
  const double ay = blend((std::abs(y) - deck_half_width) / (foot_half_width - deck_half_width));
  return height * ax * ay;
}

void RevolutionMeshSpec::validate(Diagnostics& d, const std::string& f) const {
  auto pos = [&](double v, const char* k) {
    if (!(v > 0)) d.add(f, std::string("/") + k, "a positive value", format_number(v));
  };
  pos(upstream, "upstream_m");
  pos(downstream, "downstream_m");
  pos(radius, "radius_m");
  pos(nose_spacing, "nose_spacing_m");
  pos(tail_spacing, "tail_spacing_m");
  pos(first_cell_height, "first_cell_height_m");
  auto cnt = [&](int v, const char* k) {
    if (v < 1) d.add(f, std::string("/medium/") + k, "a positive count", std::to_string(v));
  };
  if (meridian_topology == "c") cnt(cells_upstream, "cells_upstream");
  if (meridian_topology == "c") cnt(cells_downstream, "cells_downstream");
  if (meridian_topology != "c" && meridian_topology != "o") d.add(f, "/meridian_topology", "c or o", meridian_topology);
  cnt(cells_body, "cells_body");
  cnt(cells_normal, "cells_normal");
  if (topology == "full" && cells_theta < 3) d.add(f, "/medium/cells_theta", "at least 3 for a full revolution", std::to_string(cells_theta));
  if (topology != "full" && topology != "wedge") d.add(f, "/topology", "wedge or full", topology);
  if (smoothing_iterations < 0) d.add(f, "/smoothing_iterations", "a count >= 0", std::to_string(smoothing_iterations));
  if (!(wall_layer_fraction >= 0))
    d.add(f, "/wall_layer_fraction", "a fraction >= 0 of the wall spacing (0: none)", format_number(wall_layer_fraction));
  if (!(refinement_ratio > 1)) d.add(f, "/refinement_ratio", "a ratio > 1", format_number(refinement_ratio));
  if (casing.present()) {
    const CasingSpec& c = casing;
    if (topology != "full") d.add(f, "/casing", "a full topology (a casing breaks the axial symmetry)", topology);
    if (!(c.fade_length > c.height)) d.add(f, "/casing/fade_length_m", "a length above height_m (" + format_number(c.height) + ")",
                                             format_number(c.fade_length));
  }
  if (casing.present() && !casing.shape) {
    const CasingSpec& c = casing;
    if (!(c.deck_half_width > 0)) d.add(f, "/casing/deck_half_width_m", "a positive value", format_number(c.deck_half_width));
    if (!(c.foot_half_width > c.deck_half_width))
      d.add(f, "/casing/foot_half_width_m", "a value above deck_half_width_m (" + format_number(c.deck_half_width) + ")",
            format_number(c.foot_half_width));
    if (!(c.full_to > c.full_from))
      d.add(f, "/casing/full_height_to_m", "a position aft of full_height_from_m (" + format_number(c.full_from) + ")",
            format_number(c.full_to));
    if (!(c.taper_fore > 0)) d.add(f, "/casing/taper_fore_m", "a positive length", format_number(c.taper_fore));
    if (!(c.taper_aft > 0)) d.add(f, "/casing/taper_aft_m", "a positive length", format_number(c.taper_aft));
  }
}

MeshLevel mesh_level_from_string(const std::string& s, const std::string& file) {
  if (s == "coarse") return MeshLevel::coarse;
  if (s == "medium") return MeshLevel::medium;
  if (s == "fine") return MeshLevel::fine;
  throw InputError(file, "--level", "coarse, medium or fine", "'" + s + "'");
}

std::string to_string(MeshLevel l) {
  return l == MeshLevel::coarse ? "coarse" : l == MeshLevel::medium ? "medium" : "fine";
}

RevolutionMeshSpec at_level(const RevolutionMeshSpec& m, MeshLevel level) {
  if (level == MeshLevel::medium) return m;
  const double f = level == MeshLevel::fine ? m.refinement_ratio : 1.0 / m.refinement_ratio;
  RevolutionMeshSpec s = m;
  auto sc = [&](int n) { return std::max(1, static_cast<int>(std::lround(n * f))); };
  s.cells_upstream = sc(m.cells_upstream);
  s.cells_body = sc(m.cells_body);
  s.cells_downstream = sc(m.cells_downstream);
  s.cells_normal = sc(m.cells_normal);
  if (m.topology == "full")
    s.cells_theta = m.cells_theta_even ? std::max(2, 2 * static_cast<int>(std::lround(0.5 * m.cells_theta * f)))
                                       : sc(m.cells_theta);
  s.nose_spacing = m.nose_spacing / f;
  s.tail_spacing = m.tail_spacing / f;
  s.first_cell_height = m.first_cell_height / f;
  s.band_spacing = m.band_spacing / f;
  for (auto& b : s.axial_bands) b.spacing /= f;
  return s;
}

double first_cell_height_for_yplus(double yplus, double U, double L, double nu) {
  const double Re = U * L / nu;
  const double cf = 0.026 * std::pow(Re, -1.0 / 7.0);
  const double utau = U * std::sqrt(0.5 * cf);
  return 2.0 * yplus * nu / utau;
}

RevolutionMeshSpec read_revolution_mesh_spec(const std::string& file) {
  const nlohmann::json j = load_json_file(file);
  Diagnostics d;
  JsonObjectReader r(j, file, "", d);
  RevolutionMeshSpec s;
  const std::string tag = r.string("freerun");
  r.require(tag == "cfd_mesh", "freerun", "the file type \"cfd_mesh\"", "\"" + tag + "\"");
  s.hull = r.choice("hull", {"suboff", "spheroid6", "bb2", "geometry"});
  std::optional<BodyGeometry> geometry;
  double casing_fade = 0;
  if (s.hull == "geometry") {
    auto gr = r.object("geometry");
    s.geometry_file = resolve_relative(file, gr.string("file"));
    const int stations = gr.optional_integer("offsets").value_or(600);
    gr.require(stations >= 20, "offsets", "at least 20 offsets", std::to_string(stations));
    const bool with_casing = gr.optional_boolean("casing").value_or(false);
    if (with_casing) casing_fade = gr.quantity("casing_fade_length", Dimension::length);
    gr.finish();
    if (d.empty()) {
      geometry = read_body_geometry(s.geometry_file);
      const auto t = revolution_offset_table(*geometry, stations);
      s.offsets_x = t.x;
      s.offsets_r = t.r;
      if (with_casing) {
        if (!geometry->casing.present) gr.error("casing", "a geometry with a casing", "none in " + s.geometry_file);
        else s.casing = revolution_casing(*geometry, casing_fade);
      }
    }
  }
  if (r.has_quantity("hull_length")) s.hull_length = r.quantity("hull_length", Dimension::length);
  if (r.has_quantity("hull_diameter")) s.hull_diameter = r.quantity("hull_diameter", Dimension::length);
  s.topology = r.choice("topology", {"wedge", "full"});
  if (s.topology == "wedge") s.wedge_angle = r.quantity("wedge_angle", Dimension::angle);
  s.upstream = r.quantity("upstream", Dimension::length);
  s.downstream = r.quantity("downstream", Dimension::length);
  s.radius = r.quantity("radius", Dimension::length);
  s.nose_spacing = r.quantity("nose_spacing", Dimension::length);
  s.tail_spacing = r.quantity("tail_spacing", Dimension::length);
  s.refinement_ratio = r.number("refinement_ratio");
  s.meridian_topology = r.choice("meridian_topology", {"c", "o"});
  if (s.meridian_topology == "o") s.normal_smoothing_passes = r.integer("normal_smoothing_passes");
  if (s.meridian_topology == "o") s.normal_extent = r.number("normal_extent");
  s.smoothing_iterations = r.integer("smoothing_iterations");
  s.wall_layer_fraction = r.number("wall_layer_fraction");
  auto first = r.object("first_cell");
  if (first.has_quantity("height")) {
    s.first_cell_height = first.quantity("height", Dimension::length);
  } else {
    const double yp = first.number("yplus");
    const double U = first.quantity("speed", Dimension::velocity);
    const double nu = first.number("kinematic_viscosity_m2ps");
    if (d.empty()) s.first_cell_height = first_cell_height_for_yplus(yp, U, make_mesh_hull(s)->length(), nu);
  }
  first.finish();
  auto med = r.object("medium");
  if (s.meridian_topology == "c") s.cells_upstream = med.integer("cells_upstream");
  s.cells_body = med.integer("cells_body");
  if (s.meridian_topology == "c") s.cells_downstream = med.integer("cells_downstream");
  s.cells_normal = med.integer("cells_normal");
  if (s.topology == "full") s.cells_theta = med.integer("cells_theta");
  med.finish();
  s.cells_theta_even = r.optional_boolean("cells_theta_even").value_or(false);
  if (auto band = r.optional_object("appendage_band")) {
    s.band_spacing = band->quantity("spacing", Dimension::length);
    s.band_distance = band->quantity("distance", Dimension::length);
    if (!(s.band_spacing > 0)) band->error("spacing_m", "a positive spacing", format_number(s.band_spacing));
    if (!(s.band_distance > s.band_spacing))
      band->error("distance_m", "a distance from the wall above the band's spacing", format_number(s.band_distance));
    band->finish();
  }
  if (r.has("axial_bands")) {
    for (auto& b : r.object_array("axial_bands")) {
      RevolutionMeshSpec::AxialBand a;
      a.from = b.quantity("from", Dimension::length);
      a.to = b.quantity("to", Dimension::length);
      a.spacing = b.quantity("spacing", Dimension::length);
      if (!(a.to > a.from)) b.error("to_m", "an end aft of from_m", format_number(a.to));
      if (!(a.spacing > 0)) b.error("spacing_m", "a positive spacing", format_number(a.spacing));
      b.finish();
      s.axial_bands.push_back(a);
    }
  }
  if (auto c = r.optional_number("sector_centre_deg")) {
    s.sector_centre_deg = *c;
    if (s.topology != "full") r.error("sector_centre_deg", "no sector_centre_deg on a wedge (a full revolution turns its sectors)", "the key");
  }
  if (s.cells_theta_even && s.topology == "full" && s.cells_theta % 2 != 0)
    d.add(file, "/medium/cells_theta", "an even sector count (cells_theta_even is true)", std::to_string(s.cells_theta));
  if (r.has("casing") && s.hull == "geometry") r.error("casing", "no casing key (the geometry's casing: geometry.casing)", "a casing object");
  if (r.has("casing") && s.hull != "geometry") {
    auto c = r.object("casing");
    s.casing.height = c.quantity("height", Dimension::length);
    s.casing.deck_half_width = c.quantity("deck_half_width", Dimension::length);
    s.casing.foot_half_width = c.quantity("foot_half_width", Dimension::length);
    s.casing.full_from = c.quantity("full_height_from", Dimension::length);
    s.casing.full_to = c.quantity("full_height_to", Dimension::length);
    s.casing.taper_fore = c.quantity("taper_fore", Dimension::length);
    s.casing.taper_aft = c.quantity("taper_aft", Dimension::length);
    s.casing.fade_length = c.quantity("fade_length", Dimension::length);
    c.finish();
    if (!(s.casing.height > 0)) d.add(file, "/casing/height_m", "a positive height", format_number(s.casing.height));
  }
  r.finish();
  d.throw_if_any();
  s.validate(d, file);
  d.throw_if_any();
  return s;
}

namespace {
// The body's arc-length fractions: Vinokur with cells_body, refined in the axial bands
// (equidistribution of the larger of the two cell densities; x_of_arc maps arc length to
// x from the nose).
std::vector<double> body_distribution(const RevolutionMeshSpec& s, double S, const std::function<double(double)>& x_of_arc) {
  const auto v = vinokur_distribution(s.cells_body, s.nose_spacing / S, s.tail_spacing / S);
  if (s.axial_bands.empty()) return v;
  const int n = 40000;
  std::vector<double> N(n + 1, 0.0);
  std::size_t seg = 0;
  for (int k = 0; k < n; ++k) {
    const double a = S * (k + 0.5) / n, t = a / S;
    while (seg + 1 < v.size() - 1 && v[seg + 1] < t) ++seg;
    double h = (v[seg + 1] - v[seg]) * S;
    const double x = x_of_arc(a);
    for (const auto& b : s.axial_bands) {
      const double dist = x < b.from ? b.from - x : x > b.to ? x - b.to : 0.0;
      h = std::min(h, b.spacing + 0.15 * dist);
    }
    N[k + 1] = N[k] + (S / n) / h;
  }
  const int NI = static_cast<int>(std::ceil(N[n] - 1e-9));
  std::vector<double> t(NI + 1, 0.0);
  t[NI] = 1.0;
  int k = 0;
  for (int i = 1; i < NI; ++i) {
    const double target = N[n] * i / NI;
    while (N[k + 1] < target) ++k;
    t[i] = (k + (target - N[k]) / (N[k + 1] - N[k])) / n;
  }
  return t;
}

double arc_length_x_table(const HullForm& hull, std::vector<double>& tx, std::vector<double>& ts) {
  const double L = hull.length();
  const int nt = 20000;
  tx.assign(nt + 1, 0.0), ts.assign(nt + 1, 0.0);
  double r0 = 0;
  for (int i = 0; i <= nt; ++i) {
    tx[i] = 0.5 * L * (1 - std::cos(3.14159265358979 * i / nt));
    const double r = hull.radius(tx[i]);
    if (i) ts[i] = ts[i - 1] + std::hypot(tx[i] - tx[i - 1], r - r0);
    r0 = r;
  }
  return ts.back();
}

double interp_table(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const auto it = std::lower_bound(x.begin(), x.end(), at);
  const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - x.begin()), 1, x.size() - 1);
  const double w = (at - x[k - 1]) / std::max(1e-300, x[k] - x[k - 1]);
  return y[k - 1] + w * (y[k] - y[k - 1]);
}
}  // namespace

int revolution_mesh_body_cells(const RevolutionMeshSpec& s) {
  if (s.axial_bands.empty()) return s.cells_body;
  const auto hull = make_mesh_hull(s);
  std::vector<double> tx, ts;
  const double S = arc_length_x_table(*hull, tx, ts);
  return static_cast<int>(body_distribution(s, S, [&](double a) { return interp_table(ts, tx, a); }).size()) - 1;
}

double revolution_mesh_cells(const RevolutionMeshSpec& s) {
  const bool o_grid = s.meridian_topology == "o";
  const double nb = s.axial_bands.empty() ? double(s.cells_body) : double(revolution_mesh_body_cells(s));
  const double along = o_grid ? nb : double(s.cells_upstream) + nb + double(s.cells_downstream);
  const double sectors = s.topology == "wedge" ? 1.0 : double(std::max(1, s.cells_theta));
  return along * double(std::max(0, s.cells_normal)) * sectors;
}

void check_revolution_mesh_memory(const RevolutionMeshSpec& s, const std::string& file, bool with_solver) {
  const double n = revolution_mesh_cells(s);
  check_memory_estimate(n, n * (with_solver ? solver_bytes_per_cell : mesh_bytes_per_cell),
                        with_solver ? "a mesh and a solver" : "a mesh", file,
                        "/medium (cells_upstream + cells_body + cells_downstream) x cells_normal x cells_theta");
}

Mesh make_revolution_mesh(const RevolutionMeshSpec& s) {
  Diagnostics d;
  s.validate(d, "mesh spec");
  d.throw_if_any();
  check_revolution_mesh_memory(s, "mesh spec", false);
  const auto hull = make_mesh_hull(s);
  const double L = hull->length();
  // arc-length table of the profile
  const int nt = 20000;
  std::vector<double> tx(nt + 1), tr(nt + 1), ts(nt + 1, 0.0);
  for (int i = 0; i <= nt; ++i) {
    tx[i] = 0.5 * L * (1 - std::cos(3.14159265358979 * i / nt));
    tr[i] = hull->radius(tx[i]);
    if (i) ts[i] = ts[i - 1] + std::hypot(tx[i] - tx[i - 1], tr[i] - tr[i - 1]);
  }
  const double S = ts.back();
  auto at_arc = [&](double s, double& x, double& r) {
    const auto it = std::lower_bound(ts.begin(), ts.end(), s);
    std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - ts.begin()), 1, nt);
    const double w = (s - ts[k - 1]) / std::max(1e-300, ts[k] - ts[k - 1]);
    x = tx[k - 1] + w * (tx[k] - tx[k - 1]);
    r = tr[k - 1] + w * (tr[k] - tr[k - 1]);
  };
  // lower boundary
  std::vector<double> px, pr;
  const bool o_grid = s.meridian_topology == "o";
  const auto up = o_grid ? std::vector<double>{} : vinokur_distribution(s.cells_upstream, 0, s.nose_spacing / s.upstream);
  for (int i = 0; !o_grid && i < s.cells_upstream; ++i) {
    px.push_back(-s.upstream + up[i] * s.upstream);
    pr.push_back(0);
  }
  const int i_nose = static_cast<int>(px.size());
  const auto body = body_distribution(s, S, [&](double a) {
    double x, r;
    at_arc(a, x, r);
    return x;
  });
  const int n_body = static_cast<int>(body.size()) - 1;
  for (int i = 0; i <= n_body; ++i) {
    double x, r;
    at_arc(body[i] * S, x, r);
    if (i == 0) x = 0, r = 0;
    if (i == n_body) x = L, r = 0;
    px.push_back(x);
    pr.push_back(r);
  }
  const int i_tail = static_cast<int>(px.size()) - 1;
  const auto dn = o_grid ? std::vector<double>{} : vinokur_distribution(s.cells_downstream, s.tail_spacing / s.downstream, 0);
  for (int i = 1; !o_grid && i <= s.cells_downstream; ++i) {
    px.push_back(L + dn[i] * s.downstream);
    pr.push_back(0);
  }
  const int NI = static_cast<int>(px.size()) - 1;
  // normals
  std::vector<double> nx(NI + 1), nr(NI + 1), sarc(NI + 1, 0.0);
  for (int i = 0; i <= NI; ++i) {
    if (i) sarc[i] = sarc[i - 1] + std::hypot(px[i] - px[i - 1], pr[i] - pr[i - 1]);
    if (i < i_nose || i > i_tail) {
      nx[i] = 0, nr[i] = 1;
      continue;
    }
    if (o_grid && (i == 0 || i == NI)) {  // nose and tail points: the normal is the axis
      nx[i] = i == 0 ? -1 : 1, nr[i] = 0;
      continue;
    }
    const int a = std::max(i - 1, 0), b = std::min(i + 1, NI);
    const double txv = px[b] - px[a], trv = pr[b] - pr[a];
    const double m = std::hypot(txv, trv);
    nx[i] = -trv / m;
    nr[i] = txv / m;
  }
  const std::vector<double> wall_nx = nx, wall_nr = nr;  // before smoothing
  {
    const double d0 = 0.05 * L;
    std::vector<double> w(NI + 1);
    for (int i = 0; i <= NI; ++i) {
      const double dist = std::min(std::abs(sarc[i] - sarc[i_nose]), std::abs(sarc[i] - sarc[i_tail]));
      w[i] = o_grid ? 0.5 : 0.5 * std::exp(-(dist / d0) * (dist / d0));
    }
    // O-grid: no axis corners, only a light smoothing over the slope kinks of the profile
    // (SUBOFF afterbody-cap junction), so that the normals cannot cross near the wall
    const int passes = o_grid ? s.normal_smoothing_passes : 3000;
    for (int pass = 0; pass < passes; ++pass) {
      std::vector<double> ax = nx, ar = nr;
      for (int i = 1; i < NI; ++i) {
        if (o_grid && (i == i_nose || i == i_tail)) continue;
        ax[i] = (1 - w[i]) * nx[i] + w[i] * 0.5 * (nx[i - 1] + nx[i + 1]);
        ar[i] = (1 - w[i]) * nr[i] + w[i] * 0.5 * (nr[i - 1] + nr[i + 1]);
        const double m = std::hypot(ax[i], ar[i]);
        ax[i] /= m, ar[i] /= m;
      }
      nx = ax, nr = ar;
    }
  }
  // grid in the meridian plane
  const int NJ = s.cells_normal;
  const double xin = -s.upstream, xout = L + s.downstream;
  std::vector<double> gx((NI + 1) * (NJ + 1)), gr((NI + 1) * (NJ + 1)), psi((NI + 1) * (NJ + 1), 0.0);
  std::vector<double> wall_dist((NI + 1) * (NJ + 1), 0.0);
  auto g = [&](int i, int j) { return i + (NI + 1) * j; };
  // O-grid: the outer boundary runs from the inlet point on the axis round a quarter
  // ellipse (semi-axes upstream and radius, centred at the nose; patch inlet) to (0,
  // radius), along the cylinder (farfield) to (L, radius) and round a quarter ellipse
  // (semi-axes downstream and radius, centred at the tail; outlet) to the axis; the
  // forebody (up to 99 % of the maximum radius) maps onto the first ellipse, the parallel
  // middle body onto the cylinder, the afterbody onto the second ellipse, each in
  // proportion to arc length.
  const int n_ell = 2000;
  std::vector<double> ell_s(n_ell + 1, 0.0);
  auto ell = [&](int k, double& x, double& r) {
    const double th = 3.14159265358979 * (1.0 - 0.5 * k / n_ell);
    x = s.upstream * std::cos(th), r = s.radius * std::sin(th);
  };
  for (int k = 1; k <= n_ell; ++k) {
    double xa, ra, xb, rb;
    ell(k - 1, xa, ra), ell(k, xb, rb);
    ell_s[k] = ell_s[k - 1] + std::hypot(xb - xa, rb - ra);
  }
  int i_fore = i_nose + 1;  // end of the forebody: the first hull point at 99 % of the maximum radius
  while (i_fore < i_tail - 1 && pr[i_fore] < 0.99 * hull->max_radius()) ++i_fore;
  int i_aft = i_tail - 1;  // start of the afterbody, likewise
  while (i_aft > i_fore + 1 && pr[i_aft] < 0.99 * hull->max_radius()) --i_aft;
  auto outer_o = [&](int i, double& qx, double& qr) {
    if (sarc[i] >= sarc[i_fore] && sarc[i] <= sarc[i_aft]) {
      qx = L * (sarc[i] - sarc[i_fore]) / (sarc[i_aft] - sarc[i_fore]), qr = s.radius;
      return;
    }
    const bool aft = sarc[i] > sarc[i_aft];
    const double a = aft ? ell_s.back() * (sarc[i_tail] - sarc[i]) / (sarc[i_tail] - sarc[i_aft])
                         : ell_s.back() * sarc[i] / sarc[i_fore];
    const double semi = aft ? s.downstream : s.upstream;
    const auto it = std::lower_bound(ell_s.begin(), ell_s.end(), a);
    const int k = std::clamp(static_cast<int>(it - ell_s.begin()), 1, n_ell);
    const double w = (a - ell_s[k - 1]) / (ell_s[k] - ell_s[k - 1]);
    double xa, ra, xb, rb;
    ell(k - 1, xa, ra), ell(k, xb, rb);
    qx = semi / s.upstream * (xa + w * (xb - xa)), qr = ra + w * (rb - ra);
    if (aft) qx = L - qx;
  };
  // O-grid: each line runs straight along its (smoothed) wall normal to the outer boundary
  auto outer_ray = [&](int i, double& qx, double& qr) {
    const double ux = nx[i], ur = nr[i];
    if (ur > 1e-12) {
      const double t = (s.radius - pr[i]) / ur;
      qx = px[i] + t * ux, qr = s.radius;
      if (qx >= 0 && qx <= L) return;
    }
    const bool fore = ux < 0;
    const double cx = fore ? 0.0 : L, semi = fore ? s.upstream : s.downstream;
    // ((px + t ux - cx)/semi)^2 + ((pr + t ur)/radius)^2 = 1, t > 0
    const double ax = (px[i] - cx) / semi, bx = ux / semi, ar = pr[i] / s.radius, br = ur / s.radius;
    const double A = bx * bx + br * br, B = 2 * (ax * bx + ar * br), C = ax * ax + ar * ar - 1;
    const double t = (-B + std::sqrt(B * B - 4 * A * C)) / (2 * A);
    qx = px[i] + t * ux, qr = std::max(0.0, pr[i] + t * ur);
    if (i == 0 || i == NI) qr = 0;
  };
  // where normals converge (concave afterbody) the rays cross before the outer boundary:
  // the outer points are made monotone along the boundary (parameter: angle on the
  // ellipses, x on the cylinder), which bends those lines instead
  std::vector<double> okey(NI + 1, 0.0);
  auto to_key = [&](double qx, double qr) {
    if (qx < 0) return 3.14159265358979 - std::atan2(qr / s.radius, qx / s.upstream);
    if (qx > L) return 3.14159265358979 / 2 + 1 + (3.14159265358979 / 2 - std::atan2(qr / s.radius, (qx - L) / s.downstream));
    return 3.14159265358979 / 2 + qx / L;
  };
  auto from_key = [&](double k, double& qx, double& qr) {
    const double h = 3.14159265358979 / 2;
    if (k < h) {
      const double th = 3.14159265358979 - k;
      qx = s.upstream * std::cos(th), qr = s.radius * std::sin(th);
    } else if (k <= h + 1) {
      qx = (k - h) * L, qr = s.radius;
    } else {
      const double ph = h - (k - h - 1);
      qx = L + s.downstream * std::cos(ph), qr = s.radius * std::sin(ph);
    }
  };
  if (o_grid) {
    for (int i = 0; i <= NI; ++i) {
      double qx, qr;
      outer_ray(i, qx, qr);
      okey[i] = to_key(qx, qr);
    }
    okey[0] = 0, okey[NI] = 3.14159265358979 + 1;
    const double min_step = 0.05 * okey[NI] / NI;
    for (int i = 1; i <= NI; ++i) okey[i] = std::max(okey[i], okey[i - 1] + min_step);
    for (int i = NI - 1; i >= 0; --i) okey[i] = std::min(okey[i], okey[i + 1] - min_step);
  }
  for (int i = 0; i <= NI; ++i) {
    double qx = xin + (xout - xin) * sarc[i] / sarc[NI], qr = s.radius;
    if (o_grid) from_key(okey[i], qx, qr);
    if (o_grid && (i == 0 || i == NI)) qr = 0;
    const double H = std::hypot(qx - px[i], qr - pr[i]);
    // first spacing: the wall value over the hull, growing along the axis away from it
    double h1 = s.first_cell_height;
    if (i < i_nose || i > i_tail) {
      const double dist = i < i_nose ? -px[i] : px[i] - L;
      const double blend = std::min(1.0, dist / (0.5 * L));
      h1 = std::exp(std::log(h1) + blend * (std::log(0.02 * s.radius) - std::log(h1)));
    }
    const auto t = normal_distribution(NJ, h1, H, s.band_spacing, s.band_distance);
    for (int j = 0; j <= NJ; ++j) wall_dist[g(i, j)] = t[j] * H;
    for (int j = 1; j < NJ; ++j) psi[g(i, j)] = -(t[j + 1] - 2 * t[j] + t[j - 1]) / (0.5 * (t[j + 1] - t[j - 1]));
    for (int j = 0; j <= NJ; ++j) {
      const double sj = t[j];
      // the wall-normal direction is followed within `blend` of the wall, then the line
      // turns smoothly towards its far-field point
      const double blend = o_grid ? s.normal_extent * H : 0.05 * hull->max_radius();
      const double b = std::min(1.0, sj * H / blend);
      const double f = b * b * (3 - 2 * b);
      gx[g(i, j)] = px[i] + sj * ((1 - f) * H * nx[i] + f * (qx - px[i]));
      gr[g(i, j)] = pr[i] + sj * ((1 - f) * H * nr[i] + f * (qr - pr[i]));
    }
  }
  if (s.smoothing_iterations > 0) smooth_meridian_grid(gx, gr, NI, NJ, sarc, psi, s.smoothing_iterations);
  if (s.wall_layer_fraction > 0) {
    // Near the wall the elliptic grid (or the one with smoothed normals) is neither
    // orthogonal nor has the designed first cell height: on the hull, within delta of
    // the wall the lines follow the exact wall
    // normal with the designed distances, and blend into the elliptic grid between delta
    // and 2 delta; delta is a fraction of the local wall spacing, so that neighbouring
    // normals at the axis corners cannot cross inside the blend.
    for (int i = 1; i < NI; ++i) {
      const double ds = 0.5 * (sarc[i + 1] - sarc[i - 1]);
      const double delta = s.wall_layer_fraction * ds;
      // on the axis the treatment fades out over a few cells from the nose and tail
      const int from_body = i < i_nose ? i_nose - i : i > i_tail ? i - i_tail : 0;  // cells along the axis
      const double w = std::exp(-0.25 * from_body * from_body);
      if (w < 1e-3) continue;
      for (int j = 1; j < NJ; ++j) {
        const double d = wall_dist[g(i, j)];
        const double b = std::clamp((d - delta) / delta, 0.0, 1.0);
        const double f = b * b * (3 - 2 * b);
        const double fw = 1 - w * (1 - f);
        gx[g(i, j)] = (1 - fw) * (px[i] + d * wall_nx[i]) + fw * gx[g(i, j)];
        gr[g(i, j)] = (1 - fw) * (pr[i] + d * wall_nr[i]) + fw * gr[g(i, j)];
      }
    }
  }
  // revolve
  MeshBuilder b;
  const int p_in = b.add_patch("inlet", PatchKind::patch);
  const int p_out = b.add_patch("outlet", PatchKind::patch);
  const int p_far = b.add_patch("farfield", PatchKind::patch);
  const int p_hull = b.add_patch("hull", PatchKind::wall);
  const bool wedge = s.topology == "wedge";
  const int p_wn = wedge ? b.add_patch("wedge_neg", PatchKind::wedge) : -1;
  const int p_wp = wedge ? b.add_patch("wedge_pos", PatchKind::wedge) : -1;
  const bool casing = !wedge && s.casing.present();
  const int p_casing = casing ? b.add_patch("casing", PatchKind::wall) : -1;
  const int p_axis = b.add_patch("axis", PatchKind::patch);  // collapses: stays empty (last, dropped below)
  const int NK = wedge ? 1 : s.cells_theta;
  const int nplanes = wedge ? 2 : NK;
  const double theta_offset = s.sector_offset();
  std::vector<int> pid((NI + 1) * (NJ + 1) * nplanes, -1);
  for (int j = 0; j <= NJ; ++j)
    for (int i = 0; i <= NI; ++i) {
      const double x = gx[g(i, j)], r = gr[g(i, j)];
      const bool on_axis = (j == 0 && (i <= i_nose || i >= i_tail)) || (o_grid && (i == 0 || i == NI));
      int shared = -1;
      for (int k = 0; k < nplanes; ++k) {
        const double th = wedge ? (k == 0 ? -0.5 : 0.5) * s.wedge_angle : 2 * 3.14159265358979323846 * (k + theta_offset) / NK;
        if (on_axis) {
          if (shared < 0) shared = b.add_point(Vec3(x, 0, 0));
          pid[g(i, j) + (NI + 1) * (NJ + 1) * k] = shared;
        } else {
          // the casing: radial displacement by its height at this line's wall point, faded
          // out (smoothstep) over fade_length from the wall, so the wall layer keeps its spacing
          double rc = r;
          if (casing && i >= i_nose && i <= i_tail && std::sin(th) > 0) {
            const double h = s.casing.height_at(px[i], pr[i] * std::cos(th), pr[i]);
            const double t = std::min(1.0, wall_dist[g(i, j)] / s.casing.fade_length);
            rc += h * (1 - t * t * (3 - 2 * t));
          }
          pid[g(i, j) + (NI + 1) * (NJ + 1) * k] = b.add_point(Vec3(x, rc * std::cos(th), rc * std::sin(th)));
        }
      }
    }
  auto P = [&](int i, int j, int k) { return pid[g(i, j) + (NI + 1) * (NJ + 1) * (k % nplanes)]; };
  // a wall face is the casing's where the casing height at its centre is above 0.1 % of
  // the deck height
  auto on_casing = [&](int i, int k) {
    if (!casing) return false;
    const double th = 2 * 3.14159265358979323846 * (k + 0.5 + theta_offset) / NK;
    if (std::sin(th) <= 0) return false;
    const double xc = 0.5 * (px[i] + px[i + 1]), rc = 0.5 * (pr[i] + pr[i + 1]);
    return s.casing.height_at(xc, rc * std::cos(th), rc) > 1e-3 * s.casing.height;
  };
  for (int k = 0; k < NK; ++k)
    for (int j = 0; j < NJ; ++j)
      for (int i = 0; i < NI; ++i) {
        const int k1 = wedge ? 1 : (k + 1) % NK;
        const int v[8] = {P(i, j, k),  P(i + 1, j, k),  P(i + 1, j + 1, k),  P(i, j + 1, k),
                          P(i, j, k1), P(i + 1, j, k1), P(i + 1, j + 1, k1), P(i, j + 1, k1)};
        const bool body_face = j == 0 && i >= i_nose && i < i_tail;
        const double xo = 0.5 * (gx[g(i, NJ)] + gx[g(i + 1, NJ)]);  // O-grid: which part of the outer boundary
        const int p_outer = !o_grid ? p_far : xo < 0 ? p_in : xo > L ? p_out : p_far;
        const int tags[6] = {i == 0 ? (o_grid ? p_axis : p_in) : -1,
                             i == NI - 1 ? (o_grid ? p_axis : p_out) : -1,
                             j == 0 ? (body_face ? (on_casing(i, k) ? p_casing : p_hull) : p_axis) : -1,
                             j == NJ - 1 ? p_outer : -1,
                             wedge ? p_wn : -1,
                             wedge ? p_wp : -1};
        b.add_hex(v, tags);
      }
  Mesh m = b.build("revolution mesh of " + s.hull);
  // drop the empty axis patch
  if (!m.patches.empty() && m.patches.back().name == "axis" && m.patches.back().size == 0) m.patches.pop_back();
  return m;
}

}  // namespace freerun::cfd
