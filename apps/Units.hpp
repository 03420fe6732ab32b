#pragma once
// Command-line quantities: a number with an optional unit suffix, converted to
// SI at the edge ("75mm" -> 0.075, "50GPa" -> 5e10, "2kN" -> 2000). A bare number
// is taken as SI. A suffix of the wrong kind ("75kN" for a length) is an error.
#include <string>

namespace dsem::cli {

enum class Quantity { Length, Pressure, Force, Stiffness, Density, Rate, Time, Angle, EnergyPerArea, StiffnessPerArea, Dimensionless };

// The SI unit name, for help texts and messages ("m", "Pa", "N", ...).
const char* siUnit(Quantity q);

// Throws UsageError naming the flag, the text and the accepted suffixes.
double parseQuantity(const std::string& flag, const std::string& text, Quantity q);

}  // namespace dsem::cli
