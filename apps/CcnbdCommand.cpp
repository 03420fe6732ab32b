// `dsem ccnbd`: build the Cracked Chevron Notched Brazilian Disc test and run it
// to failure (or to a target load), writing history.csv, cracks.csv,
// summary.json and the pictures to --out.
#include "apps/Commands.hpp"
#include "apps/Units.hpp"
#include "engines/CmodRecorder.hpp"
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "engines/PlatenLoader.hpp"
#include "io/Plots.hpp"
#include "io/RunOutput.hpp"
#include "scene/CcnbdTest.hpp"
#include "scene/Scene.hpp"

#include <omp.h>

#include <csignal>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>
#include <vector>

namespace dsem::cli {

namespace {

using Clock = std::chrono::steady_clock;

// Ctrl-C (SIGINT) or SIGTERM ends the run after the current step, and the run
// still writes all its files, marked as interrupted: hours of loading are not
// lost to a stop. A second signal kills at once (the default action).
volatile std::sig_atomic_t stopRequested = 0;
extern "C" void requestStop(int sig) {
  stopRequested = sig;
  std::signal(sig, SIG_DFL);
}

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

std::string shortNumber(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

struct RunSettings {
  CcnbdTestOptions test;
  std::string out;
  long historyEvery = 0;   // steps between history rows; 0 = automatic
  // Platen closure / D at which an unfinished run stops: 0.3 % is 225 um on the
  // default disc, half again past the furthest any run here got without failing.
  double maxStrain = 0.003;
  long maxSteps = 0;       // 0 = from maxStrain
  bool quiet = false;
  int threads = 0;
};

// One row of the flag table: the help text is generated from it, so every flag
// is listed with its unit and default.
struct QuantityFlag {
  const char* name;
  Quantity quantity;
  const char* meaning;
  double* target;
  std::function<void(double)> check;
};

std::string helpText(const std::vector<QuantityFlag>& flags, const RunSettings& s) {
  std::ostringstream os;
  os << "usage: dsem ccnbd [flags]\n"
        "Builds a CCNBD specimen of bonded sphero-prisms between two rigid platens and loads it\n"
        "at a constant strain rate until it fails (the load falls below half its peak).\n"
        "Values are SI; a unit suffix converts (75mm, 50GPa, 2kN, 1e7N/m, 2.65g/cm3, 5ns).\n\n";
  os << "  --out DIR                 output directory (default ccnbd_beta<BETA>)\n";
  os << "  --particles N             target number of cells (default " << s.test.specimen.mesh.targetCells
     << "; the mesh lands within 3 %)\n";
  os << "  --seed N                  mesh seed (default " << s.test.specimen.mesh.seed << ")\n";
  os << "  --criterion linear|quadratic  bond failure: paper Eq. 2 (default) or Eq. 1\n";
  for (const auto& f : flags) {
    std::string left = std::string("  --") + f.name + " " + siUnit(f.quantity);
    left.resize(std::max<std::size_t>(left.size() + 1, 28), ' ');
    os << left << f.meaning << " (default " << shortNumber(*f.target) << ")\n";
  }
  os << "  --compression-breaks yes|no  whether compressive bond strain counts in the criterion\n"
        "                            (default yes: |eps_n|, paper Eq. 2 as written; no: tension only)\n";
  os << "  --until-failure           stop when the load falls below half its peak (the default)\n";
  os << "  --until-load N            stop when the load reaches N newtons instead\n";
  os << "  --max-strain -            stop unfinished at this platen closure / D (default " << s.maxStrain << ")\n";
  os << "  --history-every N         steps between history rows (default: 5,000 rows at the --max-strain cap)\n";
  os << "  --threads N               OpenMP threads (default: all cores)\n";
  os << "  --quiet                   no progress lines\n\n";
  os << "Writes DIR/history.csv, cracks.csv, summary.json, load_cmod.png and cracks.png.\n"
        "Exit status: 0 finished, 1 error, 2 bad input, 3 numerical stability stop,\n"
        "4 stopped at --max-strain before failure or the target load, 130 interrupted\n"
        "(Ctrl-C or SIGTERM ends the run after the current step and still writes every file).\n";
  return os.str();
}

void positive(const char* what, double v) {
  if (!(v > 0) || !std::isfinite(v)) throw UsageError(std::string("--") + what + " must be > 0");
}
void nonNegative(const char* what, double v) {
  if (!(v >= 0) || !std::isfinite(v)) throw UsageError(std::string("--") + what + " must be >= 0");
}

// Where the first crack appears: the distance from a break to the nearest notch
// tip (the ends of the notch's long axis), m.
double distanceToNotchTip(const DiscGeometry& g, const Vec3& p) {
  const Eigen::Vector2d axis = notchFrame(g).axis;
  const Eigen::Vector2d q(p.x(), p.y());
  return std::min((q - g.notchHalfLength * axis).norm(), (q + g.notchHalfLength * axis).norm());
}

}  // namespace

int ccnbdCommand(const Args& args) {
  RunSettings s;
  CcnbdTestOptions& t = s.test;
  DiscGeometry& g = t.specimen.geometry;
  Material& m = t.specimen.material;
  // Material's defaults are the paper's Table 4 and the tuff's density.

  const std::vector<QuantityFlag> flags = {
      {"beta", Quantity::Angle, "notch angle from the loading axis", &g.notchAngleDeg,
       [](double v) { if (!(v >= -90 && v <= 180)) throw UsageError("--beta must be in [-90, 180] deg"); }},
      {"diameter", Quantity::Length, "disc diameter D", &g.diameter, [](double v) { positive("diameter", v); }},
      {"thickness", Quantity::Length, "disc thickness B", &g.thickness, [](double v) { positive("thickness", v); }},
      {"notch-width", Quantity::Length, "notch width w", &g.notchWidth, [](double v) { positive("notch-width", v); }},
      {"notch-half-length", Quantity::Length, "notch half-length a", &g.notchHalfLength,
       [](double v) { positive("notch-half-length", v); }},
      {"sweep-radius", Quantity::Length, "particle sweep radius r (bond length 2r)", &t.specimen.sweepRadius,
       [](double v) { positive("sweep-radius", v); }},
      {"kn", Quantity::Stiffness, "contact normal stiffness per feature pair", &m.normalStiffness,
       [](double v) { positive("kn", v); }},
      {"kt", Quantity::Stiffness, "contact tangential stiffness per feature pair", &m.tangentialStiffness,
       [](double v) { positive("kt", v); }},
      {"restitution", Quantity::Dimensionless, "contact restitution e", &m.restitution,
       [](double v) { if (!(v > 0 && v <= 1)) throw UsageError("--restitution must be in (0, 1]"); }},
      {"mu", Quantity::Dimensionless, "contact friction coefficient", &m.friction, [](double v) { nonNegative("mu", v); }},
      {"bn", Quantity::Pressure, "bond normal modulus Bn", &t.bondNormalModulus, [](double v) { positive("bn", v); }},
      {"bt", Quantity::Pressure, "bond tangential modulus Bt", &t.bondTangentialModulus,
       [](double v) { positive("bt", v); }},
      {"eps-th", Quantity::Dimensionless, "bond failure strain threshold", &t.strainThreshold,
       [](double v) { if (!(v > 0 && v < 1)) throw UsageError("--eps-th must be in (0, 1)"); }},
      {"density", Quantity::Density, "particle density", &m.density, [](double v) { positive("density", v); }},
      {"strain-rate", Quantity::Rate, "platen closing speed / D", &t.strainRate,
       [](double v) { positive("strain-rate", v); }},
      {"dt", Quantity::Time, "time step, 0 = automatic (--dt-safety x stability limit)", &t.timeStep,
       [](double v) { nonNegative("dt", v); }},
      {"dt-safety", Quantity::Dimensionless, "automatic time step / stability limit", &t.timeStepSafety,
       [](double v) { if (!(v > 0 && v <= 1)) throw UsageError("--dt-safety must be in (0, 1]"); }},
  };

  bool outGiven = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(helpText(flags, s).c_str(), stdout);
      return 0;
    }
    bool matched = false;
    for (const auto& f : flags) {
      if (a == std::string("--") + f.name) {
        const double v = parseQuantity(a, value(), f.quantity);
        f.check(v);
        *f.target = v;
        matched = true;
        break;
      }
    }
    if (matched) continue;
    if (a == "--out") {
      s.out = value();
      outGiven = true;
    } else if (a == "--particles") {
      const long n = parseInteger(a, value());
      if (n < 20 || n > 2000000) throw UsageError("--particles must be in [20, 2000000]");
      t.specimen.mesh.targetCells = static_cast<int>(n);
    } else if (a == "--seed") {
      const long n = parseInteger(a, value());
      if (n < 0) throw UsageError("--seed must be >= 0");
      t.specimen.mesh.seed = static_cast<std::uint64_t>(n);
    } else if (a == "--criterion") {
      const std::string c = value();
      if (c == "linear") t.criterion = FailureCriterion::Linear;
      else if (c == "quadratic") t.criterion = FailureCriterion::Quadratic;
      else throw UsageError("--criterion must be linear or quadratic, not '" + c + "'");
    } else if (a == "--compression-breaks") {
      const std::string c = value();
      if (c == "yes") t.compressionCountsTowardFailure = true;
      else if (c == "no") t.compressionCountsTowardFailure = false;
      else throw UsageError("--compression-breaks must be yes or no, not '" + c + "'");
    } else if (a == "--until-failure") {
      t.targetLoad = 0;
    } else if (a == "--until-load") {
      t.targetLoad = parseQuantity(a, value(), Quantity::Force);
      positive("until-load", t.targetLoad);
    } else if (a == "--max-strain") {
      s.maxStrain = parseQuantity(a, value(), Quantity::Dimensionless);
      if (!(s.maxStrain > 0 && s.maxStrain <= 0.5)) throw UsageError("--max-strain must be in (0, 0.5]");
    } else if (a == "--history-every") {
      s.historyEvery = parseInteger(a, value());
      if (s.historyEvery < 1) throw UsageError("--history-every must be >= 1");
    } else if (a == "--threads") {
      const long n = parseInteger(a, value());
      if (n < 1 || n > 1024) throw UsageError("--threads must be in [1, 1024]");
      s.threads = static_cast<int>(n);
    } else if (a == "--quiet") {
      s.quiet = true;
    } else {
      throw UsageError("unknown flag '" + a + "' (see dsem ccnbd --help)");
    }
  }
  if (!outGiven) s.out = "ccnbd_beta" + shortNumber(g.notchAngleDeg);
  if (s.threads > 0) omp_set_num_threads(s.threads);

  // Every input is checked before anything is built or written.
  try {
    validateDiscInputs(g, t.specimen.mesh);
    validateCcnbdTestOptions(t);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

  Scene scene;
  scene.log = s.quiet ? nullptr : &std::cout;
  const auto tBuild = Clock::now();
  CcnbdTest test;
  try {
    test = buildCcnbdTest(scene, t);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const Specimen& sp = test.specimen;
  PlatenLoader& loader = *test.loader;
  scene.prepare();
  const double buildWall = seconds(tBuild, Clock::now());
  const double dt = scene.clock.dt;
  const long particles = static_cast<long>(sp.particleBodies.size());

  const double closing = loader.closingSpeed();
  const long stepCap = static_cast<long>(std::min(4e9, std::ceil(s.maxStrain * g.diameter / (closing * dt))));
  if (s.historyEvery == 0) s.historyEvery = std::max(1L, stepCap / 5000);  // at most ~5,000 rows

  std::filesystem::create_directories(s.out);
  const std::string criterionName = t.criterion == FailureCriterion::Linear ? "linear" : "quadratic";
  std::printf("ccnbd: beta %g deg, D %g mm, B %g mm, notch %g x %g mm, %ld particles, %d bonds, %d thread(s)\n",
              g.notchAngleDeg, g.diameter * 1e3, g.thickness * 1e3, 2 * g.notchHalfLength * 1e3, g.notchWidth * 1e3,
              particles, sp.bondCount, omp_get_max_threads());
  std::printf("ccnbd: Kn %g N/m, Kt %g N/m, e %g, mu %g, Bn %g Pa, Bt %g Pa, eps_th %g (%s), r %g m, built in %.2f s\n",
              m.normalStiffness, m.tangentialStiffness, m.restitution, m.friction, t.bondNormalModulus,
              t.bondTangentialModulus, t.strainThreshold, criterionName.c_str(), t.specimen.sweepRadius, buildWall);
  std::printf("ccnbd: strain rate %g 1/s (platens close at %g m/s), %s, output in %s\n", t.strainRate, closing,
              t.targetLoad > 0 ? ("until " + shortNumber(t.targetLoad) + " N").c_str() : "until failure",
              s.out.c_str());
  std::fflush(stdout);

  HistoryWriter history(s.out);
  std::vector<std::array<double, 2>> elastic;  // (load, CMOD) at history rows before the first break
  auto cmodNow = [&] { return test.cmod ? test.cmod->cmod() : 0.0; };
  auto countBreaks = [&](long& m1, long& m2) {
    m1 = m2 = 0;
    for (const auto& b : scene.bonds.breaks) (b.mode == BreakMode::ModeI ? m1 : m2)++;
  };
  auto appendRow = [&] {
    HistoryRow row;
    row.step = scene.clock.step;
    row.time_s = scene.clock.time;
    row.platen_disp_m = loader.platenDisplacement();
    row.load_N = loader.load();
    row.load_top_N = loader.loadTop();
    row.load_bottom_N = loader.loadBottom();
    row.cmod_m = cmodNow();
    countBreaks(row.broken_mode1, row.broken_mode2);
    row.kinetic_J = scene.kineticEnergyOfFreeBodies();  // the specimen; the platens move as prescribed
    history.append(row);
    // Before the first break the response should be linear: keep the samples.
    if (scene.bonds.breaks.empty()) elastic.push_back({row.load_N, row.cmod_m});
  };

  // Read off every step: the state at the peak, and the CMOD where the load first reaches each mark (interpolated between steps).
  // 2 kN is the paper's calibration load; the lower ones read the elastic part of
  // specimens that fail before it.
  const double markLoad = 2000;
  const std::array<double, 4> marks = {500, 1000, 1500, markLoad};
  std::array<double, 4> cmodAtMarks;
  cmodAtMarks.fill(NAN);
  double prevLoad = 0, prevCmod = 0;
  double peakCmod = 0, peakDisp = 0;
  long peakStep = 0;

  const auto t0 = Clock::now();
  auto lastPrint = t0;
  appendRow();  // step 0, unloaded
  stopRequested = 0;
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  while (!loader.finished() && scene.clock.step < stepCap && !stopRequested) {
    scene.step();
    const double load = loader.load(), cmod = cmodNow();
    for (std::size_t k = 0; k < marks.size(); ++k)
      if (std::isnan(cmodAtMarks[k]) && load >= marks[k] && prevLoad < marks[k])
        cmodAtMarks[k] = prevCmod + (marks[k] - prevLoad) / (load - prevLoad) * (cmod - prevCmod);
    if (load >= loader.peakLoad() && load > 0) {
      peakCmod = cmod;
      peakDisp = loader.platenDisplacement();
      peakStep = scene.clock.step;
    }
    prevLoad = load;
    prevCmod = cmod;
    if (scene.clock.step % s.historyEvery == 0) appendRow();
    if (!s.quiet && (scene.clock.step & 255) == 0) {
      const auto now = Clock::now();
      if (seconds(lastPrint, now) >= 2.0) {
        lastPrint = now;
        const double wall = seconds(t0, now);
        const double rate = scene.clock.step / wall;
        long m1, m2;
        countBreaks(m1, m2);
        std::printf(
            "  step %ld  t %.4g s  closure %.4g um  load %.1f N (top %.1f, bottom %.1f, peak %.1f)  CMOD %+.4g um  "
            "broken %ld I / %ld II (nearest intact bond at %.2f of its criterion)  %.0f steps/s  %.0f s elapsed, "
            "at most %.0f s left\n",
            scene.clock.step, scene.clock.time, loader.platenDisplacement() * 1e6, load, loader.loadTop(),
            loader.loadBottom(), loader.peakLoad(), cmod * 1e6, m1, m2, test.failure->worstRatio(scene), rate, wall, (stepCap - scene.clock.step) / rate);
        std::fflush(stdout);
      }
    }
  }
  const double wall = seconds(t0, Clock::now());
  const double cmodAtMark = cmodAtMarks.back();
  if (scene.clock.step % s.historyEvery != 0) appendRow();
  history.close();
  writeCracksCsv(s.out + "/cracks.csv", scene.bonds.breaks);

  long m1, m2;
  countBreaks(m1, m2);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const bool finished = loader.finished();
  const bool interrupted = !finished && stopRequested != 0;
  const std::string reason =
      finished ? loader.stopReason()
               : interrupted ? std::string("interrupted by ") + (stopRequested == SIGINT ? "SIGINT" : "SIGTERM") +
                                   " before " + (t.targetLoad > 0 ? "the target load" : "failure")
                             : "stopped at --max-strain " + shortNumber(s.maxStrain) + " before " +
                                   (t.targetLoad > 0 ? "the target load" : "failure");
  double firstBreakTip = NAN;
  long firstBreakStep = -1;
  if (!scene.bonds.breaks.empty()) {
    firstBreakTip = distanceToNotchTip(g, scene.bonds.breaks.front().position);
    firstBreakStep = scene.bonds.breaks.front().step;
  }
  // Proportionality before damage: CMOD = k load through the origin, fitted by
  // least squares over the rows above 20 % of the load at the first break (the
  // first contact settles below that); the residual is the largest misfit over
  // those rows relative to the largest CMOD among them.
  double cmodPerLoad = NAN, linearityResidual = NAN;
  {
    double top = 0;
    for (const auto& e : elastic) top = std::max(top, e[0]);
    double sll = 0, slc = 0, cmax = 0;
    for (const auto& e : elastic)
      if (e[0] >= 0.2 * top) sll += e[0] * e[0], slc += e[0] * e[1], cmax = std::max(cmax, std::abs(e[1]));
    if (sll > 0 && cmax > 0 && test.cmod) {
      cmodPerLoad = slc / sll;
      linearityResidual = 0;
      for (const auto& e : elastic)
        if (e[0] >= 0.2 * top) linearityResidual = std::max(linearityResidual, std::abs(e[1] - cmodPerLoad * e[0]) / cmax);
    }
  }
  auto orNull = [](double v) -> JsonValue { return std::isfinite(v) ? JsonValue(v) : JsonValue(nullptr); };
  const double particleSteps = static_cast<double>(particles) * static_cast<double>(scene.clock.step);
  writeSummaryJson(s.out + "/summary.json",
                   {{"particles", particles},
                    {"bonds", static_cast<long>(sp.bondCount)},
                    {"dt_s", dt},
                    {"dt_critical_s", test.integrator->critical().dt},
                    {"steps", scene.clock.step},
                    {"time_s", scene.clock.time},
                    {"peak_load_N", loader.peakLoad()},
                    {"cmod_at_2000N_m", orNull(cmodAtMark)},
                    {"cmod_at_500N_m", orNull(cmodAtMarks[0])},
                    {"cmod_at_1000N_m", orNull(cmodAtMarks[1])},
                    {"cmod_at_1500N_m", orNull(cmodAtMarks[2])},
                    {"cmod_at_peak_m", peakCmod},
                    {"cmod_per_load_before_damage_m_per_N", orNull(cmodPerLoad)},
                    {"cmod_linearity_residual_before_damage", orNull(linearityResidual)},
                    {"platen_disp_at_peak_m", peakDisp},
                    {"step_at_peak", peakStep},
                    {"broken_mode1", m1},
                    {"broken_mode2", m2},
                    {"first_break_step", firstBreakStep},
                    {"first_break_distance_to_notch_tip_m", orNull(firstBreakTip)},
                    {"finished", finished},
                    {"stop_reason", reason},
                    {"wall_s", wall},
                    {"build_wall_s", buildWall},
                    {"particle_steps_per_s", wall > 0 ? particleSteps / wall : 0.0},
                    {"threads", static_cast<long>(omp_get_max_threads())},
                    {"beta_deg", g.notchAngleDeg},
                    {"diameter_m", g.diameter},
                    {"thickness_m", g.thickness},
                    {"notch_width_m", g.notchWidth},
                    {"notch_half_length_m", g.notchHalfLength},
                    {"sweep_radius_m", t.specimen.sweepRadius},
                    {"kn_N_per_m", m.normalStiffness},
                    {"kt_N_per_m", m.tangentialStiffness},
                    {"restitution", m.restitution},
                    {"mu", m.friction},
                    {"bn_Pa", t.bondNormalModulus},
                    {"bt_Pa", t.bondTangentialModulus},
                    {"eps_th", t.strainThreshold},
                    {"criterion", criterionName},
                    {"density_kg_per_m3", m.density},
                    {"strain_rate_per_s", t.strainRate},
                    {"seed", static_cast<long>(t.specimen.mesh.seed)},
                    {"target_load_N", t.targetLoad}});

  std::printf("ccnbd: %s after %ld steps (%.4g s simulated, closure %.4g um)\n", reason.c_str(), scene.clock.step,
              scene.clock.time, loader.platenDisplacement() * 1e6);
  std::printf("  peak load %.1f N at closure %.4g um, CMOD at peak %+.4g um\n", loader.peakLoad(), peakDisp * 1e6,
              peakCmod * 1e6);
  std::printf("  CMOD at");
  for (std::size_t k = 0; k < marks.size(); ++k) {
    if (std::isfinite(cmodAtMarks[k])) std::printf(" %g N: %+.4g um%s", marks[k], cmodAtMarks[k] * 1e6, k + 1 < marks.size() ? "," : "");
    else std::printf(" %g N: not reached%s", marks[k], k + 1 < marks.size() ? "," : "");
  }
  std::printf("\n");
  if (std::isfinite(cmodPerLoad))
    std::printf("  before the first break CMOD = %.4g um/kN x load, largest misfit %.2g of the CMOD\n",
                cmodPerLoad * 1e9, linearityResidual);
  std::printf("  broken bonds %ld mode I, %ld mode II", m1, m2);
  if (std::isfinite(firstBreakTip)) std::printf("; first break %.3g mm from a notch tip", firstBreakTip * 1e3);
  std::printf("\n  wall %.1f s, %.3e particle-steps/s\n", wall, wall > 0 ? particleSteps / wall : 0.0);

  PlotGeometry pg;
  pg.diameter = g.diameter;
  pg.notchWidth = g.notchWidth;
  pg.notchHalfLength = g.notchHalfLength;
  pg.notchAngleDeg = g.notchAngleDeg;
  pg.notch = test.cmod != nullptr;
  pg.markLoad = markLoad;
  std::ostringstream title;
  title << "CCNBD beta = " << g.notchAngleDeg << " deg, " << particles << " particles, " << criterionName
        << " criterion, strain rate " << t.strainRate << "/s";
  const std::string plotError = drawRunPlots(s.out, pg, title.str());
  if (plotError.empty()) std::printf("  pictures: %s/load_cmod.png, %s/cracks.png\n", s.out.c_str(), s.out.c_str());
  else std::fprintf(stderr, "dsem ccnbd: warning: no pictures: %s\n", plotError.c_str());
  return finished ? 0 : (interrupted ? 130 : 4);
}

}  // namespace dsem::cli
