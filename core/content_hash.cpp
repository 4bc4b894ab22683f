#include "freerun/content_hash.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace freerun {

std::string content_hash(std::string_view bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string json_hash(const nlohmann::json& j) { return content_hash(std::string_view(j.dump())); }

std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::stringstream s;
  s << in.rdbuf();
  return content_hash(std::string_view(s.str()));
}

}  // namespace freerun
