#include "apps/SceneRun.hpp"

#include "apps/OutputFolder.hpp"
#include "apps/UcsAnalysis.hpp"
#include "engines/CmodRecorder.hpp"
#include "engines/FailureChecker.hpp"
#include "engines/RockBondLaw.hpp"
#include "engines/HistoryRecorder.hpp"
#include "engines/NewtonIntegrator.hpp"
#include "engines/PlatenLoader.hpp"
#include "engines/QuasiStaticSolver.hpp"
#include "engines/StrainGaugeRecorder.hpp"
#include "io/CheckpointWriter.hpp"
#include "io/Plots.hpp"
#include "io/RunOutput.hpp"
#include "io/SceneArchive.hpp"
#include "io/VtkRecorder.hpp"
#include "scene/Format.hpp"
#include "scene/HugePages.hpp"
#include "scene/Scene.hpp"
#include "specimens/BrazilianDisc.hpp"
#include "specimens/DiscMesh.hpp"

#include <omp.h>

#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

namespace dsem::cli {

namespace {

using WallClock = std::chrono::steady_clock;

// Ctrl-C (SIGINT) or SIGTERM ends the run after the current step, and the run
// still writes all its files, marked as interrupted: hours of loading are not
// lost to a stop. A second signal kills at once (the default action).
volatile std::sig_atomic_t stopRequested = 0;
bool stoppedByCaller = false;  // SceneRunOptions::observer said stop
extern "C" void requestStop(int sig) {
  stopRequested = sig;
  std::signal(sig, SIG_DFL);
}

double seconds(WallClock::time_point a, WallClock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// A build input from Scene::info as a number, NaN when absent.
double infoNumber(const Scene& scene, const std::string& key) {
  const auto it = scene.info.find(key);
  if (it == scene.info.end()) return NAN;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  return end && *end == '\0' && !it->second.empty() ? v : NAN;
}

// Scene::info as summary fields: integers, numbers or text as they read.
JsonValue infoValue(const std::string& text) {
  char* end = nullptr;
  const long i = std::strtol(text.c_str(), &end, 10);
  if (!text.empty() && *end == '\0') return i;
  const double d = std::strtod(text.c_str(), &end);
  if (!text.empty() && *end == '\0' && std::isfinite(d)) return d;
  return text;
}

// The distance from a break to the nearer notch tip (the ends of the notch's
// long axis), m: where the first crack appears.
double distanceToNotchTip(const DiscGeometry& g, const Vec3& p) {
  const Eigen::Vector2d axis = notchFrame(g).axis;
  const Eigen::Vector2d q(p.x(), p.y());
  return std::min((q - g.notchHalfLength * axis).norm(), (q + g.notchHalfLength * axis).norm());
}

// Where a point lies along the notch, s / a: 0 at the centre, 1 at a tip.
double alongNotch(const DiscGeometry& g, const Vec3& p) {
  return std::abs(Eigen::Vector2d(p.x(), p.y()).dot(notchFrame(g).axis)) / g.notchHalfLength;
}

// Moves what an earlier run left in `dir` into dir/earlier-N (the first free
// N); returns that folder, or "" when there was nothing to move.
std::string moveEarlierResults(const std::string& dir) {
  namespace fs = std::filesystem;
  static const char* kResults[] = {"history.csv", "history.csv.tmp", "cracks.csv", "summary.json",
                                   "final.bin",   "checkpoint.bin",  "scene.pvd",  "scene.visit",
                                   "vtk",         "load_cmod.png",   "cracks.png", "plot_run.py",
                                   "stress_strain.png", "plot_ucs.py"};
  std::vector<fs::path> found;
  for (const char* name : kResults)
    if (fs::exists(fs::path(dir) / name)) found.push_back(fs::path(dir) / name);
  if (found.empty()) return "";
  fs::path target;
  for (int n = 1;; ++n)
    if (!fs::exists(target = fs::path(dir) / ("earlier-" + std::to_string(n)))) break;
  fs::create_directories(target);
  for (const auto& f : found) fs::rename(f, target / f.filename());
  return target.string();
}

template <class E>
E& frontEngine(Scene& scene) {
  if (E* e = scene.findEngine<E>()) return *e;
  scene.engines.insert(scene.engines.begin(), std::make_unique<E>());
  scene.invalidate();
  return static_cast<E&>(*scene.engines.front());
}

// The transient at a hybrid run's switch from static to dynamic: the kinetic
// energy of the velocity field it starts with, and over the next kWindow steps
// the largest kinetic energy and the largest departure of the load from the
// static curve extrapolated along its last secant.
struct HandoverWatch {
  static constexpr long kWindow = 2000;
  long step = -1;                                  // the last static step; -1: no handover
  double load = 0, closure = 0, kinetic = 0;       // the static state handed over (load on the static curve)
  double rowLoad = 0, rowClosure = 0, secant = 0;  // the last static row and the curve's last secant (N/m)
  long seen = 0;
  double largestKinetic = 0, largestJump = 0;
  std::string reason;
  bool measured = false;  // this run made the handover
  void observe(const Scene& scene, const PlatenLoader* loader) {
    if (step < 0 || seen >= kWindow || scene.clock.step <= step + 1 || !loader) return;
    if (seen == 0) {  // the first dynamic step read the handed-over configuration
      closure = loader->platenDisplacement();
      load = rowLoad + secant * (closure - rowClosure);
    }
    ++seen;
    largestKinetic = std::max(largestKinetic, scene.kineticEnergyOfFreeBodies());
    const double expected = load + secant * (loader->platenDisplacement() - closure);
    largestJump = std::max(largestJump, std::abs(loader->load() - expected));
  }
};

void handOver(Scene& scene, HandoverWatch& watch) {
  const HistoryRecorder* recorder = scene.findEngine<HistoryRecorder>();
  watch.step = scene.clock.step;
  if (recorder && !recorder->rows().empty()) {
    const HistoryRow& b = recorder->rows().back();
    watch.rowLoad = b.load_N;
    watch.rowClosure = b.platen_disp_m;
    if (recorder->rows().size() >= 2) {
      const HistoryRow& a = recorder->rows()[recorder->rows().size() - 2];
      watch.secant =
          b.platen_disp_m > a.platen_disp_m ? (b.load_N - a.load_N) / (b.platen_disp_m - a.platen_disp_m) : 0;
    }
  }
  handOverToDynamics(scene);
  watch.measured = true;
  watch.kinetic = scene.kineticEnergyOfFreeBodies();
  scene.info["handover_step"] = std::to_string(watch.step);
  scene.info["handover_reason"] = watch.reason;
}

// The engines a run reads its measures from (any of them may be absent).
struct RunEngines {
  PlatenLoader* loader = nullptr;
  HistoryRecorder* recorder = nullptr;
  const CmodRecorder* gauge = nullptr;
  const StrainGaugeRecorder* strains = nullptr;  // a UCS test's axial and lateral gauges
  const FailureChecker* failure = nullptr;
  const RockBondLaw* rockLaw = nullptr;
  const NewtonIntegrator* integrator = nullptr;
  QuasiStaticSolver* solver = nullptr;
  explicit RunEngines(Scene& scene)
      : loader(scene.findEngine<PlatenLoader>()),
        recorder(scene.findEngine<HistoryRecorder>()),
        gauge(scene.findEngine<CmodRecorder>()),
        strains(scene.findEngine<StrainGaugeRecorder>()),
        failure(scene.findEngine<FailureChecker>()),
        rockLaw(scene.findEngine<RockBondLaw>()),
        integrator(scene.findEngine<NewtonIntegrator>()),
        solver(scene.findEngine<QuasiStaticSolver>()) {}
};

// The platen closure / D at which an unfinished run stops: the flag, else the
// scene's own (kept for resumed runs), else the default.
double maxStrainOf(const Scene& scene, const SceneRunOptions& o) {
  if (std::isfinite(o.maxStrain)) return o.maxStrain;
  const double kept = infoNumber(scene, "run_max_strain");
  return std::isfinite(kept) ? kept : SceneRunOptions::kDefaultMaxStrain;
}

// The run's stop conditions and row spacing, written into the scene's engines.
void applyStopConditions(Scene& scene, const SceneRunOptions& o, const RunEngines& e, double maxStrain) {
  if (!e.loader && o.untilStep <= 0)
    throw std::runtime_error(o.source + ": the scene has no PlatenLoader to stop it: give --until-step N");
  if (e.loader && o.targetLoad >= 0) {
    e.loader->targetLoad = o.targetLoad;
    // A new stop condition for a test that had stopped (loaded to 2 kN, now on to failure).
    if (e.loader->finished()) e.loader->reopen();
  }
  if (e.loader) scene.info["run_max_strain"] = formatNumber(maxStrain);
  if (e.recorder && o.historyEvery > 0) e.recorder->rowEvery = o.historyEvery;
}

// The output engines, as the next run will have them.
struct RunOutputs {
  VtkRecorder* vtk = nullptr;
  bool vtkAutomatic = false;  // its period is set once the time step is known
};

RunOutputs setUpOutputEngines(Scene& scene, const SceneRunOptions& o) {
  RunOutputs out;
  // Both go first in the list: they see the state between two steps.
  if (o.vtkEvery > 0) {
    frontEngine<VtkRecorder>(scene).period = o.vtkEvery;
  } else if (o.vtkEvery == SceneRunOptions::kVtkOff) {
    std::erase_if(scene.engines, [](const auto& e) { return dynamic_cast<const VtkRecorder*>(e.get()) != nullptr; });
    scene.invalidate();
  } else if (scene.clock.step == 0 && !scene.findEngine<VtkRecorder>()) {
    frontEngine<VtkRecorder>(scene);
    out.vtkAutomatic = true;
  }
  out.vtk = scene.findEngine<VtkRecorder>();
  if (out.vtk) {
    const std::string frames = (std::filesystem::path(o.out) / "vtk").string();
    if (out.vtk->directory != frames) out.vtk->clearFrames();  // the listed frames are not in the new folder
    out.vtk->directory = frames;
    out.vtk->collectionDirectory = o.out;
    out.vtk->baseName = "scene";
  }
  if (o.checkpointEvery > 0) frontEngine<CheckpointWriter>(scene).period = o.checkpointEvery;
  if (auto* writer = scene.findEngine<CheckpointWriter>())
    writer->path = (std::filesystem::path(o.out) / "checkpoint.bin").string();
  return out;
}

void prepareOrExplain(Scene& scene, const std::string& source) {
  try {
    scene.prepare();
  } catch (const StabilityError& e) {
    throw StabilityError(source + ": " + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": " + e.what());
  }
}

long movingBodies(const Scene& scene) {
  long particles = 0;
  for (const Body& b : scene.bodies) particles += b.isFixed(kDofAll) ? 0 : 1;
  return particles;
}

// Steps to the closure cap at the present time step, for the spacing of rows
// and frames; without platens, `fallback`.
long stepsToClosureCap(const Scene& scene, const PlatenLoader* loader, double maxStrain, long fallback) {
  if (!loader) return fallback;
  const double left = maxStrain * loader->specimenHeight - loader->platenDisplacement();
  return static_cast<long>(std::min(4e9, std::ceil(std::max(left, 0.0) / (loader->closingSpeed() * scene.clock.dt))));
}

// The step at which the run stops unfinished, counted from step 0 like
// --until-step so that a resumed run stops where the uninterrupted one would;
// and the spacing of history rows and automatic VTK frames it implies.
long setStepCap(const SceneRunOptions& o, const RunEngines& e, const RunOutputs& out, const Scene& scene,
                double maxStrain, bool startedStatic) {
  long stepCap = o.untilStep > 0 ? o.untilStep : std::numeric_limits<long>::max();
  long strainCapSteps = stepCap;
  if (e.loader && !startedStatic) {
    const double D = e.loader->specimenHeight;
    const long strainCap =
        static_cast<long>(std::min(4e9, std::ceil(maxStrain * D / (e.loader->closingSpeed() * scene.clock.dt))));
    stepCap = std::min(stepCap, strainCap);
    strainCapSteps = strainCap;
    // A fresh run whose row spacing was left automatic: about 5,000 rows to the cap.
    if (e.recorder && e.recorder->rowEvery <= 0 && e.recorder->rows().empty())
      e.recorder->rowEvery = std::max(1L, strainCap / 5000);
  }
  // A static increment is a row.
  if (e.recorder && e.recorder->rowEvery <= 0 && e.solver) e.recorder->rowEvery = 1;
  if (e.recorder && e.recorder->rowEvery <= 0) e.recorder->rowEvery = HistoryRecorder::kDefaultRowEvery;
  // About 50 frames to the stop (a frame of the full disc is ~0.5 MB), and one
  // at the end. From the closure cap, not --until-step, so that a run made of
  // segments has the frames of a run made at once.
  if (startedStatic && e.solver && e.loader) strainCapSteps = stepsToClosureCap(scene, e.loader, maxStrain, stepCap);
  if (out.vtkAutomatic) out.vtk->period = std::max(1L, (e.loader ? strainCapSteps : stepCap) / 50);
  return stepCap;
}

// "ForceResetter, Collider, ..., VtkRecorder every 120 steps": the list as it runs.
std::string engineList(const Scene& scene) {
  std::string list;
  for (const auto& e : scene.engines) {
    if (!list.empty()) list += ", ";
    list += e->name();
    if (e->period != 1) list += " every " + std::to_string(e->period) + " steps";
  }
  return list;
}

void announceRun(const Scene& scene, const SceneRunOptions& o, long particles, long startStep) {
  std::filesystem::create_directories(o.out);
  const bool resumed = startStep > 0;
  if (!resumed) {
    const std::string moved = moveEarlierResults(o.out);
    if (!moved.empty() && !o.silent)
      std::printf("run: the earlier results in %s moved to %s\n", o.out.c_str(), moved.c_str());
  }
  if (o.silent) return;
  std::printf(
      "run: %s, %ld moving bodies, %zu bonds (%ld intact), dt %.6g s, %d thread(s), %s step %ld, output in %s\n",
      o.source.c_str(), particles, scene.bonds.bonds.size(), scene.bonds.intactCount(), scene.clock.dt,
      omp_get_max_threads(), resumed ? "resuming at" : "from", startStep, o.out.c_str());
  std::printf("run: engines, in order: %s\n", engineList(scene).c_str());
  std::fflush(stdout);
}

void countBreaks(const Scene& scene, long& m1, long& m2) {
  m1 = m2 = 0;
  for (const auto& b : scene.bonds.breaks) (b.mode == BreakMode::ModeI ? m1 : m2)++;
}

void printProgress(const Scene& scene, const RunEngines& e, long startStep, long stepCap, double wall) {
  const double rate = static_cast<double>(scene.clock.step - startStep) / wall;
  long m1, m2;
  countBreaks(scene, m1, m2);
  std::printf("  step %ld  t %.4g s", scene.clock.step, scene.clock.time);
  if (e.loader)
    std::printf("  closure %.4g um  load %.1f N (top %.1f, bottom %.1f, peak %.1f)",
                e.loader->platenDisplacement() * 1e6, e.loader->load(), e.loader->loadTop(), e.loader->loadBottom(),
                e.loader->peakLoad());
  if (e.gauge) std::printf("  CMOD %+.4g um", e.gauge->cmod() * 1e6);
  std::printf("  broken %ld I / %ld II", m1, m2);
  if (e.failure) std::printf(" (nearest intact bond at %.2f of its criterion)", e.failure->worstRatio(scene));
  if (e.rockLaw) std::printf(" (worst intact bond at %.2f of its envelope)", e.rockLaw->worstRatio(scene));
  std::printf("  %.0f steps/s  %.0f s elapsed", rate, wall);
  if (stepCap < std::numeric_limits<long>::max())
    std::printf(", at most %.0f s left", static_cast<double>(stepCap - scene.clock.step) / rate);
  std::printf("\n");
  std::fflush(stdout);
}

// history.csv, streamed as the recorder adds rows (a resumed run first
// rewrites the rows it carries from the checkpoint). With strain gauges (a
// UCS test) each row ends with the strains kept with it; without, the file
// is the standard one.
class HistoryStream {
 public:
  HistoryStream(const Scene& scene, const HistoryRecorder* recorder, const StrainGaugeRecorder* strains,
                const std::string& dir)
      : recorder_(recorder), strains_(strains) {
    if (recorder_) {
      std::vector<std::string> extra;
      if (strains_) extra = {"axial_strain", "lateral_strain"};
      // A plain disc's gauge is its lateral extension, and its column says so.
      const auto gauge = scene.info.find("gauge");
      const bool lateral = gauge != scene.info.end() && gauge->second == "lateral";
      writer_ = std::make_unique<HistoryWriter>(dir, 100, extra, lateral ? kLateralGaugeColumn : "cmod_m");
      flush();
    }
  }
  void flush() {
    if (!writer_) return;
    for (; written_ < recorder_->rows().size(); ++written_) {
      const HistoryRow& row = recorder_->rows()[written_];
      if (!strains_) {
        writer_->append(row);
        continue;
      }
      // NaN when the gauges missed the row: the writer refuses it by name.
      double axial = NAN, lateral = NAN;
      strains_->strainsAt(row.step, axial, lateral);
      writer_->append(row, {axial, lateral});
    }
  }
  void close() {
    if (writer_) writer_->close();
  }
  void abandon() noexcept {
    if (writer_) writer_->abandon();
  }

 private:
  const HistoryRecorder* recorder_;
  const StrainGaugeRecorder* strains_;
  std::unique_ptr<HistoryWriter> writer_;
  std::size_t written_ = 0;
};

// Steps the scene until a stop condition holds, streaming history rows,
// printing progress and making a hybrid run's handover. Returns the wall time.
double stepUntilStopped(Scene& scene, const SceneRunOptions& o, RunEngines& e, RunOutputs& out, HistoryStream& rows,
                        HandoverWatch& watch, double maxStrain, long stepCap, bool startedStatic) {
  const long startStep = scene.clock.step;
  const auto t0 = WallClock::now();
  auto lastPrint = t0;
  // For the restart tests: the process kills itself with SIGKILL (no cleanup,
  // as a crash or `kill -9` would) when it is about to run this step.
  const char* killAt = std::getenv("DSEM_TEST_KILL_AT_STEP");
  const long killAtStep = killAt ? std::atol(killAt) : -1;
  // A run that began static (or hybrid) stops at its closure cap by closure:
  // its increments have no fixed length.
  auto closureCapReached = [&] {
    return startedStatic && e.loader && e.loader->platenDisplacement() >= maxStrain * e.loader->specimenHeight;
  };
  while ((!e.loader || !e.loader->finished()) && scene.clock.step < stepCap && !stopRequested && !closureCapReached() &&
         !(e.solver && e.solver->stopped()) && !stoppedByCaller) {
    if (scene.clock.step == killAtStep) std::raise(SIGKILL);
    try {
      scene.step();
      if (e.solver && e.solver->handoverDue()) {
        watch.reason = e.solver->handoverReason();
        handOver(scene, watch);
        e.solver = nullptr;
        scene.prepare();
        e.integrator = scene.findEngine<NewtonIntegrator>();
        // Rows and frames spaced for the dynamic part, as a dynamic run would.
        const long left = stepsToClosureCap(scene, e.loader, maxStrain, stepCap);
        if (e.recorder && o.historyEvery <= 0) e.recorder->rowEvery = std::max(1L, left / 5000);
        if (out.vtkAutomatic && out.vtk) out.vtk->period = std::max(1L, left / 50);
        if (!o.silent)
          std::printf(
              "run: handed over to dynamics after step %ld (load %.1f N at the last static row, %zu bonds broken): "
              "%s; dt %.6g s, kinetic energy of the quasi-static velocity field %.4g J\n",
              watch.step, watch.rowLoad, scene.bonds.breaks.size(), watch.reason.c_str(), scene.clock.dt,
              watch.kinetic);
        std::fflush(stdout);
      }
      watch.observe(scene, e.loader);
    } catch (const StabilityError& err) {
      throw StabilityError(o.source + ": " + err.what());
    }
    rows.flush();
    if (o.observer && o.everySteps > 0 && (scene.clock.step - startStep) % o.everySteps == 0)
      stoppedByCaller = o.observer(scene);
    if (!o.quiet && (e.solver || (scene.clock.step & 255) == 0)) {
      const auto now = WallClock::now();
      if (seconds(lastPrint, now) >= 2.0) {
        lastPrint = now;
        printProgress(scene, e, startStep, stepCap, seconds(t0, now));
      }
    }
  }
  const double wall = seconds(t0, WallClock::now());
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  return wall;
}

// Why the run stopped, and the exit status that says so.
struct RunOutcome {
  bool staticStop = false, finished = false, untilStepReached = false, interrupted = false;
  std::string reason;
  int exitStatus() const { return finished || untilStepReached ? 0 : (interrupted ? 130 : (staticStop ? 5 : 4)); }
};

RunOutcome outcomeOf(const Scene& scene, const SceneRunOptions& o, const RunEngines& e, long stepCap,
                     double maxStrain) {
  RunOutcome r;
  const PlatenLoader* loader = e.loader;
  r.staticStop = e.solver && e.solver->stopped();
  r.finished = loader ? loader->finished() : scene.clock.step >= stepCap;
  r.untilStepReached = (o.untilStep > 0 && scene.clock.step >= o.untilStep && !(loader && loader->finished())) ||
                       (stoppedByCaller && !(loader && loader->finished()));
  r.interrupted = !r.finished && !r.untilStepReached && !r.staticStop && stopRequested != 0;
  const std::string goal = loader ? (loader->targetLoad > 0 ? "the target load" : "failure") : "the last step";
  if (loader && loader->finished())
    r.reason = loader->stopReason();
  else if (r.staticStop)
    r.reason = e.solver->stopReason();
  else if (stoppedByCaller)
    r.reason = "stopped by the caller at step " + std::to_string(scene.clock.step);
  else if (r.untilStepReached)
    r.reason = "reached --until-step " + std::to_string(o.untilStep);
  else if (r.interrupted)
    r.reason = std::string("interrupted by ") + (stopRequested == SIGINT ? "SIGINT" : "SIGTERM") + " before " + goal;
  else
    r.reason = "stopped at --max-strain " + formatNumber(maxStrain) + " before " + goal;
  return r;
}

// What the summary and the report derive from the history and the breaks.
struct RunMeasures {
  long mode1 = 0, mode2 = 0;
  long tension = 0, shear = 0, mixed = 0;  // the rock law's breaks by mechanism
  double cmodPerLoad = NAN, linearityResidual = NAN;
  bool ccnbd = false, lateral = false;
  DiscGeometry geometry;
  double firstBreakLoad = NAN, firstBreakTip = NAN;
  long firstBreakStep = -1;
  double tensileStrength = NAN, youngsModulus = NAN, nearLoadedDiameter = NAN;
  double firstBreakAlongNotch = NAN;   // |s / a| of the first break (CCNBD)
  double firstBreakFromPlaten = NAN;   // m, D/2 - |y| of the first break (plain disc)
  bool ucs = false;  // a uniaxial compression test (apps/UcsAnalysis)
  UcsMeasures ucsMeasures;
};

// Proportionality before damage: CMOD = k load through the origin, fitted by
// least squares over the rows before the first break above 20 % of their
// largest load (the first contact settles below that); the residual is the
// largest misfit over those rows relative to the largest CMOD among them.
void fitElasticGauge(const HistoryRecorder& recorder, RunMeasures& m) {
  std::vector<std::array<double, 2>> elastic;
  for (const HistoryRow& r : recorder.rows())
    if (r.broken_mode1 + r.broken_mode2 == 0) elastic.push_back({r.load_N, r.cmod_m});
  double top = 0;
  for (const auto& e : elastic) top = std::max(top, e[0]);
  double sll = 0, slc = 0, cmax = 0;
  for (const auto& e : elastic)
    if (e[0] >= 0.2 * top) sll += e[0] * e[0], slc += e[0] * e[1], cmax = std::max(cmax, std::abs(e[1]));
  if (sll > 0 && cmax > 0) {
    m.cmodPerLoad = slc / sll;
    m.linearityResidual = 0;
    for (const auto& e : elastic)
      if (e[0] >= 0.2 * top)
        m.linearityResidual = std::max(m.linearityResidual, std::abs(e[1] - m.cmodPerLoad * e[0]) / cmax);
  }
}

RunMeasures measureRun(const Scene& scene, const RunEngines& e) {
  RunMeasures m;
  countBreaks(scene, m.mode1, m.mode2);
  for (const auto& b : scene.bonds.breaks) {
    m.tension += b.mechanism == BreakMechanism::Tension;
    m.shear += b.mechanism == BreakMechanism::Shear;
    m.mixed += b.mechanism == BreakMechanism::Mixed;
  }
  if (e.recorder && e.gauge) fitElasticGauge(*e.recorder, m);
  m.ccnbd = std::isfinite(infoNumber(scene, "diameter_m"));
  if (m.ccnbd) {
    m.geometry.diameter = infoNumber(scene, "diameter_m");
    m.geometry.notchWidth = infoNumber(scene, "notch_width_m");
    m.geometry.notchHalfLength = infoNumber(scene, "notch_half_length_m");
    m.geometry.notchAngleDeg = infoNumber(scene, "beta_deg");
  }
  // The load when the first bond broke: the last history row before it (rows
  // are ~1/5,000 of the closure cap apart).
  if (e.recorder && !scene.bonds.breaks.empty()) {
    const long breakStep = scene.bonds.breaks.front().step;
    for (const HistoryRow& r : e.recorder->rows())
      if (r.step <= breakStep && r.broken_mode1 + r.broken_mode2 == 0) m.firstBreakLoad = r.load_N;
  }
  // A plain Brazilian disc: tensile strength at the peak, Young's modulus from
  // the lateral extension before damage (specimens/BrazilianDisc.hpp), and how many
  // breaks lie near the loaded diameter (|x| < D/10: a split along it).
  const auto gaugeInfo = scene.info.find("gauge");
  m.lateral = gaugeInfo != scene.info.end() && gaugeInfo->second == "lateral";
  const double thickness = infoNumber(scene, "thickness_m");
  if (m.lateral && e.loader && std::isfinite(thickness)) {
    m.tensileStrength = brazilianTensileStrength(e.loader->peakLoad(), infoNumber(scene, "diameter_m"), thickness);
    if (std::isfinite(m.cmodPerLoad) && m.cmodPerLoad > 0)
      m.youngsModulus = youngsModulusFromLateralExtension(m.cmodPerLoad, thickness, kAssumedPoissonRatio);
    if (!scene.bonds.breaks.empty()) {
      long near = 0;
      for (const auto& b : scene.bonds.breaks) near += std::abs(b.position.x()) < 0.1 * infoNumber(scene, "diameter_m");
      m.nearLoadedDiameter = static_cast<double>(near) / static_cast<double>(scene.bonds.breaks.size());
    }
  }
  if (!scene.bonds.breaks.empty()) {
    const Vec3& first = scene.bonds.breaks.front().position;
    if (m.ccnbd && e.gauge && !m.lateral) {
      m.firstBreakTip = distanceToNotchTip(m.geometry, first);
      m.firstBreakAlongNotch = alongNotch(m.geometry, first);
    }
    if (m.lateral) m.firstBreakFromPlaten = 0.5 * infoNumber(scene, "diameter_m") - std::abs(first.y());
    m.firstBreakStep = scene.bonds.breaks.front().step;
  }
  m.ucs = isUcsScene(scene) && e.recorder && e.strains && e.loader;
  if (m.ucs) m.ucsMeasures = measureUcs(scene, *e.recorder, *e.strains, e.loader->peakLoad());
  return m;
}

// The facts of the run that the summary and the report both give.
struct RunFacts {
  long particles = 0, startStep = 0;
  double dt = 0, wall = 0;  // dt: the time step the run started with
  long stepsRun(const Scene& scene) const { return scene.clock.step - startStep; }
  double particleStepsPerSecond(const Scene& scene) const {
    const double particleSteps = static_cast<double>(particles) * static_cast<double>(stepsRun(scene));
    return wall > 0 ? particleSteps / wall : 0.0;
  }
};

void writeSummary(const Scene& scene, const SceneRunOptions& o, const RunEngines& e, const RunFacts& run,
                  const RunOutcome& outcome, const RunMeasures& m, const HandoverWatch& watch) {
  auto orNull = [](double v) -> JsonValue { return std::isfinite(v) ? JsonValue(v) : JsonValue(nullptr); };
  auto mark = [&](std::size_t k) { return e.recorder ? e.recorder->cmodAtMark(k) : NAN; };
  const PlatenLoader* loader = e.loader;
  const HistoryRecorder* recorder = e.recorder;
  // A plain disc's gauge is its lateral extension, and its fields say so.
  const std::string gaugeKey = m.lateral ? "lateral_extension" : "cmod";
  std::vector<std::pair<std::string, JsonValue>> summary = {
      {"particles", run.particles},
      {"bonds", static_cast<long>(scene.bonds.bonds.size())},
      {"dt_s", run.dt},
      {"dt_critical_s", orNull(e.integrator ? e.integrator->critical().dt : NAN)},
      {"steps", scene.clock.step},
      {"time_s", scene.clock.time},
      {"peak_load_N", loader ? loader->peakLoad() : 0.0},
      {gaugeKey + "_at_2000N_m", orNull(mark(3))},
      {gaugeKey + "_at_500N_m", orNull(mark(0))},
      {gaugeKey + "_at_1000N_m", orNull(mark(1))},
      {gaugeKey + "_at_1500N_m", orNull(mark(2))},
      {gaugeKey + "_at_peak_m", recorder ? recorder->cmodAtPeak() : 0.0},
      {gaugeKey + "_per_load_before_damage_m_per_N", orNull(m.cmodPerLoad)},
      {gaugeKey + "_linearity_residual_before_damage", orNull(m.linearityResidual)},
      {"load_at_first_break_N", orNull(m.firstBreakLoad)},
      {"platen_disp_at_peak_m", recorder ? recorder->closureAtPeak() : 0.0},
      {"step_at_peak", recorder ? recorder->stepAtPeak() : 0L},
      {"broken_mode1", m.mode1},
      {"broken_mode2", m.mode2},
      {"first_break_step", m.firstBreakStep},
      {"first_break_distance_to_notch_tip_m", orNull(m.firstBreakTip)},
      {"finished", outcome.finished},
      {"stop_reason", outcome.reason},
      {"resumed_from_step", run.startStep},
      {"steps_this_run", run.stepsRun(scene)},
      {"wall_s", run.wall},
      {"build_wall_s", o.buildWall},
      {"particle_steps_per_s", run.particleStepsPerSecond(scene)},
      {"threads", static_cast<long>(omp_get_max_threads())},
      {"huge_pages", hugePageState()},
      {"target_load_N", loader ? loader->targetLoad : 0.0},
      {"scene", o.source}};
  // A UCS test has no CMOD gauge: its gauges' numbers are its own.
  if (m.ucs && !e.gauge) {
    std::erase_if(summary, [&](const auto& f) { return f.first.rfind(gaugeKey + "_", 0) == 0; });
    for (auto& f : ucsSummaryFields(m.ucsMeasures)) summary.push_back(std::move(f));
  }
  const auto methodInfo = scene.info.find("method");
  summary.emplace_back(
      "method", methodInfo != scene.info.end() ? methodInfo->second : std::string(e.solver ? "static" : "dynamic"));
  if (const QuasiStaticSolver* solver = e.solver) {
    summary.emplace_back("static_newton_iterations", solver->iterations());
    summary.emplace_back("static_solves", solver->solves());
    summary.emplace_back("static_events", solver->events());
    summary.emplace_back("static_increment_cuts", solver->cuts());
    summary.emplace_back("static_continuations", solver->continuations());
    summary.emplace_back("static_residual_N", solver->residual());
  }
  if (const RockBondLaw* law = e.rockLaw) {
    summary.emplace_back("broken_tension", m.tension);
    summary.emplace_back("broken_shear", m.shear);
    summary.emplace_back("broken_mixed", m.mixed);
    summary.emplace_back("bond_energy_dissipated_J", law->dissipatedEnergy(scene));
    summary.emplace_back("bond_energy_elastic_J", law->elasticEnergy(scene));
  }
  if (watch.step >= 0) summary.emplace_back("handover_step", watch.step);
  // Measured by the run that made the handover; a run resumed after it has
  // only the step (from Scene::info), not the transient.
  if (watch.step >= 0 && watch.measured) {
    summary.emplace_back("handover_load_N", watch.load);
    summary.emplace_back("handover_closure_m", watch.closure);
    summary.emplace_back("handover_kinetic_J", watch.kinetic);
    summary.emplace_back("handover_watch_steps", watch.seen);
    summary.emplace_back("handover_largest_kinetic_J", watch.largestKinetic);
    summary.emplace_back("handover_largest_load_jump_N", watch.largestJump);
  }
  if (m.lateral) {
    summary.emplace_back("tensile_strength_Pa", orNull(m.tensileStrength));
    summary.emplace_back("youngs_modulus_Pa", orNull(m.youngsModulus));
    summary.emplace_back("youngs_modulus_poisson_ratio_assumed", kAssumedPoissonRatio);
    summary.emplace_back("breaks_near_loaded_diameter_fraction", orNull(m.nearLoadedDiameter));
    if (e.rockLaw) summary.emplace_back("first_break_distance_to_platen_m", orNull(m.firstBreakFromPlaten));
  }
  if (e.rockLaw && std::isfinite(m.firstBreakAlongNotch))
    summary.emplace_back("first_break_s_over_a", m.firstBreakAlongNotch);
  for (const auto& [key, value] : scene.info) {
    bool taken = false;
    for (const auto& f : summary) taken = taken || f.first == key;
    if (!taken) summary.emplace_back(key, infoValue(value));
  }
  writeSummaryJson((std::filesystem::path(o.out) / "summary.json").string(), summary);
}

void printReport(const Scene& scene, const RunEngines& e, const RunFacts& run, const RunOutcome& outcome,
                 const RunMeasures& m) {
  const PlatenLoader* loader = e.loader;
  const HistoryRecorder* recorder = e.recorder;
  std::printf("run: %s after %ld steps (%.4g s simulated", outcome.reason.c_str(), scene.clock.step, scene.clock.time);
  if (loader) std::printf(", closure %.4g um", loader->platenDisplacement() * 1e6);
  std::printf(")\n");
  if (loader && m.ucs && !e.gauge)  // no CMOD to give
    std::printf("  peak load %.1f N at closure %.4g um\n", loader->peakLoad(),
                recorder ? recorder->closureAtPeak() * 1e6 : 0.0);
  else if (loader)
    std::printf("  peak load %.1f N at closure %.4g um, CMOD at peak %+.4g um\n", loader->peakLoad(),
                recorder ? recorder->closureAtPeak() * 1e6 : 0.0, recorder ? recorder->cmodAtPeak() * 1e6 : 0.0);
  if (recorder && e.gauge) {
    std::printf(m.lateral ? "  lateral extension at" : "  CMOD at");
    const auto& marks = HistoryRecorder::markLoads;
    for (std::size_t k = 0; k < marks.size(); ++k) {
      const char* sep = k + 1 < marks.size() ? "," : "";
      const double cmod = recorder->cmodAtMark(k);
      if (std::isfinite(cmod))
        std::printf(" %g N: %+.4g um%s", marks[k], cmod * 1e6, sep);
      else
        std::printf(" %g N: not reached%s", marks[k], sep);
    }
    std::printf("\n");
  }
  if (m.ucs) printUcsReport(m.ucsMeasures);
  if (std::isfinite(m.cmodPerLoad))
    std::printf("  before the first break %s = %.4g um/kN x load, largest misfit %.2g of it\n",
                m.lateral ? "lateral extension" : "CMOD", m.cmodPerLoad * 1e9, m.linearityResidual);
  if (std::isfinite(m.tensileStrength))
    std::printf(
        "  tensile strength 2P/(pi D B) = %.4g MPa at the peak load; Young's modulus %.4g GPa (lateral "
        "extension, nu = %g assumed); %.0f %% of the breaks within D/10 of the loaded diameter\n",
        m.tensileStrength * 1e-6, m.youngsModulus * 1e-9, kAssumedPoissonRatio,
        std::isfinite(m.nearLoadedDiameter) ? 100 * m.nearLoadedDiameter : 0.0);
  std::printf("  broken bonds %ld mode I, %ld mode II", m.mode1, m.mode2);
  if (e.rockLaw) std::printf(" (by mechanism: %ld tension, %ld shear, %ld mixed)", m.tension, m.shear, m.mixed);
  if (std::isfinite(m.firstBreakTip)) std::printf("; first break %.3g mm from a notch tip", m.firstBreakTip * 1e3);
  if (e.rockLaw && std::isfinite(m.firstBreakAlongNotch)) std::printf(" (|s/a| %.3g)", m.firstBreakAlongNotch);
  if (e.rockLaw && std::isfinite(m.firstBreakFromPlaten))
    std::printf("; first break %.3g mm from a platen", m.firstBreakFromPlaten * 1e3);
  std::printf("\n  wall %.1f s for %ld steps, %.3e particle-steps/s\n", run.wall, run.stepsRun(scene),
              run.particleStepsPerSecond(scene));
}

void drawPictures(const SceneRunOptions& o, const RunEngines& e, const RunFacts& run, const RunMeasures& m) {
  PlotGeometry pg;
  pg.diameter = m.geometry.diameter;
  pg.notchWidth = m.geometry.notchWidth;
  pg.notchHalfLength = m.geometry.notchHalfLength;
  pg.notchAngleDeg = m.geometry.notchAngleDeg;
  pg.notch = e.gauge != nullptr && !m.lateral;
  pg.lateralGauge = m.lateral;
  pg.markLoad = HistoryRecorder::markLoads.back();
  std::ostringstream title;
  if (m.lateral)
    title << "Brazilian disc, " << run.particles << " particles";
  else
    title << "CCNBD beta = " << m.geometry.notchAngleDeg << " deg, " << run.particles << " particles";
  if (e.failure) title << ", " << criterionName(e.failure->criterion) << " criterion";
  if (e.loader) title << ", strain rate " << e.loader->strainRate << "/s";
  const std::string plotError = drawRunPlots(o.out, pg, title.str());
  if (plotError.empty())
    std::printf("  pictures: %s/load_cmod.png, %s/cracks.png\n", o.out.c_str(), o.out.c_str());
  else
    std::fprintf(stderr, "dsem: warning: no pictures: %s\n", plotError.c_str());
}

void drawUcsPictures(const SceneRunOptions& o, const RunEngines& e, const RunFacts& run, const RunMeasures& m) {
  std::ostringstream title;
  title << "UCS, " << m.ucsMeasures.width * 1e3 << " x " << m.ucsMeasures.height * 1e3 << " mm, " << run.particles
        << " particles";
  if (e.rockLaw) title << ", rock bond law";
  if (e.loader) title << ", strain rate " << e.loader->strainRate << "/s";
  const std::string plotError = drawUcsPlots(o.out, m.ucsMeasures, title.str());
  if (plotError.empty())
    std::printf("  pictures: %s/stress_strain.png, %s/cracks.png\n", o.out.c_str(), o.out.c_str());
  else
    std::fprintf(stderr, "dsem: warning: no pictures: %s\n", plotError.c_str());
}

}  // namespace

void addRunOutputEngines(Scene& scene, const SceneRunOptions& options) { setUpOutputEngines(scene, options); }

int runScene(Scene& scene, const SceneRunOptions& o) {
  // Ctrl-C and SIGTERM stop the run after the current step and still write
  // every file: caught from before the folder is locked (a run that holds the
  // lock can always be stopped cleanly) to the end of the stepping.
  stopRequested = 0;
  stoppedByCaller = false;
  std::signal(SIGINT, requestStop);
  std::signal(SIGTERM, requestStop);
  // Held until the last file is written: one run per folder.
  const auto lock = lockOutputFolder(o.out);
  RunEngines e(scene);
  const bool startedStatic = e.solver != nullptr || scene.info.count("handover_step") > 0;
  const double maxStrain = maxStrainOf(scene, o);
  applyStopConditions(scene, o, e, maxStrain);
  RunOutputs out = setUpOutputEngines(scene, o);

  RunFacts run;
  run.startStep = scene.clock.step;
  prepareOrExplain(scene, o.source);
  run.dt = scene.clock.dt;
  run.particles = movingBodies(scene);
  const long stepCap = setStepCap(o, e, out, scene, maxStrain, startedStatic);
  announceRun(scene, o, run.particles, run.startStep);

  HistoryStream rows(scene, e.recorder, e.strains, o.out);
  HandoverWatch watch;
  if (scene.info.count("handover_step")) watch.step = std::atol(scene.info["handover_step"].c_str());
  try {
    run.wall = stepUntilStopped(scene, o, e, out, rows, watch, maxStrain, stepCap, startedStatic);
    // The exact state the run ended in: `dsem run DIR/final.bin` goes on from it.
    // Saved before the end-of-run row and frame below, which an uninterrupted
    // run would not have at this step: a resumed run then matches it exactly.
    saveScene(scene, (std::filesystem::path(o.out) / "final.bin").string());
    if (e.recorder) {
      e.recorder->appendLatestRow(scene);  // the history ends where the run ended
      rows.flush();
      rows.close();
    }
  } catch (...) {
    // A run that cannot go on (a full disk, a stability stop) keeps the rows
    // it wrote completely and leaves no .tmp of its history behind.
    rows.abandon();
    throw;
  }
  writeCracksCsv((std::filesystem::path(o.out) / "cracks.csv").string(), scene.bonds.breaks,
                 !scene.bonds.rock.empty());
  if (out.vtk) out.vtk->writeFrame(scene);  // the last frame is the state the run ended in

  const RunOutcome outcome = outcomeOf(scene, o, e, stepCap, maxStrain);
  const RunMeasures m = measureRun(scene, e);
  writeSummary(scene, o, e, run, outcome, m, watch);
  if (!o.silent) printReport(scene, e, run, outcome, m);
  if (m.ccnbd && e.recorder && o.pictures) drawPictures(o, e, run, m);
  if (m.ucs && o.pictures) drawUcsPictures(o, e, run, m);
  return outcome.exitStatus();
}

}  // namespace dsem::cli
