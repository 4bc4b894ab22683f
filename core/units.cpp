#include "freerun/units.hpp"

#include <array>

namespace freerun {
namespace {

constexpr double ft = 0.3048;
constexpr double lb = 0.45359237;
constexpr double lbf = 4.4482216152605;
constexpr double knot = 1852.0 / 3600.0;

constexpr std::array units{
    Unit{"", Dimension::dimensionless, 1.0, "-"},
    Unit{"m", Dimension::length, 1.0, "m"},
    Unit{"mm", Dimension::length, 1e-3, "mm"},
    Unit{"cm", Dimension::length, 1e-2, "cm"},
    Unit{"ft", Dimension::length, ft, "ft"},
    Unit{"in", Dimension::length, ft / 12.0, "in"},
    Unit{"m2", Dimension::area, 1.0, "m^2"},
    Unit{"ft2", Dimension::area, ft * ft, "ft^2"},
    Unit{"m3", Dimension::volume, 1.0, "m^3"},
    Unit{"ft3", Dimension::volume, ft * ft * ft, "ft^3"},
    Unit{"kg", Dimension::mass, 1.0, "kg"},
    Unit{"t", Dimension::mass, 1000.0, "t"},
    Unit{"lb", Dimension::mass, lb, "lb"},
    Unit{"s", Dimension::time, 1.0, "s"},
    Unit{"min", Dimension::time, 60.0, "min"},
    Unit{"deg", Dimension::angle, pi / 180.0, "deg"},
    Unit{"rad", Dimension::angle, 1.0, "rad"},
    Unit{"mps", Dimension::velocity, 1.0, "m/s"},
    Unit{"kn", Dimension::velocity, knot, "kn"},
    Unit{"ftps", Dimension::velocity, ft, "ft/s"},
    Unit{"degps", Dimension::angular_rate, pi / 180.0, "deg/s"},
    Unit{"radps", Dimension::angular_rate, 1.0, "rad/s"},
    Unit{"rpm", Dimension::rotation_speed, 1.0 / 60.0, "rpm"},
    Unit{"rps", Dimension::rotation_speed, 1.0, "rev/s"},
    Unit{"mps2", Dimension::acceleration, 1.0, "m/s^2"},
    Unit{"N", Dimension::force, 1.0, "N"},
    Unit{"kN", Dimension::force, 1000.0, "kN"},
    Unit{"lbf", Dimension::force, lbf, "lbf"},
    Unit{"Nm", Dimension::moment, 1.0, "N m"},
    Unit{"kNm", Dimension::moment, 1000.0, "kN m"},
    Unit{"ftlbf", Dimension::moment, ft * lbf, "ft lbf"},
    Unit{"kgm2", Dimension::inertia, 1.0, "kg m^2"},
    Unit{"kgpm3", Dimension::density, 1.0, "kg/m^3"},
    Unit{"degpm", Dimension::angle_per_length, pi / 180.0, "deg/m"},
    Unit{"radpm", Dimension::angle_per_length, 1.0, "rad/m"},
    Unit{"degpmps", Dimension::angle_per_velocity, pi / 180.0, "deg/(m/s)"},
    Unit{"radpmps", Dimension::angle_per_velocity, 1.0, "rad/(m/s)"},
    Unit{"degpdeg", Dimension::angle_per_angle, 1.0, "deg/deg"},
    Unit{"radprad", Dimension::angle_per_angle, 1.0, "rad/rad"},
    Unit{"degpdegps", Dimension::angle_per_angular_rate, 1.0, "deg/(deg/s)"},
    Unit{"s", Dimension::angle_per_angular_rate, 1.0, "s"},
};

}  // namespace

std::string_view dimension_name(Dimension d) {
  switch (d) {
    case Dimension::dimensionless: return "dimensionless";
    case Dimension::length: return "length";
    case Dimension::area: return "area";
    case Dimension::volume: return "volume";
    case Dimension::mass: return "mass";
    case Dimension::time: return "time";
    case Dimension::angle: return "angle";
    case Dimension::velocity: return "velocity";
    case Dimension::angular_rate: return "angular rate";
    case Dimension::rotation_speed: return "rotational speed";
    case Dimension::acceleration: return "acceleration";
    case Dimension::force: return "force";
    case Dimension::moment: return "moment";
    case Dimension::inertia: return "moment of inertia";
    case Dimension::density: return "density";
    case Dimension::angle_per_length: return "angle per length";
    case Dimension::angle_per_velocity: return "angle per velocity";
    case Dimension::angle_per_angle: return "angle per angle";
    case Dimension::angle_per_angular_rate: return "angle per angular rate";
  }
  return "?";
}

std::optional<Unit> find_unit(std::string_view suffix, Dimension d) {
  for (const auto& u : units)
    if (u.dimension == d && u.suffix == suffix) return u;
  return std::nullopt;
}

std::optional<Unit> find_unit(std::string_view suffix) {
  for (const auto& u : units)
    if (u.suffix == suffix && u.dimension != Dimension::angle_per_angular_rate) return u;
  return std::nullopt;
}

std::string accepted_units(Dimension d) {
  std::string out;
  for (const auto& u : units) {
    if (u.dimension != d) continue;
    if (!out.empty()) out += ", ";
    out += u.suffix.empty() ? std::string("(none)") : std::string(u.suffix);
  }
  return out;
}

}  // namespace freerun
