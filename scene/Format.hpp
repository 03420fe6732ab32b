#pragma once
// Numbers in messages and reports, formatted the same way everywhere.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace dsem {

// Six significant digits, as an ostream prints by default: "0.075", "1e+10", "nan".
inline std::string formatNumber(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// The shortest text (6 to 17 significant digits) that reads back as the same
// double: "0.075", not "0.074999999999999997".
inline std::string formatExact(double v) {
  char text[40];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

// One number through a printf format: formatWith("%+.2f %%", 1.234) is "+1.23 %".
inline std::string formatWith(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

}  // namespace dsem
