#include "freerun/resource_limits.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "freerun/input_error.hpp"

namespace freerun {
namespace {

struct Limit {
  double bytes = 0;  ///< 0: the available memory, read when checked
  std::string source;
  bool allow_large = false;
};

Limit& limit() {
  static Limit l;
  return l;
}

}  // namespace

double available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024.0;
  return 0;
}

std::string format_bytes(double b) {
  char buf[32];
  if (b >= 1e9) std::snprintf(buf, sizeof buf, "%.3g GB", b / 1e9);
  else if (b >= 1e6) std::snprintf(buf, sizeof buf, "%.3g MB", b / 1e6);
  else std::snprintf(buf, sizeof buf, "%.3g kB", b / 1e3);
  return buf;
}

void set_memory_limit(const std::string& text, bool allow_large) {
  Limit l;
  l.allow_large = allow_large;
  if (!text.empty()) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    std::string suffix = text.substr(used);
    double scale = 1;
    if (suffix == "k" || suffix == "K") scale = 1e3;
    else if (suffix == "m" || suffix == "M") scale = 1e6;
    else if (suffix == "g" || suffix == "G") scale = 1e9;
    else if (suffix == "t" || suffix == "T") scale = 1e12;
    else if (!suffix.empty()) used = 0;
    if (used == 0 || !std::isfinite(v) || v <= 0)
      throw InputError("", "--memory-limit", "a positive size such as 8G, 512M or 2000000000 (bytes)",
                       "\"" + text + "\"");
    l.bytes = v * scale;
    l.source = "--memory-limit " + text;
  }
  limit() = l;
}

double memory_limit_bytes() { return limit().bytes > 0 ? limit().bytes : available_memory_bytes(); }

std::string memory_limit_source() {
  return limit().bytes > 0 ? limit().source : "the machine's available memory";
}

void check_memory_estimate(double cells, double bytes, const std::string& what, const std::string& file,
                           const std::string& key) {
  if (limit().allow_large) return;
  const double cap = memory_limit_bytes();
  if (cap <= 0 || bytes <= cap) return;
  std::ostringstream c;
  c.precision(4);
  c << cells;
  throw InputError(file, key,
                   what + " within " + memory_limit_source() + " (" + format_bytes(cap) +
                       "; --allow-large overrides, --memory-limit states another limit)",
                   c.str() + " cells, an estimated " + format_bytes(bytes));
}

}  // namespace freerun
