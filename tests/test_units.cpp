// Command-line quantities convert to SI exactly as their suffix says, and a
// wrong or unknown suffix is one clear error.
#include "apps/Commands.hpp"
#include "apps/Units.hpp"

#include <gtest/gtest.h>

namespace dsem::cli {
namespace {

TEST(Units, SuffixesConvertToSi) {
  EXPECT_DOUBLE_EQ(parseQuantity("--diameter", "75mm", Quantity::Length), 0.075);
  EXPECT_DOUBLE_EQ(parseQuantity("--diameter", "7.5cm", Quantity::Length), 0.075);
  EXPECT_DOUBLE_EQ(parseQuantity("--diameter", "0.075", Quantity::Length), 0.075);
  EXPECT_DOUBLE_EQ(parseQuantity("--sweep-radius", "50um", Quantity::Length), 5e-5);
  EXPECT_DOUBLE_EQ(parseQuantity("--bn", "50GPa", Quantity::Pressure), 5e10);
  EXPECT_DOUBLE_EQ(parseQuantity("--bn", "5e10", Quantity::Pressure), 5e10);
  EXPECT_DOUBLE_EQ(parseQuantity("--until-load", "2kN", Quantity::Force), 2000);
  EXPECT_DOUBLE_EQ(parseQuantity("--kn", "1e7N/m", Quantity::Stiffness), 1e7);
  EXPECT_DOUBLE_EQ(parseQuantity("--kn", "10MN/m", Quantity::Stiffness), 1e7);
  EXPECT_DOUBLE_EQ(parseQuantity("--density", "2.65g/cm3", Quantity::Density), 2650);
  EXPECT_DOUBLE_EQ(parseQuantity("--strain-rate", "0.5/s", Quantity::Rate), 0.5);
  EXPECT_DOUBLE_EQ(parseQuantity("--dt", "5ns", Quantity::Time), 5e-9);
  EXPECT_DOUBLE_EQ(parseQuantity("--beta", "70deg", Quantity::Angle), 70);
  EXPECT_DOUBLE_EQ(parseQuantity("--mu", "0.3", Quantity::Dimensionless), 0.3);
}

TEST(Units, WrongOrUnknownSuffixIsAClearError) {
  const struct {
    const char* text;
    Quantity q;
    const char* message;
  } cases[] = {
      {"75kN", Quantity::Length, "unknown unit 'kN' in '75kN' (use m, cm, mm, um)"},
      {"50gpa", Quantity::Pressure, "unknown unit 'gpa'"},
      {"0.3x", Quantity::Dimensionless, "this value takes no unit"},
      {"mm", Quantity::Length, "is not a number"},
      {"", Quantity::Length, "is not a number"},
      {"1e999", Quantity::Force, "is not a number"},
      {"nan", Quantity::Force, "is not a number"},
  };
  for (const auto& c : cases) {
    try {
      parseQuantity("--flag", c.text, c.q);
      ADD_FAILURE() << "accepted '" << c.text << "'";
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("--flag"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace dsem::cli
