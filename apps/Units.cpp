#include "apps/Units.hpp"

#include "apps/Commands.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string_view>
#include <utility>
#include <vector>

namespace dsem::cli {
namespace {

using Suffixes = std::vector<std::pair<std::string_view, double>>;

const Suffixes& suffixesOf(Quantity q) {
  static const Suffixes length{{"m", 1}, {"cm", 1e-2}, {"mm", 1e-3}, {"um", 1e-6}};
  static const Suffixes pressure{{"Pa", 1}, {"kPa", 1e3}, {"MPa", 1e6}, {"GPa", 1e9}};
  static const Suffixes force{{"N", 1}, {"kN", 1e3}, {"MN", 1e6}};
  static const Suffixes stiffness{{"N/m", 1}, {"kN/m", 1e3}, {"MN/m", 1e6}, {"GN/m", 1e9}};
  static const Suffixes density{{"kg/m3", 1}, {"kg/m^3", 1}, {"g/cm3", 1e3}, {"g/cm^3", 1e3}};
  static const Suffixes rate{{"/s", 1}, {"1/s", 1}};
  static const Suffixes time{{"s", 1}, {"ms", 1e-3}, {"us", 1e-6}, {"ns", 1e-9}};
  static const Suffixes angle{{"deg", 1}};
  static const Suffixes energyPerArea{{"J/m2", 1}, {"J/m^2", 1}, {"N/m", 1}};
  static const Suffixes stiffnessPerArea{{"Pa/m", 1}, {"N/m3", 1}, {"N/m^3", 1}, {"GPa/m", 1e9}, {"GPa/mm", 1e12}};
  static const Suffixes none{};
  switch (q) {
    case Quantity::Length:
      return length;
    case Quantity::Pressure:
      return pressure;
    case Quantity::Force:
      return force;
    case Quantity::Stiffness:
      return stiffness;
    case Quantity::Density:
      return density;
    case Quantity::Rate:
      return rate;
    case Quantity::Time:
      return time;
    case Quantity::Angle:
      return angle;
    case Quantity::EnergyPerArea:
      return energyPerArea;
    case Quantity::StiffnessPerArea:
      return stiffnessPerArea;
    case Quantity::Dimensionless:
      break;
  }
  return none;
}

}  // namespace

const char* siUnit(Quantity q) {
  switch (q) {
    case Quantity::Length:
      return "m";
    case Quantity::Pressure:
      return "Pa";
    case Quantity::Force:
      return "N";
    case Quantity::Stiffness:
      return "N/m";
    case Quantity::Density:
      return "kg/m^3";
    case Quantity::Rate:
      return "1/s";
    case Quantity::Time:
      return "s";
    case Quantity::Angle:
      return "deg";
    case Quantity::EnergyPerArea:
      return "J/m^2";
    case Quantity::StiffnessPerArea:
      return "Pa/m";
    case Quantity::Dimensionless:
      return "-";
  }
  return "-";
}

double parseQuantity(const std::string& flag, const std::string& text, Quantity q) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || errno == ERANGE || !std::isfinite(value))
    throw UsageError(flag + ": '" + text + "' is not a number");
  const std::string_view suffix(end);
  if (suffix.empty()) return value;
  for (const auto& [name, factor] : suffixesOf(q))
    if (suffix == name) return value * factor;
  std::string accepted;
  for (const auto& [name, factor] : suffixesOf(q)) accepted += (accepted.empty() ? "" : ", ") + std::string(name);
  throw UsageError(flag + ": unknown unit '" + std::string(suffix) + "' in '" + text + "'" +
                   (accepted.empty() ? std::string(" (this value takes no unit)") : " (use " + accepted + ")"));
}

}  // namespace dsem::cli
