// `dsem calibrate` for a material of the rock law: the micro-parameters are
// fitted to named figures of the rock (Table 1's E, nu, UCS and BTS; the
// CCNBD's peak and CMODs), each figure from its own test run (dsem ucs,
// dsem brazilian, dsem ccnbd). NLopt drives the search (apps/RockFit); each
// evaluation's runs go through the resumable pool of runs (apps/PointRuns),
// in a folder named by the parameters' values, so that a rerun of the same
// command replays the same search over finished runs and goes on where it
// stopped.
#include "apps/Commands.hpp"
#include "apps/Flags.hpp"
#include "apps/MaterialFiles.hpp"
#include "apps/OutputFolder.hpp"
#include "apps/PointRuns.hpp"
#include "apps/RockFit.hpp"
#include "apps/Units.hpp"
#include "io/Plots.hpp"
#include "io/RunOutput.hpp"
#include "scene/Format.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace dsem::cli {

namespace fs = std::filesystem;

namespace {

using Json = nlohmann::ordered_json;

Json rockJsonOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

const char* kRockCalibrateAbout =
    "Fits the rock law's micro-parameters to named figures of the rock: E, nu and the UCS from\n"
    "dsem ucs, the BTS from dsem brazilian, the CCNBD peak and CMOD at 2 kN from dsem ccnbd.\n"
    "A target is a value or a range with a weight; the misfit is the weighted sum of the squared\n"
    "relative misses (0 inside a range). NLopt's derivative-free methods search the logs of the\n"
    "free parameters. Each evaluation's runs go in DIR/points/<values>/; a rerun replays the\n"
    "search over the finished runs and goes on, so a calibration survives Ctrl-C and crashes.\n"
    "(A material of the paper's law, such as brisbane-tuff-eq2, gets the paper's grid calibration:\n"
    "dsem calibrate --material brisbane-tuff-eq2 --help.)";

const char* kRockCalibrateFooter =
    "Writes DIR/rock_fit.csv (one row per evaluation), DIR/fit.json (each parameter, each\n"
    "target's figure and residual), DIR/fit.png and DIR/calibrated.material.";

struct ParameterKind {
  const char* key;
  Quantity quantity;
  const char* unit;  // what calibrated.material writes after the number
  double ceiling;    // the highest value that makes sense (friction angle < 90 deg)
};

const ParameterKind kParameters[] = {{"bn", Quantity::Pressure, "Pa", INFINITY},
                                     {"bt", Quantity::Pressure, "Pa", INFINITY},
                                     {"tensile-strength", Quantity::Pressure, "Pa", INFINITY},
                                     {"cohesion", Quantity::Pressure, "Pa", INFINITY},
                                     {"friction-angle", Quantity::Angle, "deg", 60},
                                     {"fracture-energy-i", Quantity::EnergyPerArea, "J/m2", INFINITY},
                                     {"fracture-energy-ii", Quantity::EnergyPerArea, "J/m2", INFINITY},
                                     {"kn", Quantity::Stiffness, "N/m", INFINITY},
                                     {"kt", Quantity::Stiffness, "N/m", INFINITY},
                                     {"platen-stiffness", Quantity::StiffnessPerArea, "Pa/m", INFINITY}};

const ParameterKind& parameterKind(const std::string& key) {
  for (const auto& p : kParameters)
    if (key == p.key) return p;
  std::string all;
  for (const auto& p : kParameters) all += std::string(all.empty() ? "" : ", ") + p.key;
  throw UsageError("--free: '" + key + "' is not a parameter the fit can move (" + all + ")");
}

struct RockCalibrateSettings {
  PoolCommandFlags pool{"calibration", kDefaultMaterial, 0, {}};
  std::vector<FitTarget> targets;
  std::vector<std::string> free{"bn", "bt", "tensile-strength", "cohesion", "fracture-energy-i"};
  double spread = 2;  // each parameter within start / spread .. start x spread
  std::vector<std::pair<std::string, double>> fitWeights;  // --weight KEY=W, applied once the targets are known
  FitOptions fit;
  long particles = 800;      // dsem ucs and dsem brazilian
  long ccnbdParticles = 0;   // dsem ccnbd; 0: its default (the size people run)
  bool quiet = false;
};

// The test runs one evaluation needs, from the targets.
struct RunPlan {
  bool ucs = false, brazilian = false;
  std::map<double, bool> ccnbd;  // notch angle -> to failure (a peak is wanted), else to 2 kN
};

RunPlan planRuns(const std::vector<FitTarget>& targets) {
  RunPlan plan;
  for (const auto& t : targets) {
    switch (t.kind) {
      case FigureKind::YoungsModulus:
      case FigureKind::PoissonRatio:
      case FigureKind::Ucs: plan.ucs = true; break;
      case FigureKind::Bts:
      case FigureKind::BrazilianModulus: plan.brazilian = true; break;
      case FigureKind::CcnbdPeak: plan.ccnbd[t.beta] = true; break;
      case FigureKind::CcnbdCmod: plan.ccnbd.try_emplace(t.beta, false); break;
    }
  }
  return plan;
}

std::string ccnbdRunName(double beta) { return "ccnbd_b" + formatExact(beta); }

// A folder name for a set of values: FNV-1a of their text, so that the same
// values find the same runs.
std::string valuesHash(const std::vector<std::string>& flags) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& f : flags) {
    for (unsigned char c : f) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xff) * 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

class Evaluator {
 public:
  Evaluator(const RockCalibrateSettings& s, std::string identity) : s_(s), plan_(planRuns(s.targets)), identity_(std::move(identity)) {}

  struct Row {
    std::vector<double> values, figures;
    double misfit = 0;
    std::string folder;
  };

  // The targets' figures at these values of the free parameters (runs made
  // or found finished). Throws Interrupted when the pool was stopped.
  Row evaluate(const std::vector<double>& searched) {
    // Ten significant digits: exp(log(x)) is not x, and a run's flags should read as typed.
    std::vector<double> values;
    for (double v : searched) values.push_back(std::stod(csvNumber(v)));
    std::vector<std::string> flags;
    for (std::size_t i = 0; i < values.size(); ++i) flags.insert(flags.end(), {"--" + s_.free[i], formatExact(values[i])});
    Row row;
    row.values = values;
    row.folder = (fs::path("points") / valuesHash(flags)).string();
    const fs::path base = fs::path(s_.pool.out) / row.folder;
    std::vector<PointRun> runs;
    auto add = [&](const std::string& name, std::vector<std::string> args, long particles) {
      PointRun p;
      p.dir = (base / name).string();
      args.insert(args.begin() + 1, {"--material", s_.pool.material});
      args.insert(args.end(), flags.begin(), flags.end());
      if (particles > 0) args.insert(args.end(), {"--particles", std::to_string(particles)});
      args.insert(args.end(), {"--no-vtk", "--no-pictures", "--quiet", "--out", p.dir});
      args.insert(args.end(), s_.pool.passThrough.begin(), s_.pool.passThrough.end());
      p.args = args;
      p.label = "evaluation " + std::to_string(rows_.size() + 1) + ", " + name;
      p.identity = identity_;
      runs.push_back(p);
    };
    if (plan_.ucs) add("ucs", {"ucs"}, s_.particles);
    if (plan_.brazilian) add("brazilian", {"brazilian"}, s_.particles);
    for (const auto& [beta, toFailure] : plan_.ccnbd) {
      std::vector<std::string> a{"ccnbd", "--beta", formatExact(beta)};
      if (!toFailure) a.insert(a.end(), {"--until-load", "2000"});
      add(ccnbdRunName(beta), a, s_.ccnbdParticles);
    }
    PointPoolOptions pool;
    pool.jobs = s_.pool.jobs;
    pool.what = "runs";
    pool.who = "calibrate";
    pool.quiet = true;
    const PointPoolResult r = runPointPool(runs, pool);
    if (r.interrupted) throw Interrupted{};
    made_ += r.finished + r.failed;
    foundFinished_ += r.skipped;
    std::map<std::string, std::map<std::string, std::string>> summaries;
    for (const auto& p : runs)
      summaries[fs::path(p.dir).filename().string()] =
          pointFinished(p) ? readSummary((fs::path(p.dir) / "summary.json").string())
                           : std::map<std::string, std::string>{};
    for (const auto& t : s_.targets) row.figures.push_back(figureOf(t, summaries));
    row.misfit = targetMisfit(s_.targets, row.figures);
    rows_.push_back(row);
    return row;
  }

  const std::vector<Row>& rows() const { return rows_; }
  int runsMade() const { return made_; }
  int runsFoundFinished() const { return foundFinished_; }
  struct Interrupted {};

 private:
  static double figureOf(const FitTarget& t, std::map<std::string, std::map<std::string, std::string>>& sums) {
    switch (t.kind) {
      case FigureKind::YoungsModulus: return summaryNumber(sums["ucs"], "youngs_modulus_Pa");
      case FigureKind::PoissonRatio: return summaryNumber(sums["ucs"], "poisson_ratio");
      case FigureKind::Ucs: return summaryNumber(sums["ucs"], "ucs_Pa");
      case FigureKind::Bts: return summaryNumber(sums["brazilian"], "tensile_strength_Pa");
      case FigureKind::BrazilianModulus: return summaryNumber(sums["brazilian"], "youngs_modulus_Pa");
      case FigureKind::CcnbdPeak: {
        // A peak is a failure's: a disc that did not fail has none.
        auto& m = sums[ccnbdRunName(t.beta)];
        const bool failed = m.count("stop_reason") && m.at("stop_reason").rfind("failure", 0) == 0;
        return failed ? summaryNumber(m, "peak_load_N") : NAN;
      }
      case FigureKind::CcnbdCmod: return summaryNumber(sums[ccnbdRunName(t.beta)], "cmod_at_2000N_m");
    }
    return NAN;
  }

  const RockCalibrateSettings& s_;
  RunPlan plan_;
  std::string identity_;
  std::vector<Row> rows_;
  int made_ = 0, foundFinished_ = 0;
};

// A figure in the unit people read it in.
std::string shown(const FitTarget& t, double v) {
  if (!std::isfinite(v)) return "none";
  char b[64];
  switch (t.kind) {
    case FigureKind::YoungsModulus:
    case FigureKind::BrazilianModulus: std::snprintf(b, sizeof b, "%.4g GPa", v * 1e-9); break;
    case FigureKind::Ucs:
    case FigureKind::Bts: std::snprintf(b, sizeof b, "%.4g MPa", v * 1e-6); break;
    case FigureKind::CcnbdPeak: std::snprintf(b, sizeof b, "%.4g kN", v * 1e-3); break;
    case FigureKind::CcnbdCmod: std::snprintf(b, sizeof b, "%+.4g um", v * 1e6); break;
    case FigureKind::PoissonRatio: std::snprintf(b, sizeof b, "%.4g", v); break;
  }
  return b;
}

std::string aimText(const FitTarget& t) {
  return t.low == t.high ? shown(t, t.low) : shown(t, t.low) + " .. " + shown(t, t.high);
}

std::string csvTable(const RockCalibrateSettings& s, const std::vector<Evaluator::Row>& rows) {
  std::ostringstream csv;
  csv << "evaluation,misfit";
  for (const auto& k : s.free) csv << ',' << k;
  for (const auto& t : s.targets) csv << ',' << t.key;
  csv << ",folder\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    csv << i + 1 << ',' << csvNumber(rows[i].misfit);
    for (double v : rows[i].values) csv << ',' << csvNumber(v);
    for (double f : rows[i].figures) csv << ',' << csvNumber(f);
    csv << ',' << rows[i].folder << '\n';
  }
  return csv.str();
}

const char* kRockCalibratePlotScript = R"PY(
import csv, json, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
d = sys.argv[1]
fit = json.load(open(os.path.join(d, "fit.json")))
rows = list(csv.DictReader(open(os.path.join(d, "rock_fit.csv"))))
fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.6), gridspec_kw={"width_ratios": [1.3, 1]})
ts = fit["targets"]
for i, t in enumerate(ts):
    lo, hi = t["low"], t["high"]
    scale = 0.5 * (lo + hi)  # signed: a closing CMOD's target sits at 1 too
    y = len(ts) - 1 - i
    if hi > lo:
        a.barh(y, abs(hi - lo) / abs(scale), left=min(lo, hi) / scale if scale > 0 else hi / scale, height=0.5,
               color="tab:green", alpha=0.3)
    else:
        a.plot([lo / scale] * 2, [y - 0.3, y + 0.3], color="tab:green", lw=3)
    for key, mk, col, lab in (("start_figure", "o", "tab:gray", "start"), ("figure", "D", "k", "fitted")):
        v = t[key]
        if v is not None:
            a.plot(v / scale, y, mk, color=col, mfc="white" if key == "start_figure" else col,
                   label=lab if i == 0 else None)
a.set_yticks(range(len(ts)))
a.set_yticklabels(["%s (%s)" % (t["key"], t["aim"]) for t in reversed(ts)], fontsize=8)
a.axvline(1, color="0.8", lw=0.8)
a.set_xlabel("figure / middle of its target (green: the target)")
a.set_title("targets at the start and at the fit\n(ucs, brazilian: %s cells; ccnbd: %s)"
            % (fit["particles"], fit.get("ccnbd_particles", "its default")), fontsize=10)
a.legend(fontsize=8)
m = [float(r["misfit"]) for r in rows]
best = [min(m[: i + 1]) for i in range(len(m))]
b.semilogy(range(1, len(m) + 1), [max(v, 1e-8) for v in m], "o", ms=4, color="tab:blue", label="each evaluation")
b.semilogy(range(1, len(m) + 1), [max(v, 1e-8) for v in best], "-", color="k", label="best so far")
b.set_xlabel("evaluation")
b.set_ylabel("misfit  sum w r^2")
b.set_title("NLopt %s: %s" % (fit["algorithm"], fit["stop_reason"]), fontsize=10)
b.grid(alpha=0.3, which="both")
b.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(d, "fit.tmp.png"), dpi=130)
os.replace(os.path.join(d, "fit.tmp.png"), os.path.join(d, "fit.png"))
)PY";

// The free parameters at the material's values, each within its spread.
std::vector<FitParameter> startingPoint(const RockCalibrateSettings& s, const MaterialSet& base) {
  std::vector<FitParameter> out;
  for (const auto& key : s.free) {
    const ParameterKind& kind = parameterKind(key);
    const auto it = std::find_if(base.values.begin(), base.values.end(), [&](const auto& kv) { return kv.first == key; });
    if (it == base.values.end())
      throw UsageError("--free: the material '" + s.pool.material + "' sets no '" + key + "' to start from");
    FitParameter p;
    p.key = key;
    p.start = parseQuantity(key, it->second, kind.quantity);
    if (!(p.start > 0)) throw UsageError("--free: '" + key + "' must start > 0 to be fitted in its logarithm");
    p.lower = p.start / s.spread;
    p.upper = std::max(p.start, std::min(p.start * s.spread, kind.ceiling));
    out.push_back(p);
  }
  return out;
}

void printEvaluation(const RockCalibrateSettings& s, const std::vector<Evaluator::Row>& rows) {
  const auto& r = rows.back();
  double best = INFINITY;
  for (const auto& x : rows) best = std::min(best, x.misfit);
  std::printf("calibrate: evaluation %zu: misfit %.4g (best %.4g):", rows.size(), r.misfit, best);
  for (std::size_t k = 0; k < s.targets.size(); ++k)
    std::printf(" %s %s%s", s.targets[k].key.c_str(), shown(s.targets[k], r.figures[k]).c_str(),
                s.targets[k].met(r.figures[k]) ? "" : "*");
  std::printf("\n");
  std::fflush(stdout);
}

void printResult(const RockCalibrateSettings& s, const Evaluator::Row& start, const Evaluator::Row& best, const FitResult& result) {
  std::printf("calibrate: %d evaluation(s), %s; misfit %.4g at the start, %.4g at the fit\n", result.evaluations,
              result.stopReason.c_str(), start.misfit, best.misfit);
  for (std::size_t i = 0; i < s.free.size(); ++i)
    std::printf("calibrate:   %-18s %.6g -> %.6g %s\n", s.free[i].c_str(), start.values[i], best.values[i],
                parameterKind(s.free[i]).unit);
  for (std::size_t k = 0; k < s.targets.size(); ++k) {
    const auto& t = s.targets[k];
    std::printf("calibrate:   %-12s aim %-22s start %-12s fit %-12s residual %+.3f%s\n", t.key.c_str(),
                aimText(t).c_str(), shown(t, start.figures[k]).c_str(), shown(t, best.figures[k]).c_str(),
                t.residual(best.figures[k]), t.met(best.figures[k]) ? "" : "  (missed)");
  }
}

void writeResults(const RockCalibrateSettings& s, const MaterialSet& base, const std::vector<FitParameter>& parameters,
                  const std::vector<Evaluator::Row>& rows, const Evaluator::Row& best, const FitResult& result) {
  Json ps = Json::array();
  for (std::size_t i = 0; i < parameters.size(); ++i)
    ps.push_back(Json{{"key", parameters[i].key},
                      {"unit", parameterKind(parameters[i].key).unit},
                      {"start", parameters[i].start},
                      {"lower", parameters[i].lower},
                      {"upper", parameters[i].upper},
                      {"fitted", best.values[i]}});
  Json ts = Json::array();
  for (std::size_t k = 0; k < s.targets.size(); ++k) {
    const auto& t = s.targets[k];
    ts.push_back(Json{{"key", t.key},
                      {"aim", aimText(t)},
                      {"low", t.low},
                      {"high", t.high},
                      {"weight", t.weight},
                      {"start_figure", rockJsonOrNull(rows.front().figures[k])},
                      {"figure", rockJsonOrNull(best.figures[k])},
                      {"residual", t.residual(best.figures[k])},
                      {"met", t.met(best.figures[k])}});
  }
  const Json json{{"material", s.pool.material},
                  {"particles", s.particles},
                  {"ccnbd_particles", s.ccnbdParticles > 0 ? Json(s.ccnbdParticles) : Json("dsem ccnbd's default")},
                  {"algorithm", s.fit.algorithm},
                  {"evaluations", result.evaluations},
                  {"stop_reason", result.stopReason},
                  {"misfit_start", rows.front().misfit},
                  {"misfit", best.misfit},
                  {"folder", best.folder},
                  {"parameters", ps},
                  {"targets", ts}};
  writeFileAtomically((fs::path(s.pool.out) / "fit.json").string(),
                      json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
  std::ostringstream m;
  m << "# Written by dsem calibrate from the material '" << s.pool.material << "': ";
  for (std::size_t i = 0; i < s.free.size(); ++i) m << (i ? ", " : "") << s.free[i];
  m << " fitted (dsem ucs and brazilian at " << s.particles << " cells, dsem ccnbd at "
    << (s.ccnbdParticles > 0 ? std::to_string(s.ccnbdParticles) : std::string("its default")) << ")\n# to";
  for (const auto& t : s.targets) m << ' ' << t.key << ' ' << aimText(t) << ';';
  m << " misfit " << best.misfit << " (fit.json).\n";
  std::set<std::string> written;
  for (auto [key, value] : base.values) {
    const auto f = std::find(s.free.begin(), s.free.end(), key);
    if (f != s.free.end()) value = csvNumber(best.values[f - s.free.begin()]) + " " + parameterKind(key).unit;
    m << key << " = " << value << "\n";
  }
  writeFileAtomically((fs::path(s.pool.out) / "calibrated.material").string(), m.str());
}

void declareFlags(CLI::App& app, RockCalibrateSettings& s) {
  addPoolFlags(app, s.pool, "the rock material to start from, and the values held fixed");
  app.add_option("--target",
                 "a target, KEY=VALUE or KEY=LOW..HIGH (KEY: E, nu, ucs, bts, E-brazilian,\n"
                 "peak@BETA, cmod@BETA); repeat for each. Default: E=19GPa..25GPa nu=0.22..0.26\n"
                 "ucs=97MPa..205MPa bts=8MPa..15MPa peak@0=4.5kN..5.5kN cmod@0=5um\n"
                 "cmod@70=-9um")
      ->type_name("KEY=AIM")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->each([&s](const std::string& t) { s.targets.push_back(parseFitTarget("--target", t)); });
  textFlag(app, "--targets", "FILE", "the targets from a JSON file ({\"targets\": [{\"key\", \"min\", \"max\" or \"value\", \"weight\"}])",
           [&s](const std::string& path) {
             const auto more = readFitTargets(path);
             s.targets.insert(s.targets.end(), more.begin(), more.end());
           });
  app.add_option("--weight", "a target's weight, KEY=W (default 1)")
      ->type_name("KEY=W")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->each([&s](const std::string& t) {
        const auto eq = t.find('=');
        if (eq == std::string::npos) throw UsageError("--weight must be KEY=W, such as bts=2, not '" + t + "'");
        s.fitWeights.emplace_back(t.substr(0, eq), parseQuantity("--weight", t.substr(eq + 1), Quantity::Dimensionless));
      });
  textFlag(app, "--free", "LIST", "the parameters the fit moves (default bn,bt,tensile-strength,cohesion,fracture-energy-i)",
           [&s](const std::string& text) {
             std::vector<std::string> keys;
             std::stringstream in(text);
             for (std::string k; std::getline(in, k, ',');) {
               if (k.empty()) continue;
               parameterKind(k);
               if (std::find(keys.begin(), keys.end(), k) != keys.end()) throw UsageError("--free: '" + k + "' twice");
               keys.push_back(k);
             }
             if (keys.empty()) throw UsageError("--free needs at least one parameter");
             s.free = keys;
           });
  textFlag(app, "--spread", "F", "each parameter stays within start / F .. start x F (default 2)",
           [&s](const std::string& text) {
             const double f = parseQuantity("--spread", text, Quantity::Dimensionless);
             if (!(f > 1 && f <= 100)) throw UsageError("--spread must be in (1, 100]");
             s.spread = f;
           });
  choiceFlag(app, "--algorithm", fitAlgorithms(), "NLopt's derivative-free method (default bobyqa)",
             [&s](std::size_t k) { s.fit.algorithm = fitAlgorithms()[k]; });
  integerFlag(app, "--max-evaluations", "N", "evaluations at most (default 40)", [&s](long n) {
    if (n < 1 || n > 10000) throw UsageError("--max-evaluations must be in [1, 10000]");
    s.fit.maxEvaluations = static_cast<int>(n);
  });
  integerFlag(app, "--particles", "N", "cells of the dsem ucs and dsem brazilian specimens (default 800)", [&s](long n) {
    checkParticlesFlag("--particles", n);
    s.particles = n;
  });
  integerFlag(app, "--ccnbd-particles", "N",
              "cells of the dsem ccnbd discs (default: dsem ccnbd's, the size it runs at)", [&s](long n) {
                checkParticlesFlag("--ccnbd-particles", n);
                s.ccnbdParticles = n;
              });
  switchFlag(app, "--quiet", "only the result", [&s] { s.quiet = true; });
}

}  // namespace

int rockCalibrateCommand(const Args& argsIn) {
  RockCalibrateSettings s;
  const Args args = splitPassThrough(argsIn, s.pool);
  const auto app = commandApp("calibrate", "usage: dsem calibrate [flags] [-- flags for every run]", kRockCalibrateAbout, kRockCalibrateFooter);
  declareFlags(*app, s);
  if (parseFlags(*app, args, "dsem calibrate --help; flags for the runs go after --")) return 0;
  if (s.targets.empty()) s.targets = defaultRockTargets();
  for (const auto& [key, w] : s.fitWeights) {
    bool found = false;
    for (auto& t : s.targets)
      if (t.key == key) t.weight = w, found = true;
    if (!found) throw UsageError("--weight: no target '" + key + "'");
  }
  const MaterialSet base = loadMaterial(s.pool.material);
  const std::vector<FitParameter> parameters = startingPoint(s, base);
  // What the runs take from the material besides the free values.
  MaterialSet held = base;
  std::erase_if(held.values, [&](const auto& kv) {
    return std::find(s.free.begin(), s.free.end(), kv.first) != s.free.end();
  });
  held.name = "held fixed";  // the values decide the runs, not the file's name
  const auto lock = lockOutputFolder(s.pool.out);
  fs::create_directories(fs::path(s.pool.out) / "points");
  Evaluator evaluator(s, materialFingerprint(held));
  const auto objective = [&](const std::vector<double>& values) {
    const auto row = evaluator.evaluate(values);
    const auto& rows = evaluator.rows();
    writeFileAtomically((fs::path(s.pool.out) / "rock_fit.csv").string(), csvTable(s, rows));
    if (!s.quiet) printEvaluation(s, rows);
    return row.misfit;
  };
  FitResult result;
  try {
    result = minimiseMisfit(parameters, objective, s.fit);
  } catch (const Evaluator::Interrupted&) {
    std::printf("calibrate: interrupted; run the same command again to go on\n");
    return 130;
  }
  const auto& rows = evaluator.rows();
  if (rows.empty()) {
    std::fprintf(stderr, "dsem calibrate: the search made no evaluation (NLopt: %s)\n", result.stopReason.c_str());
    return 1;
  }
  if (result.failed)
    std::fprintf(stderr, "dsem calibrate: warning: NLopt stopped with an error (%s); the best evaluation is kept\n",
                 result.stopReason.c_str());
  const auto best = std::min_element(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return a.misfit < b.misfit;
  });
  writeResults(s, base, parameters, rows, *best, result);
  printResult(s, rows.front(), *best, result);
  std::printf("calibrate: %d run(s) made, %d found finished earlier\n", evaluator.runsMade(),
              evaluator.runsFoundFinished());
  const std::string plotError = runPlotScript(s.pool.out, "plot_fit.py", kRockCalibratePlotScript, {s.pool.out});
  if (!plotError.empty()) std::fprintf(stderr, "dsem calibrate: warning: no picture: %s\n", plotError.c_str());
  std::printf("calibrate: wrote %s/rock_fit.csv, fit.json, calibrated.material%s\n", s.pool.out.c_str(),
              plotError.empty() ? " and fit.png" : "");
  return 0;
}

}  // namespace dsem::cli
