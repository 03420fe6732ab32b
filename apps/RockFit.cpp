#include "apps/RockFit.hpp"

#include "apps/Commands.hpp"
#include "apps/Units.hpp"

#include <nlopt.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace dsem::cli {

namespace {

struct KindName {
  const char* key;
  FigureKind kind;
  Quantity quantity;
};

// "peak@" and "cmod@" take a notch angle after the @.
const KindName kKinds[] = {{"E", FigureKind::YoungsModulus, Quantity::Pressure},
                           {"nu", FigureKind::PoissonRatio, Quantity::Dimensionless},
                           {"ucs", FigureKind::Ucs, Quantity::Pressure},
                           {"bts", FigureKind::Bts, Quantity::Pressure},
                           {"E-brazilian", FigureKind::BrazilianModulus, Quantity::Pressure},
                           {"peak@", FigureKind::CcnbdPeak, Quantity::Force},
                           {"cmod@", FigureKind::CcnbdCmod, Quantity::Length}};

const char* kKeyList = "E, nu, ucs, bts, E-brazilian, peak@BETA or cmod@BETA";

// The target's kind and angle from its key; throws UsageError.
FitTarget targetOfKey(const std::string& where, const std::string& key, Quantity& quantity) {
  FitTarget t;
  t.key = key;
  for (const auto& k : kKinds) {
    const std::string name = k.key;
    const bool angled = name.back() == '@';
    if (angled ? key.rfind(name, 0) == 0 : key == name) {
      t.kind = k.kind;
      quantity = k.quantity;
      if (angled) {
        const std::string angle = key.substr(name.size());
        if (angle.empty()) throw UsageError(where + ": '" + key + "' needs a notch angle, such as " + name + "0");
        t.beta = parseQuantity(where, angle, Quantity::Angle);
        if (!(t.beta >= 0 && t.beta <= 90))
          throw UsageError(where + ": the notch angle of '" + key + "' must be in [0, 90] deg");
      }
      return t;
    }
  }
  throw UsageError(where + ": unknown target '" + key + "' (the targets are " + kKeyList + ")");
}

bool hasLetters(const std::string& s) {
  return std::any_of(s.begin(), s.end(), [](unsigned char c) { return std::isalpha(c); });
}

// The unit suffix of a quantity text: what follows its number.
std::string unitSuffix(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size() && (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.' || s[i] == '-' ||
                          s[i] == '+' || ((s[i] == 'e' || s[i] == 'E') && i > 0 && i + 1 < s.size() &&
                                          (std::isdigit(static_cast<unsigned char>(s[i + 1])) || s[i + 1] == '-'))))
    ++i;
  return s.substr(i);
}

void checkTarget(const std::string& where, const FitTarget& t) {
  if (!(std::isfinite(t.low) && std::isfinite(t.high)))
    throw UsageError(where + ": the target '" + t.key + "' needs finite bounds");
  if (t.low > t.high) throw UsageError(where + ": the range of '" + t.key + "' has its lower end above its upper");
  if (t.low + t.high == 0) throw UsageError(where + ": the target '" + t.key + "' centred on zero has no relative miss");
  if (!(t.weight >= 0 && std::isfinite(t.weight)))
    throw UsageError(where + ": the weight of '" + t.key + "' must be >= 0");
}

}  // namespace

double FitTarget::residual(double figure) const {
  if (!std::isfinite(figure)) return kMissingFigureResidual;
  const double scale = std::abs(0.5 * (low + high));
  if (figure < low) return (figure - low) / scale;
  if (figure > high) return (figure - high) / scale;
  return 0;
}

bool FitTarget::met(double figure) const {
  if (!std::isfinite(figure)) return false;
  if (low == high) return std::abs(figure - low) <= 0.01 * std::abs(low);
  return figure >= low && figure <= high;
}

FitTarget parseFitTarget(const std::string& flag, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw UsageError(flag + " must be KEY=VALUE or KEY=LOW..HIGH, such as E=19GPa..25GPa, not '" + text + "'");
  Quantity q;
  FitTarget t = targetOfKey(flag, text.substr(0, eq), q);
  const std::string value = text.substr(eq + 1);
  const auto dots = value.find("..");
  if (dots == std::string::npos) {
    t.low = t.high = parseQuantity(flag, value, q);
  } else {
    std::string lo = value.substr(0, dots);
    const std::string hi = value.substr(dots + 2);
    if (!hasLetters(lo) && hasLetters(hi)) lo += unitSuffix(hi);
    t.low = parseQuantity(flag, lo, q);
    t.high = parseQuantity(flag, hi, q);
  }
  checkTarget(flag, t);
  return t;
}

std::vector<FitTarget> defaultRockTargets() {
  std::vector<FitTarget> t;
  for (const char* s : {"E=19GPa..25GPa", "nu=0.22..0.26", "ucs=97MPa..205MPa", "bts=8MPa..15MPa", "peak@0=4.5kN..5.5kN",
                        "cmod@0=5um", "cmod@70=-9um"})
    t.push_back(parseFitTarget("default target", s));
  return t;
}

std::vector<FitTarget> readFitTargets(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UsageError("--targets: cannot read '" + path + "'");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw UsageError("--targets: '" + path + "' is not JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("targets") || !j["targets"].is_array() || j["targets"].empty())
    throw UsageError("--targets: '" + path + "' needs a non-empty array \"targets\"");
  std::vector<FitTarget> out;
  std::size_t k = 0;
  for (const auto& e : j["targets"]) {
    const std::string where = "--targets: '" + path + "' target " + std::to_string(++k);
    if (!e.is_object() || !e.contains("key") || !e["key"].is_string())
      throw UsageError(where + " needs a \"key\" (" + kKeyList + ")");
    Quantity q;
    FitTarget t = targetOfKey(where, e["key"].get<std::string>(), q);
    auto number = [&](const char* field) {
      const auto& v = e[field];
      if (v.is_number()) return v.get<double>();
      if (v.is_string()) return parseQuantity(where + " \"" + field + "\"", v.get<std::string>(), q);
      throw UsageError(where + ": \"" + field + "\" must be a number or a quantity text");
    };
    const bool value = e.contains("value"), range = e.contains("min") || e.contains("max");
    if (value == range) throw UsageError(where + " needs either \"value\" or both \"min\" and \"max\"");
    if (value) {
      t.low = t.high = number("value");
    } else {
      if (!e.contains("min") || !e.contains("max")) throw UsageError(where + " needs both \"min\" and \"max\"");
      t.low = number("min");
      t.high = number("max");
    }
    if (e.contains("weight")) {
      if (!e["weight"].is_number()) throw UsageError(where + ": \"weight\" must be a number");
      t.weight = e["weight"].get<double>();
    }
    checkTarget(where, t);
    out.push_back(t);
  }
  return out;
}

double targetMisfit(const std::vector<FitTarget>& targets, const std::vector<double>& figures) {
  if (figures.size() != targets.size()) throw std::invalid_argument("targetMisfit: one figure per target is needed");
  double f = 0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const double r = targets[k].residual(figures[k]);
    f += targets[k].weight * r * r;
  }
  return f;
}

const std::vector<std::string>& fitAlgorithms() {
  static const std::vector<std::string> names{"bobyqa", "neldermead", "sbplx", "cobyla"};
  return names;
}

namespace {

nlopt_algorithm algorithmOf(const std::string& name) {
  if (name == "bobyqa") return NLOPT_LN_BOBYQA;
  if (name == "neldermead") return NLOPT_LN_NELDERMEAD;
  if (name == "sbplx") return NLOPT_LN_SBPLX;
  if (name == "cobyla") return NLOPT_LN_COBYLA;
  throw std::invalid_argument("unknown fit algorithm '" + name + "'");
}

const char* resultText(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS: return "converged";
    case NLOPT_STOPVAL_REACHED: return "the misfit reached its stop value";
    case NLOPT_FTOL_REACHED: return "the misfit stopped changing";
    case NLOPT_XTOL_REACHED: return "the parameters stopped moving (relative tolerance)";
    case NLOPT_MAXEVAL_REACHED: return "the evaluation limit was reached";
    case NLOPT_MAXTIME_REACHED: return "the time limit was reached";
    case NLOPT_ROUNDOFF_LIMITED: return "round-off limited";
    case NLOPT_FORCED_STOP: return "stopped";
    case NLOPT_OUT_OF_MEMORY: return "out of memory";
    case NLOPT_INVALID_ARGS: return "invalid arguments";
    default: return "failed";
  }
}

struct Search {
  const std::function<double(const std::vector<double>&)>* objective;
  std::vector<double> best;
  double bestMisfit = std::numeric_limits<double>::infinity();
  int evaluations = 0;
  std::exception_ptr error;
  nlopt_opt opt = nullptr;
};

// NLopt's C callback: x is the log of each parameter. No exception may cross
// into C, so one is kept and the search forced to stop.
double logObjective(unsigned n, const double* x, double* /*gradient: none, derivative-free*/, void* data) {
  auto& s = *static_cast<Search*>(data);
  if (s.error) return 1e30;  // stopped: no further runs
  std::vector<double> p(n);
  for (unsigned i = 0; i < n; ++i) p[i] = std::exp(x[i]);
  try {
    double f = (*s.objective)(p);
    if (!std::isfinite(f)) f = 1e30;
    ++s.evaluations;
    if (f < s.bestMisfit) s.bestMisfit = f, s.best = p;
    return f;
  } catch (...) {
    s.error = std::current_exception();
    nlopt_force_stop(s.opt);
    return 1e30;
  }
}

}  // namespace

FitResult minimiseMisfit(const std::vector<FitParameter>& parameters,
                         const std::function<double(const std::vector<double>&)>& objective, const FitOptions& options) {
  const unsigned n = static_cast<unsigned>(parameters.size());
  if (n == 0) throw std::invalid_argument("the fit needs at least one free parameter");
  std::vector<double> x(n), lo(n), hi(n), step(n, options.initialStep);
  for (unsigned i = 0; i < n; ++i) {
    const auto& p = parameters[i];
    if (!(p.lower > 0 && p.lower <= p.start && p.start <= p.upper && std::isfinite(p.upper)))
      throw std::invalid_argument("the fit parameter '" + p.key + "' needs 0 < lower <= start <= upper");
    x[i] = std::log(p.start);
    lo[i] = std::log(p.lower);
    hi[i] = std::log(p.upper);
    // A first step that stays inside the box (BOBYQA asks for it).
    step[i] = std::min(step[i], 0.5 * std::max(hi[i] - x[i], x[i] - lo[i]));
    if (!(step[i] > 0)) step[i] = options.initialStep;
  }
  Search s;
  s.objective = &objective;
  s.opt = nlopt_create(algorithmOf(options.algorithm), n);
  if (!s.opt) throw std::runtime_error("NLopt could not create the search");
  nlopt_set_min_objective(s.opt, logObjective, &s);
  nlopt_set_lower_bounds(s.opt, lo.data());
  nlopt_set_upper_bounds(s.opt, hi.data());
  nlopt_set_initial_step(s.opt, step.data());
  nlopt_set_maxeval(s.opt, std::max(1, options.maxEvaluations));
  // In the logs, an absolute tolerance is a relative one on the parameter.
  nlopt_set_xtol_abs1(s.opt, std::log1p(options.relativeTolerance));
  double minf = 0;
  const nlopt_result r = nlopt_optimize(s.opt, x.data(), &minf);
  nlopt_destroy(s.opt);
  if (s.error) std::rethrow_exception(s.error);
  FitResult result;
  result.best = s.best;
  result.misfit = s.bestMisfit;
  result.evaluations = s.evaluations;
  result.stopReason = resultText(r);
  result.failed = r < 0 && r != NLOPT_FORCED_STOP;
  return result;
}

}  // namespace dsem::cli
