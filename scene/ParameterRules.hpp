#pragma once
// The usual rules of an engine's checkOwnParameters() (and of the data's and
// the specimens' own checks), each throwing one ParameterError whose message
// names the engine (or owner), the field (its scene-file name), the value and
// the rule:
//
//   void PlatenLoader::checkOwnParameters(const Scene* scene) const {
//     const ParameterRules rules(*this);
//     rules.positive("strain_rate", strainRate, "1/s", "strainRate");
//     if (scene) rules.bodyIndex("top_platen", topPlaten, *scene, "topPlaten");
//   }
//
// throws "PlatenLoader: strain_rate = 0 must be > 0 and finite (1/s; strainRate = 0 in C++)".
// `member`, where given, is the C++ member's name when it differs from the
// field's, so that a message read by a C++ user and one read by a scene-file
// user each find the name they know.
#include "scene/Engine.hpp"
#include "scene/Format.hpp"
#include "scene/Scene.hpp"
#include "scene/Types.hpp"

#include <cmath>
#include <string>
#include <utility>

namespace dsem {

class ParameterRules {
 public:
  explicit ParameterRules(const Engine& engine) : engine_(engine.name()) {}
  // For what is not an engine: "material 0", "clock", "disc".
  explicit ParameterRules(std::string owner) : engine_(std::move(owner)) {}

  // Refuses `field`; `what` says what is wrong ("top_platen and bottom_platen are the same body").
  [[noreturn]] void fail(const std::string& field, const std::string& what, const std::string& value = "",
                         const std::string& rule = "") const {
    throw ParameterError(engine_, field, engine_ + ": " + what, value, rule);
  }

  // v > 0 and finite.
  void positive(const char* field, double v, const char* unit = nullptr, const char* member = nullptr) const {
    if (!(v > 0) || !std::isfinite(v)) refuse(field, formatNumber(v), "must be > 0 and finite", unit, member);
  }
  // v >= 0 and finite.
  void nonNegative(const char* field, double v, const char* unit = nullptr, const char* member = nullptr) const {
    if (!(v >= 0) || !std::isfinite(v)) refuse(field, formatNumber(v), "must be >= 0 and finite", unit, member);
  }
  // v in the interval from lo to hi, each end open or closed: "(0, 1]" is
  // openLow, closed high.
  void inInterval(const char* field, double v, double lo, bool openLow, double hi, bool openHigh,
                  const char* unit = nullptr, const char* member = nullptr) const {
    const bool low = openLow ? v > lo : v >= lo, high = openHigh ? v < hi : v <= hi;
    if (!(low && high))
      refuse(field, formatNumber(v),
             std::string("must be in ") + (openLow ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
                 (openHigh ? ")" : "]"),
             unit, member);
  }
  // An integer v >= least; `note` follows the rule ("0: automatic").
  void atLeast(const char* field, long v, long least, const char* note = nullptr, const char* member = nullptr) const {
    if (v < least) refuse(field, std::to_string(v), "must be >= " + std::to_string(least), note, member);
  }
  // A finite number or vector; `what` names it in the message where the
  // field is a list ("a reference position" of reference_positions).
  void finite(const char* field, double v, const char* what = nullptr) const {
    if (!std::isfinite(v))
      fail(field, std::string(what ? what : field) + " is " + formatNumber(v) + ", not a finite number");
  }
  void finite(const char* field, const Vec3& v, const char* what = nullptr) const {
    if (!v.allFinite()) fail(field, std::string(what ? what : field) + " has a component that is not a finite number");
  }
  // One of the scene's bodies.
  void bodyIndex(const char* field, long v, const Scene& scene, const char* member = nullptr) const {
    const long bodies = static_cast<long>(scene.bodies.size());
    if (v < 0 || v >= bodies)
      refuse(field, std::to_string(v), "is not one of the " + std::to_string(bodies) + " bodies", nullptr, member);
  }
  // A per-body array of stored state: empty (not computed yet) or one entry per body.
  void perBody(const char* field, std::size_t size, const Scene& scene, const char* what) const {
    if (size != 0 && size != scene.bodies.size())
      fail(field, std::string("its ") + what + " do not match the " + std::to_string(scene.bodies.size()) + " bodies");
  }

 private:
  // "<engine>: <field> = <value> <rule> (<unit>; <member> = <value> in C++)"
  [[noreturn]] void refuse(const char* field, const std::string& value, const std::string& rule, const char* unit,
                           const char* member) const {
    std::string what = std::string(field) + " = " + value + " " + rule;
    std::string aside = unit ? unit : "";
    if (member) aside += (aside.empty() ? "" : "; ") + std::string(member) + " = " + value + " in C++";
    if (!aside.empty()) what += " (" + aside + ")";
    fail(field, what, value, rule);
  }

  std::string engine_;
};

// The rules that two engines share for the same quantity: Cundall's damping
// in [0, 1) and the time step's fraction of its stability limit in (0, 1]
// (the NewtonIntegrator's own, and the one the QuasiStaticSolver hands over with).
inline void checkDamping(const ParameterRules& rules, const char* field, double v, const char* member) {
  rules.inInterval(field, v, 0, false, 1, true, "global damping", member);
}
inline void checkTimeStepSafety(const ParameterRules& rules, const char* field, double v, const char* member) {
  rules.inInterval(field, v, 0, true, 1, false, nullptr, member);
}

// The rules of a material's values (scene files, specimens and flags alike).
inline void checkMaterial(const Material& m, const std::string& owner = "material") {
  const ParameterRules rules(owner);
  rules.positive("density", m.density, "kg/m^3");
  rules.positive("kn", m.normalStiffness, "N/m");
  rules.nonNegative("kt", m.tangentialStiffness, "N/m");
  rules.inInterval("restitution", m.restitution, 0, true, 1, false);
  rules.nonNegative("friction", m.friction);
}

// The clock's time step: 0 is automatic (the integrator's choice).
inline void checkTimeStep(double dt, const std::string& owner = "clock") {
  if (!(dt >= 0) || !std::isfinite(dt))
    ParameterRules(owner).fail("dt", "dt = " + formatNumber(dt) + " must be >= 0 (0: automatic)", formatNumber(dt),
                               "must be >= 0 (0: automatic)");
}

}  // namespace dsem
