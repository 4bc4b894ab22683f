#include "freerun/report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <sstream>

#include "freerun/content_hash.hpp"
#include "freerun/json_input.hpp"
#include "freerun/units.hpp"
#include "freerun/version.hpp"

namespace freerun {
namespace fs = std::filesystem;

ReportRun load_report_run(const std::string& path, const std::string& label) {
  ReportRun r;
  r.label = label;
  r.source = path;
  fs::path csv = path, dir = path;
  if (fs::is_directory(path)) {
    csv = fs::path(path) / "trajectory.csv";
  } else {
    dir = fs::path(path).parent_path();
  }
  if (!fs::exists(csv)) throw InputError(path, "", "a run directory with trajectory.csv, or a trajectory CSV", "no trajectory.csv");
  r.trajectory = read_trajectory_csv(csv.string());
  const fs::path side = dir / "trajectory.json", met = dir / "metrics.json";
  if (fs::is_directory(path) && fs::exists(side)) r.sidecar = load_json_file(side.string());
  if (fs::exists(met)) r.metrics = load_json_file(met.string());
  for (const char* extra : {"sensitivity.json", "uncertainty.json"}) {
    const fs::path p = dir / extra;
    if (!fs::exists(p)) continue;
    const auto j = load_json_file(p.string());
    if (std::string(extra) == "sensitivity.json") r.sensitivity = j.value("sensitivity", nlohmann::json());
    if (std::string(extra) == "uncertainty.json") r.metric_intervals = j.value("metric_intervals", nlohmann::json());
  }
  const fs::path lo = dir / "band-low.csv", hi = dir / "band-high.csv";
  if (fs::exists(lo) && fs::exists(hi)) {
    r.band_low = read_trajectory_csv(lo.string()).samples;
    r.band_high = read_trajectory_csv(hi.string()).samples;
  }
  return r;
}

ReferenceData load_reference_data(const std::string& path) {
  const auto j = load_json_file(path);
  Diagnostics d;
  JsonObjectReader r(j, path, "", d);
  const std::string tag = r.string("freerun", "");
  r.require(tag == "reference_metrics", "freerun", "\"reference_metrics\" (the file type)", "\"" + tag + "\"");
  ReferenceData ref;
  ref.name = r.string("name", "");
  ref.source = r.string("source", "");
  auto m = r.object("manoeuvres");
  for (const auto& k : m.keys()) {
    const auto* v = m.raw(k);
    if (!v->is_object()) {
      m.error(k, "an object of metrics", json_excerpt(*v));
      continue;
    }
    for (const auto& [metric, value] : v->items())  // a number, or [low, high]
      if (!value.is_number() && !(value.is_array() && value.size() == 2 && value[0].is_number() && value[1].is_number()) &&
          !value.is_string())
        d.add(path, m.path_of(k) + "/" + metric, "a metric value (a number, or [low, high])", json_excerpt(value));
      else if (value.is_string() && metric.find("note") == std::string::npos && metric != "source")
        d.add(path, m.path_of(k) + "/" + metric, "a metric value (a number, or [low, high]); text under a key with \"note\"",
              json_excerpt(value));
    ref.metrics[k] = *v;
  }
  // other manoeuvre names for the same test, e.g. the CFD's fixed-rpm version of a turn:
  // {"turn-port-20-cfd": "turn-port-20"}
  if (auto a = r.optional_object("aliases")) {
    for (const auto& k : a->keys()) {
      const std::string target = a->string(k, "");
      if (ref.metrics.count(target))
        ref.metrics[k] = ref.metrics[target];
      else if (!target.empty())
        a->error(k, "the name of a manoeuvre of this file", "\"" + target + "\"");
    }
    a->finish();
  }
  r.finish();
  d.throw_if_any();
  return ref;
}

std::string run_manoeuvre(const ReportRun& r) {
  if (r.sidecar.is_object() && r.sidecar.contains("manoeuvre") && r.sidecar["manoeuvre"].contains("name"))
    return r.sidecar["manoeuvre"]["name"].get<std::string>();
  if (r.metrics.is_object() && r.metrics.contains("manoeuvre")) return r.metrics["manoeuvre"].get<std::string>();
  return "";
}

namespace {

double execute_time(const ReportRun& r) {
  if (r.sidecar.is_object() && r.sidecar.contains("manoeuvre"))
    return r.sidecar["manoeuvre"].value("execute_time_s", 0.0);
  return 0.0;
}

double reference_length(const Report& rep) {
  for (const auto& r : rep.runs)
    if (r.sidecar.is_object() && r.sidecar.contains("vehicle"))
      return r.sidecar["vehicle"].value("reference_length_m", 1.0);
  return 1.0;
}

std::string num(const nlohmann::json& v, int prec = 3) {
  if (!v.is_number()) return "-";
  std::ostringstream s;
  const double x = v.get<double>();
  s << std::fixed << std::setprecision(std::abs(x) >= 100 ? 1 : prec) << x;
  return s.str();
}

const std::vector<std::string> headline = {
    "advance_L", "transfer_L", "tactical_diameter_L", "turning_radius_L", "radius_at_180_L",
    "overshoot1_deg", "overshoot2_deg", "time_to_execute_s", "period_s", "speed_mps", "rpm",
    "thrust_N", "steady_speed_mps", "steady_drift_deg", "steady_roll_deg", "max_depth_change_m",
    "max_pitch_change_deg"};

std::vector<std::string> metric_rows(const Report& rep) {
  std::vector<std::string> rows;
  auto add = [&](const nlohmann::json& m) {
    if (!m.is_object()) return;
    for (const auto& k : headline)
      if (m.contains(k) && m[k].is_number() && std::find(rows.begin(), rows.end(), k) == rows.end()) rows.push_back(k);
  };
  for (const auto& r : rep.runs) add(r.metrics);
  std::sort(rows.begin(), rows.end(), [](const std::string& a, const std::string& b) {
    return std::find(headline.begin(), headline.end(), a) < std::find(headline.begin(), headline.end(), b);
  });
  return rows;
}

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

Table metrics_table(const Report& rep) {
  Table t;
  const auto rows = metric_rows(rep);
  const std::string man = rep.runs.empty() ? "" : run_manoeuvre(rep.runs.front());
  const nlohmann::json* ref = nullptr;
  if (rep.reference && rep.reference->metrics.count(man)) ref = &rep.reference->metrics.at(man);
  t.header.push_back("metric");
  if (ref) t.header.push_back(rep.reference->name);
  for (std::size_t i = 0; i < rep.runs.size(); ++i) {
    t.header.push_back(rep.runs[i].label);
    if (ref || i > 0) t.header.push_back("diff %");
  }
  for (const auto& k : rows) {
    std::vector<std::string> row{k};
    const nlohmann::json base = ref ? ref->value(k, nlohmann::json()) : rep.runs.front().metrics.value(k, nlohmann::json());
    if (ref) row.push_back(num(base));
    for (std::size_t i = 0; i < rep.runs.size(); ++i) {
      const auto v = rep.runs[i].metrics.value(k, nlohmann::json());
      std::string cell = num(v);
      if (rep.runs[i].metric_intervals.is_object() && rep.runs[i].metric_intervals.contains(k)) {
        const auto& iv = rep.runs[i].metric_intervals[k];
        cell += " [" + num(iv[0]) + ", " + num(iv[1]) + "]";
      }
      row.push_back(cell);
      if (ref || i > 0) {
        if (v.is_number() && base.is_number() && std::abs(base.get<double>()) > 1e-12) {
          std::ostringstream s;
          s << std::showpos << std::fixed << std::setprecision(1)
            << 100.0 * (v.get<double>() - base.get<double>()) / std::abs(base.get<double>());
          row.push_back(s.str());
        } else {
          row.push_back("-");
        }
      }
    }
    t.rows.push_back(row);
  }
  return t;
}

Table provenance_table(const Report& rep) {
  Table t;
  t.header = {"run", "source", "producer", "freerun version", "case hash", "coefficients", "settings"};
  for (const auto& r : rep.runs) {
    const auto& s = r.sidecar;
    const bool has = s.is_object();
    std::string hash = "-", settings = "-", coeff = "-";
    if (has) {
      hash = json_hash(nlohmann::json{s.value("vehicle", nlohmann::json()), s.value("manoeuvre", nlohmann::json()),
                                         s.value("coefficients", nlohmann::json())});
      settings = s.value("settings", nlohmann::json()).dump();
      if (s.contains("coefficients")) coeff = s["coefficients"].value("file", std::string("-"));
    }
    t.rows.push_back({r.label, r.source, has ? s.value("producer", std::string("-")) : "external data",
                      has ? s.value("freerun_version", std::string("-")) : "-", hash, coeff, settings});
  }
  return t;
}

std::vector<Table> sensitivity_tables(const Report& rep) {
  std::vector<Table> out;
  for (const auto& r : rep.runs) {
    if (!r.sensitivity.is_object() || r.sensitivity.empty()) continue;
    // the 8 terms with the largest influence on any metric
    std::map<std::string, double> weight;
    for (auto m = r.sensitivity.begin(); m != r.sensitivity.end(); ++m)
      for (auto c = m->begin(); c != m->end(); ++c)
        if (c->is_number()) weight[c.key()] = std::max(weight[c.key()], std::abs(c->get<double>()));
    std::vector<std::pair<double, std::string>> order;
    for (auto& [k, w] : weight) order.push_back({-w, k});
    std::sort(order.begin(), order.end());
    if (order.size() > 8) order.resize(8);
    Table t;
    t.header.push_back(r.label + ": metric");
    for (auto& o : order) t.header.push_back(o.second);
    for (auto m = r.sensitivity.begin(); m != r.sensitivity.end(); ++m) {
      std::vector<std::string> row{m.key()};
      for (auto& o : order) row.push_back(num(m->value(o.second, nlohmann::json()), 3));
      t.rows.push_back(row);
    }
    out.push_back(t);
  }
  return out;
}

std::string md_table(const Table& t) {
  std::ostringstream s;
  auto cell = [](std::string c) {
    std::string o;
    for (char ch : c) o += (ch == '|') ? std::string("\\|") : std::string(1, ch);
    return o;
  };
  s << "|";
  for (const auto& h : t.header) s << " " << cell(h) << " |";
  s << "\n|";
  for (std::size_t i = 0; i < t.header.size(); ++i) s << "---|";
  s << "\n";
  for (const auto& r : t.rows) {
    s << "|";
    for (const auto& c : r) s << " " << cell(c) << " |";
    s << "\n";
  }
  return s.str();
}

std::string html_escape(const std::string& in) {
  std::string o;
  for (char c : in) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

std::string html_table(const Table& t) {
  std::ostringstream s;
  s << "<table><thead><tr>";
  for (const auto& h : t.header) s << "<th>" << html_escape(h) << "</th>";
  s << "</tr></thead><tbody>\n";
  for (const auto& r : t.rows) {
    s << "<tr>";
    for (std::size_t i = 0; i < r.size(); ++i) s << (i ? "<td>" : "<td class=\"k\">") << html_escape(r[i]) << "</td>";
    s << "</tr>\n";
  }
  s << "</tbody></table>\n";
  return s.str();
}

}  // namespace

std::vector<std::pair<std::string, Plot>> report_plots(const Report& rep) {
  std::vector<std::pair<std::string, Plot>> out;
  const double L = reference_length(rep);
  // x-y track, relative to the execute point, in ship lengths
  {
    Plot p;
    p.title = "Track (relative to the execute point)";
    p.x_label = "y / L (east)";
    p.y_label = "x / L (north)";
    p.equal_axes = true;
    for (const auto& r : rep.runs) {
      const auto& s = r.trajectory.samples;
      const double te = execute_time(r);
      std::size_t i0 = 0;
      while (i0 + 1 < s.size() && s[i0 + 1].t <= te) ++i0;
      PlotSeries ps;
      ps.label = r.label;
      for (const auto& x : s) {
        ps.x.push_back((x.p_N.y() - s[i0].p_N.y()) / L);
        ps.y.push_back((x.p_N.x() - s[i0].p_N.x()) / L);
      }
      ps.markers = !r.sidecar.is_object() && s.size() < 200;
      p.series.push_back(ps);
    }
    out.emplace_back("track", p);
  }
  struct Channel {
    const char* id;
    const char* title;
    const char* unit;
    std::function<double(const TrajectorySample&)> f;
  };
  const std::vector<Channel> channels = {
      {"speed", "Speed U", "m/s", [](const TrajectorySample& x) { return x.nu.head<3>().norm(); }},
      {"u", "Surge velocity u", "m/s", [](const TrajectorySample& x) { return x.nu(0); }},
      {"v", "Sway velocity v", "m/s", [](const TrajectorySample& x) { return x.nu(1); }},
      {"r", "Yaw rate r", "deg/s", [](const TrajectorySample& x) { return to_deg(x.nu(5)); }},
      {"p", "Roll rate p", "deg/s", [](const TrajectorySample& x) { return to_deg(x.nu(3)); }},
      {"q", "Pitch rate q", "deg/s", [](const TrajectorySample& x) { return to_deg(x.nu(4)); }},
      {"psi", "Heading psi", "deg", [](const TrajectorySample& x) { return to_deg(x.euler.psi); }},
      {"phi", "Roll phi", "deg", [](const TrajectorySample& x) { return to_deg(x.euler.phi); }},
      {"theta", "Pitch theta", "deg", [](const TrajectorySample& x) { return to_deg(x.euler.theta); }},
      {"depth", "Depth z", "m", [](const TrajectorySample& x) { return x.p_N.z(); }},
      {"delta_r", "Effective rudder delta_r", "deg", [](const TrajectorySample& x) { return to_deg(x.actual.delta_r); }},
      {"delta_s", "Effective sternplane delta_s", "deg", [](const TrajectorySample& x) { return to_deg(x.actual.delta_s); }},
      {"rpm", "Propeller speed", "rpm", [](const TrajectorySample& x) { return x.rps * 60.0; }},
      {"thrust", "Thrust T", "N", [](const TrajectorySample& x) { return x.thrust; }},
  };
  for (const auto& ch : channels) {
    Plot p;
    p.title = ch.title;
    p.x_label = "time since execute (s)";
    p.y_label = std::string(ch.title) + " (" + ch.unit + ")";
    bool any = false;
    for (const auto& r : rep.runs) {
      PlotSeries ps;
      ps.label = r.label;
      const double te = execute_time(r);
      for (const auto& x : r.trajectory.samples) {
        ps.x.push_back(x.t - te);
        ps.y.push_back(ch.f(x));
        any = any || std::abs(ps.y.back()) > 0;
      }
      if (r.band_low.size() == r.trajectory.samples.size() && r.band_high.size() == r.trajectory.samples.size()) {
        for (std::size_t i = 0; i < r.band_low.size(); ++i) {
          ps.y_low.push_back(std::min(ch.f(r.band_low[i]), ch.f(r.band_high[i])));
          ps.y_high.push_back(std::max(ch.f(r.band_low[i]), ch.f(r.band_high[i])));
        }
      }
      p.series.push_back(ps);
    }
    if (any) out.emplace_back(ch.id, p);
  }
  // plane angles of each run that has them
  for (const auto& r : rep.runs) {
    const auto& tr = r.trajectory;
    if (tr.plane_names.empty() || tr.samples.empty() || tr.samples.front().planes.empty()) continue;
    Plot p;
    p.title = "Plane angles, " + r.label;
    p.x_label = "time since execute (s)";
    p.y_label = "plane angle (deg)";
    const double te = execute_time(r);
    for (std::size_t k = 0; k < tr.plane_names.size(); ++k) {
      PlotSeries ps;
      ps.label = tr.plane_names[k];
      for (const auto& x : tr.samples) {
        ps.x.push_back(x.t - te);
        ps.y.push_back(to_deg(x.planes[k]));
      }
      p.series.push_back(ps);
    }
    out.emplace_back("planes-" + std::to_string(&r - rep.runs.data()), p);
  }
  return out;
}

std::string report_markdown(const Report& rep, const std::string& stem) {
  std::ostringstream s;
  s << "# " << rep.title << "\n\n";
  s << "Generated by freerun " << version() << ".\n\n";
  for (const auto& n : rep.notes) s << "**Note.** " << n << "\n\n";
  s << "## ITTC metrics\n\n";
  if (rep.reference) s << "Reference: " << rep.reference->name << " (" << rep.reference->source << ").\n\n";
  s << md_table(metrics_table(rep)) << "\n";
  for (const auto& t : sensitivity_tables(rep)) {
    s << "## Sensitivity of the metrics to the coefficients\n\n"
         "Change of each metric for a 10 % change of each coefficient, as d(metric)/d(ln c) x 0.1, "
         "from central differences with the fast model; the terms with the largest influence.\n\n"
      << md_table(t) << "\n";
  }
  s << "## Figures\n\n";
  for (const auto& [id, p] : report_plots(rep)) s << "![" << p.title << "](" << stem << "-" << id << ".svg)\n\n";
  s << "## Provenance\n\n" << md_table(provenance_table(rep));
  return s.str();
}

std::string report_html(const Report& rep) {
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << html_escape(rep.title)
    << "</title>\n<style>body{font-family:sans-serif;margin:2em;max-width:1400px}table{border-collapse:collapse;"
       "margin:1em 0}th,td{border:1px solid #bbb;padding:3px 8px;text-align:right}td.k,th{text-align:left}"
       "th{background:#eee}.plots{display:flex;flex-wrap:wrap;gap:8px}figure{margin:0}</style></head><body>\n";
  s << "<h1>" << html_escape(rep.title) << "</h1>\n<p>Generated by freerun " << version() << ".</p>\n";
  for (const auto& n : rep.notes) s << "<p><strong>Note.</strong> " << html_escape(n) << "</p>\n";
  s << "<h2>ITTC metrics</h2>\n";
  if (rep.reference)
    s << "<p>Reference: " << html_escape(rep.reference->name) << " (" << html_escape(rep.reference->source) << ").</p>\n";
  s << html_table(metrics_table(rep));
  for (const auto& t : sensitivity_tables(rep))
    s << "<h2>Sensitivity of the metrics to the coefficients</h2>\n<p>Change of each metric for a 10 % change of "
         "each coefficient (central differences with the fast model).</p>\n"
      << html_table(t);
  s << "<h2>Figures</h2>\n<div class=\"plots\">\n";
  for (const auto& [id, p] : report_plots(rep)) s << "<figure id=\"fig-" << id << "\">" << render_svg(p) << "</figure>\n";
  s << "</div>\n<h2>Provenance</h2>\n" << html_table(provenance_table(rep));
  // a self-check that a browser has drawn every plot (used by the headless-browser test)
  s << "<p id=\"plot-check\">not checked</p>\n<script>\n"
       "window.addEventListener('load', function () {\n"
       "  var svgs = document.querySelectorAll('svg.freerun-plot'), drawn = 0;\n"
       "  svgs.forEach(function (svg) {\n"
       "    var ok = false;\n"
       "    svg.querySelectorAll('.data').forEach(function (e) { var b = e.getBBox(); if (b.width > 0 || b.height > 0) ok = true; });\n"
       "    if (ok) drawn++;\n"
       "  });\n"
       "  document.getElementById('plot-check').textContent = 'plots drawn: ' + drawn + ' of ' + svgs.length;\n"
       "});\n</script>\n</body></html>\n";
  return s.str();
}

void write_report(const Report& rep, const std::string& dir, const std::string& stem) {
  fs::create_directories(dir);
  for (const auto& [id, p] : report_plots(rep)) write_text_atomic(dir + "/" + stem + "-" + id + ".svg", render_svg(p));
  write_text_atomic(dir + "/" + stem + ".md", report_markdown(rep, stem));
  write_text_atomic(dir + "/" + stem + ".html", report_html(rep));
}

}  // namespace freerun
