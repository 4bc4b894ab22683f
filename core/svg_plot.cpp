#include "freerun/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace freerun {

std::vector<double> nice_ticks(double lo, double hi, int n) {
  std::vector<double> t;
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, n - 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  const long k0 = static_cast<long>(std::ceil(lo / step - 1e-9));
  for (long k = k0; k * step <= hi + 1e-9 * step; ++k) t.push_back(k == 0 ? 0.0 : k * step);
  return t;
}

namespace {
std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}
std::string fmt(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}
const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};
}  // namespace

std::string render_svg(const Plot& p) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : p.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
      if (!s.y_low.empty()) y0 = std::min(y0, s.y_low[i]), y1 = std::max(y1, s.y_high[i]);
    }
  }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-12 * std::max(1.0, std::abs(y0))) y0 -= 0.5 * std::max(1.0, std::abs(y0)), y1 = y0 + std::max(1.0, std::abs(y0));
  const double mx = 0.04 * (x1 - x0), my = 0.06 * (y1 - y0);
  x0 -= mx, x1 += mx, y0 -= my, y1 += my;
  const double L = 70, R = 20, T = 30, B = 45;
  const double W = p.width - L - R, H = p.height - T - B;
  if (p.equal_axes) {  // grow the range of the tighter axis
    const double sx = (x1 - x0) / W, sy = (y1 - y0) / H;
    if (sx > sy) {
      const double c = 0.5 * (y0 + y1);
      y0 = c - 0.5 * sx * H, y1 = c + 0.5 * sx * H;
    } else {
      const double c = 0.5 * (x0 + x1);
      x0 = c - 0.5 * sy * W, x1 = c + 0.5 * sy * W;
    }
  }
  auto X = [&](double x) { return L + (x - x0) / (x1 - x0) * W; };
  auto Y = [&](double y) { return p.flip_y ? T + (y - y0) / (y1 - y0) * H : T + H - (y - y0) / (y1 - y0) * H; };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"freerun-plot\" width=\"" << p.width << "\" height=\""
    << p.height << "\" viewBox=\"0 0 " << p.width << " " << p.height
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s << "<rect x=\"0\" y=\"0\" width=\"" << p.width << "\" height=\"" << p.height << "\" fill=\"white\"/>\n";
  s << "<text x=\"" << L + W / 2 << "\" y=\"18\" text-anchor=\"middle\" font-size=\"13\">" << esc(p.title) << "</text>\n";
  for (double t : nice_ticks(x0, x1)) {
    s << "<line x1=\"" << fmt(X(t)) << "\" y1=\"" << T << "\" x2=\"" << fmt(X(t)) << "\" y2=\"" << T + H
      << "\" stroke=\"#e5e5e5\"/>\n<text x=\"" << fmt(X(t)) << "\" y=\"" << T + H + 15
      << "\" text-anchor=\"middle\">" << fmt(t) << "</text>\n";
  }
  for (double t : nice_ticks(y0, y1)) {
    s << "<line x1=\"" << L << "\" y1=\"" << fmt(Y(t)) << "\" x2=\"" << L + W << "\" y2=\"" << fmt(Y(t))
      << "\" stroke=\"#e5e5e5\"/>\n<text x=\"" << L - 6 << "\" y=\"" << fmt(Y(t) + 4)
      << "\" text-anchor=\"end\">" << fmt(t) << "</text>\n";
  }
  s << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << W << "\" height=\"" << H
    << "\" fill=\"none\" stroke=\"#444\"/>\n";
  s << "<text x=\"" << L + W / 2 << "\" y=\"" << p.height - 8 << "\" text-anchor=\"middle\">" << esc(p.x_label)
    << "</text>\n";
  s << "<text transform=\"translate(16," << T + H / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
    << esc(p.y_label) << "</text>\n";
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const auto& ser = p.series[k];
    const char* c = colours[k % 8];
    if (!ser.y_low.empty()) {
      s << "<polygon class=\"band\" fill=\"" << c << "\" fill-opacity=\"0.18\" stroke=\"none\" points=\"";
      for (std::size_t i = 0; i < ser.x.size(); ++i) s << fmt(X(ser.x[i])) << "," << fmt(Y(ser.y_high[i])) << " ";
      for (std::size_t i = ser.x.size(); i-- > 0;) s << fmt(X(ser.x[i])) << "," << fmt(Y(ser.y_low[i])) << " ";
      s << "\"/>\n";
    }
    if (ser.markers) {
      for (std::size_t i = 0; i < ser.x.size(); ++i)
        s << "<circle class=\"data\" cx=\"" << fmt(X(ser.x[i])) << "\" cy=\"" << fmt(Y(ser.y[i])) << "\" r=\"3\" fill=\""
          << c << "\"/>\n";
    } else {
      s << "<polyline class=\"data\" fill=\"none\" stroke=\"" << c << "\" stroke-width=\"1.6\""
        << (ser.dashed ? " stroke-dasharray=\"6,3\"" : "") << " points=\"";
      for (std::size_t i = 0; i < ser.x.size(); ++i)
        if (std::isfinite(ser.x[i]) && std::isfinite(ser.y[i])) s << fmt(X(ser.x[i])) << "," << fmt(Y(ser.y[i])) << " ";
      s << "\"/>\n";
    }
    const double ly = T + 14 + 15 * k;
    s << "<line x1=\"" << L + 10 << "\" y1=\"" << ly << "\" x2=\"" << L + 34 << "\" y2=\"" << ly << "\" stroke=\"" << c
      << "\" stroke-width=\"2\"" << (ser.dashed ? " stroke-dasharray=\"6,3\"" : "") << "/>\n<text x=\"" << L + 40
      << "\" y=\"" << ly + 4 << "\">" << esc(ser.label) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace freerun
