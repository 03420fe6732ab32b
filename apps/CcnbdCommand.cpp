// `dsem ccnbd`: build the Cracked Chevron Notched Brazilian Disc test and run it
// to failure (or to a target load), writing history.csv, cracks.csv,
// summary.json and the pictures to --out (apps/SceneRun.hpp); or, with -o FILE,
// write the scene as built to a scene file for `dsem run`.
#include "apps/Commands.hpp"
#include "apps/Flags.hpp"
#include "apps/MaterialFiles.hpp"
#include "apps/MaterialFlags.hpp"
#include "apps/SceneRun.hpp"
#include "apps/Units.hpp"
#include "engines/HistoryRecorder.hpp"
#include "engines/PlatenLoader.hpp"
#include "io/SceneArchive.hpp"
#include "scene/Format.hpp"
#include "scene/Scene.hpp"
#include "specimens/CcnbdScene.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace dsem::cli {

namespace {
// Under the rock law the platen contacts, not the stiff bonded disc, take most
// of the closure: the plain disc needs about 0.5 % of D to split.
constexpr double kRockLawMaxStrain = 0.02;
}  // namespace

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

struct RunSettings {
  CcnbdSceneOptions test;
  std::string out;
  bool outGiven = false;
  bool methodGiven = false;  // else the law's default: dynamic (paper), hybrid (rock)
  long historyEvery = 0;  // steps between history rows; 0 = automatic
  // Platen closure / D at which an unfinished run stops: 0.3 % is 225 um on the
  // default disc, half again past the furthest any run here got without failing.
  double maxStrain = NAN;  // not given: SceneRunOptions::kDefaultMaxStrain
  long vtkEvery = SceneRunOptions::kVtkAutomatic, checkpointEvery = 0;
  std::string sceneFile;  // -o: write the scene there instead of running it
  bool quiet = false;
  bool pictures = true;
  int threads = 0;
  std::string material;                 // its name, as given to --material
  std::vector<std::string> overridden;  // the material's values the command line replaced, in order
};

// --- The flags ----------------------------------------------------------------

void inRange(bool ok, const char* message) {
  if (!ok) throw UsageError(message);
}

std::string helpAbout(bool brazilian, const std::string& material) {
  std::ostringstream os;
  if (brazilian)
    os << "Builds a plain (un-notched) Brazilian disc of bonded sphero-prisms between two rigid platens,\n"
          "loads it at a constant strain rate until it fails (the load falls below half its peak) and\n"
          "reports the tensile strength 2P/(pi D B) at the peak load P and, from the lateral extension\n"
          "before the first break, the Young's modulus. The same flags as dsem ccnbd, less the notch.\n";
  else
    os << "Builds a CCNBD specimen of bonded sphero-prisms between two rigid platens and loads it\n"
          "at a constant strain rate until it fails (the load falls below half its peak).\n";
  os << "Values are SI; a unit suffix converts (75mm, 50GPa, 2kN, 1e7N/m, 2.65g/cm3, 5ns).\n"
        "Defaults shown are those of the material in use ("
     << material << ").";
  return os.str();
}

const char* kCcnbdFooter =
    "Writes DIR/history.csv, cracks.csv, summary.json, load_cmod.png, cracks.png and final.bin\n"
    "(the final state: dsem run DIR/final.bin goes on from it).\n"
    "Exit status: 0 finished, 1 error, 2 bad input, 3 numerical stability stop,\n"
    "4 stopped at --max-strain before failure or the target load, 5 static equilibrium lost\n"
    "(--method static: the message says where; the files hold the curve up to there), 130 interrupted\n"
    "(Ctrl-C or SIGTERM ends the run after the current step and still writes every file).";

// The options that set the same thing, where the one given last wins
// (readFlags settles them after the parse).
struct PairedFlags {
  CLI::Option *untilLoad = nullptr, *untilFailure = nullptr, *vtkEvery = nullptr, *noVtk = nullptr;
};

std::string defaultText(double v) { return " (default " + formatNumber(v) + ")"; }

// A quantity stored in `target`, its default shown. Its rules are checked once
// every flag is read, by validateCcnbdSceneOptions (specimens/CcnbdScene.hpp):
// the rules of the disc, the material and the engines, each written once.
void storedQuantityFlag(CLI::App& app, const char* name, Quantity q, const std::string& meaning, double& target) {
  quantityFlag(app, std::string("--") + name, q, meaning + defaultText(target), [&target](double v) { target = v; });
}

// The flags of the specimen: the material, the output folder, the mesh, the
// failure criterion and the disc's geometry.
void declareSpecimenFlags(CLI::App& app, RunSettings& s, bool brazilian) {
  CcnbdSceneOptions& t = s.test;
  DiscGeometry& g = t.specimen.geometry;
  auto quantity = [&](const char* name, Quantity q, const std::string& meaning, double& target) {
    storedQuantityFlag(app, name, q, meaning, target);
  };
  std::string builtIn;
  for (const auto& n : builtInMaterialNames()) builtIn += " " + n;
  // Taken out of the arguments before they are parsed (expandMaterial); listed for the help.
  textFlag(app, "--material", "NAME|FILE",
           std::string("micro-parameters from a material (default ") + kDefaultMaterial + "; built in:" + builtIn +
               ");\nflags given after it, or anywhere, override its values",
           [](const std::string&) {});
  textFlag(app, "--out", "DIR",
           std::string("output directory (default ") + (brazilian ? "brazilian" : "ccnbd_beta<BETA>") + ")",
           [&s](const std::string& v) {
             s.out = v;
             s.outGiven = true;
           });
  integerFlag(
      app, "--particles", "N",
      "target number of cells (default " + std::to_string(t.specimen.mesh.targetCells) + "; the mesh lands within 3 %)",
      [&t](long n) { t.specimen.mesh.targetCells = static_cast<int>(std::clamp(n, -(1L << 30), 1L << 30)); });
  integerFlag(app, "--seed", "N", "mesh seed (default " + std::to_string(t.specimen.mesh.seed) + ")", [&t](long n) {
    inRange(n >= 0, "--seed must be >= 0");
    t.specimen.mesh.seed = static_cast<std::uint64_t>(n);
  });
  choiceFlag(app, "--cell-order", {"hilbert", "mesher"},
             std::string("how the cells are numbered: along a Hilbert curve (neighbours near in memory),\n"
                         "or in the mesher's order, that of every run before issue 14 (default ") +
                 cellOrderName(t.specimen.mesh.cellOrder) + ")",
             [&t](std::size_t k) { t.specimen.mesh.cellOrder = k == 0 ? CellOrder::Hilbert : CellOrder::Mesher; });
  textFlag(app, "--criterion", "linear|quadratic",
           std::string("bond failure: paper Eq. 2 (linear) or Eq. 1 (quadratic) (default ") +
               criterionName(t.criterion) + ")",
           [&t](const std::string& name) {
             try {
               t.criterion = criterionOrRefuse(name, "--criterion");
             } catch (const std::invalid_argument& e) {
               throw UsageError(e.what());
             }
           });
  quantity("beta", Quantity::Angle, "notch angle from the loading axis", g.notchAngleDeg);
  quantity("diameter", Quantity::Length, "disc diameter D", g.diameter);
  quantity("thickness", Quantity::Length, "disc thickness B", g.thickness);
  quantity("notch-width", Quantity::Length, "notch width w", g.notchWidth);
  quantity("notch-half-length", Quantity::Length, "notch half-length a", g.notchHalfLength);
  quantity("sweep-radius", Quantity::Length, "particle sweep radius r (bond length 2r)", t.specimen.sweepRadius);
  declareMaterialFlags(app, t);  // --kn to --density (apps/MaterialFlags.hpp)
}

// The flags of the loading and of the solution method.
void declareSolverFlags(CLI::App& app, RunSettings& s) {
  CcnbdSceneOptions& t = s.test;
  auto def = defaultText;
  auto quantity = [&](const char* name, Quantity q, const std::string& meaning, double& target) {
    storedQuantityFlag(app, name, q, meaning, target);
  };
  quantity("strain-rate", Quantity::Rate, "platen closing speed / D", t.strainRate);
  quantityFlag(app, "--ramp-time", Quantity::Time,
               "time over which the platens' speed rises smoothly from 0 (default automatic: none under\n"
               "the paper's law, two wave transits 2 D / sqrt(Bn / density) under the rock law)",
               [&t](double v) { t.rampTime = v; });
  quantity("damping", Quantity::Dimensionless,
           "Cundall numerical damping in the integrator (0: none, the paper's model)", t.numericalDamping);
  quantity("dt", Quantity::Time, "time step, 0 = automatic (--dt-safety x stability limit)", t.timeStep);
  quantity("dt-safety", Quantity::Dimensionless, "automatic time step / stability limit", t.timeStepSafety);
  choiceFlag(app, "--compression-breaks", {"yes", "no"},
             std::string("whether compressive bond strain counts in the criterion\n(default ") +
                 (t.compressionCountsTowardFailure ? "yes" : "no") +
                 "; yes: |eps_n|, paper Eq. 2 as written; no: tension only)",
             [&t](std::size_t k) { t.compressionCountsTowardFailure = k == 0; });
  choiceFlag(
      app, "--method", {"dynamic", "static", "hybrid"},
      "how the test is solved (default dynamic under the paper's law, hybrid under the rock law):\n"
      "dynamic: explicit dynamics;\n"
      "static: one equilibrium per load increment (Newton, sparse), bonds breaking one event at a time;\n"
      "hybrid: static until the first bond is about to break, then dynamics at the loading rate\n"
      "(docs/methods.md)",
      [&t, &s](std::size_t k) {
        const SolutionMethod methods[] = {SolutionMethod::Dynamic, SolutionMethod::Static, SolutionMethod::Hybrid};
        t.method = methods[k];
        s.methodGiven = true;
      });
  choiceFlag(app, "--contact-kernels", {"planar", "3d"},
             "feature pairs measured in the plane (default planar) or with the 3D kernels",
             [&t](std::size_t k) { t.planarContactKernels = k == 0; });
  choiceFlag(app, "--edge-force-point", {"closest", "mean"},
             "where a pair of level edges is loaded in the explicit law: its closest\n"
             "points (default closest, as calibrated) or the static method's continuous mean point",
             [&t](std::size_t k) { t.edgeMeanForcePoint = k == 1; });
  quantityFlag(app, "--static-increment", Quantity::Dimensionless,
               "static/hybrid: platen closure / D per load increment" + def(t.staticIncrementStrain),
               [&t](double v) { t.staticIncrementStrain = v; });
  quantityFlag(app, "--handover-ratio", Quantity::Dimensionless,
               "hybrid: hand over when the worst bond reaches this fraction of its criterion\n"
               "(default " +
                   formatNumber(t.handoverRatio) +
                   "; 1: just before the first break; 0: static, breaks one event at a time,\n"
                   "for as long as static equilibrium holds)",
               [&t](double v) { t.handoverRatio = v; });
}

// The flags of when the run stops, what it writes and how it runs.
PairedFlags declareRunFlags(CLI::App& app, RunSettings& s) {
  CcnbdSceneOptions& t = s.test;
  PairedFlags paired;
  paired.untilFailure = switchFlag(app, "--until-failure", "stop when the load falls below half its peak (the default)",
                                   [&t] { t.targetLoad = 0; });
  paired.untilLoad = untilLoadFlag(app, "stop when the load reaches this many newtons instead (accepts kN)",
                                   [&t](double v) { t.targetLoad = v; });
  maxStrainFlag(
      app,
      "stop unfinished at this platen closure / D (default " + formatNumber(SceneRunOptions::kDefaultMaxStrain) +
          ", " + formatNumber(kRockLawMaxStrain) + " under the rock law)",
      [&s](double v) { s.maxStrain = v; });
  stepCountFlag(app, "--history-every", "steps between history rows (default: 5,000 rows at the --max-strain cap)",
                [&s](long n) { s.historyEvery = n; });
  paired.vtkEvery =
      stepCountFlag(app, "--vtk-every", "VTK frames every N steps (default: about 50 to the stop, and the last)",
                    [&s](long n) { s.vtkEvery = n; });
  paired.noVtk =
      switchFlag(app, "--no-vtk", "no VTK frames (else DIR/vtk/*.vtu, listed by DIR/scene.pvd and scene.visit)",
                 [] {});  // resolved in readFlags: the last of --vtk-every and --no-vtk wins
  stepCountFlag(app, "--checkpoint-every",
                "write DIR/checkpoint.bin every N steps (resume: dsem run DIR/checkpoint.bin)",
                [&s](long n) { s.checkpointEvery = n; });
  textFlag(app, "-o", "FILE", "write the scene to FILE (.xml, .xml.gz or .bin) instead of running it",
           [&s](const std::string& file) {
             try {
               sceneFormatOf(file);
             } catch (const SceneFileError& e) {
               throw UsageError(std::string("-o ") + e.what());
             }
             s.sceneFile = file;
           });
  threadsFlag(app, [&s](int n) { s.threads = n; });
  switchFlag(app, "--quiet", "no progress lines", [&s] { s.quiet = true; });
  switchFlag(app, "--no-pictures", "no load_cmod.png and cracks.png (the numbers only)", [&s] { s.pictures = false; });
  return paired;
}

// Every flag of dsem ccnbd and dsem brazilian, in the order the help lists
// them; the defaults shown are the values in `s` now (the material's).
PairedFlags declareFlags(CLI::App& app, RunSettings& s, bool brazilian) {
  declareSpecimenFlags(app, s, brazilian);
  declareSolverFlags(app, s);
  return declareRunFlags(app, s);
}

// Reads the command line into `s`: the material's values first (its file is
// turned into flags), then the user's flags over them. Returns false when
// --help was asked for (and printed).
bool readFlags(const Args& userArgs, bool brazilian, RunSettings& s) {
  const char* who = brazilian ? "brazilian" : "ccnbd";
  const std::string seeAlso = std::string("dsem ") + who + " --help";
  std::size_t materialWords = 0;
  const Args all = expandMaterial(userArgs, s.material, materialWords);
  const Args materialArgs(all.begin(), all.begin() + static_cast<long>(materialWords));
  const Args args(all.begin() + static_cast<long>(materialWords), all.end());
  {
    const auto app = commandApp(who, "", "");
    declareFlags(*app, s, brazilian);
    parseFlags(*app, materialArgs, seeAlso);
  }
  // Declared again, so that the help shows the material's values as the defaults.
  const auto app =
      commandApp(who, std::string("usage: dsem ") + who + " [flags]", helpAbout(brazilian, s.material), kCcnbdFooter);
  const PairedFlags paired = declareFlags(*app, s, brazilian);
  if (parseFlags(*app, args, seeAlso)) return false;
  if (const CLI::Option* last = givenLast(*app, {paired.untilLoad, paired.untilFailure}); last == paired.untilFailure)
    s.test.targetLoad = 0;
  if (const CLI::Option* last = givenLast(*app, {paired.vtkEvery, paired.noVtk}); last == paired.noVtk)
    s.vtkEvery = SceneRunOptions::kVtkOff;
  for (const CLI::Option* o : app->parse_order()) {
    const std::string name = o->get_name().substr(2);
    const auto& keys = materialKeys();
    if (std::find(keys.begin(), keys.end(), name) != keys.end() &&
        std::find(s.overridden.begin(), s.overridden.end(), name) == s.overridden.end())
      s.overridden.push_back(name);
  }
  return true;
}

// What the flags leave to be decided, and every input checked before anything
// is built or written.
void completeSettings(RunSettings& s, bool brazilian) {
  CcnbdSceneOptions& t = s.test;
  if (brazilian) t.specimen.mesh.notch = false;
  if (!s.outGiven)
    s.out = brazilian ? std::string("brazilian") : "ccnbd_beta" + formatNumber(t.specimen.geometry.notchAngleDeg);
  if (s.threads > 0) omp_set_num_threads(s.threads);
  if (t.bondLaw == BondLaw::Rock && !std::isfinite(s.maxStrain)) s.maxStrain = kRockLawMaxStrain;
  // Under the rock law the hybrid's static part reads the elastic curve
  // without the explicit start's ringing (docs/rock-law.md), and is faster.
  if (t.bondLaw == BondLaw::Rock && !s.methodGiven) t.method = SolutionMethod::Hybrid;
  try {
    validateCcnbdSceneOptions(t);
  } catch (const std::invalid_argument& e) {
    throwAsUsageError(e);
  }
}

// --- The scene ------------------------------------------------------------------

CcnbdScene buildScene(Scene& scene, const RunSettings& s, bool brazilian) {
  scene.log = s.quiet ? nullptr : &std::cout;
  CcnbdScene test;
  try {
    test = buildCcnbdScene(scene, s.test);
  } catch (const std::invalid_argument& e) {
    throwAsUsageError(e);
  }
  if (s.historyEvery > 0) test.history->rowEvery = s.historyEvery;
  scene.info["material"] = s.material;
  std::string list;
  for (const auto& name : s.overridden) list += (list.empty() ? "" : ",") + name;
  // Which of the material's values the command line replaced ("" none).
  scene.info["material_overrides"] = list;
  if (brazilian) scene.info["builder"] = "dsem brazilian";
  return test;
}

void printSetup(const Scene& scene, const CcnbdScene& test, const RunSettings& s, const char* who, bool brazilian) {
  const CcnbdSceneOptions& t = s.test;
  const DiscGeometry& g = t.specimen.geometry;
  const Material& m = t.specimen.material;
  const Specimen& sp = test.specimen;
  if (brazilian)
    std::printf("%s: plain disc, D %g mm, B %g mm, %zu particles, %d bonds, %d thread(s)\n", who, g.diameter * 1e3,
                g.thickness * 1e3, sp.particleBodies.size(), sp.bondCount, omp_get_max_threads());
  else
    std::printf("%s: beta %g deg, D %g mm, B %g mm, notch %g x %g mm, %zu particles, %d bonds, %d thread(s)\n", who,
                g.notchAngleDeg, g.diameter * 1e3, g.thickness * 1e3, 2 * g.notchHalfLength * 1e3, g.notchWidth * 1e3,
                sp.particleBodies.size(), sp.bondCount, omp_get_max_threads());
  std::printf("%s: material %s%s%s%s\n", who, s.material.c_str(),
              s.overridden.empty() ? "" : " (overridden: ", scene.info.at("material_overrides").c_str(),
              s.overridden.empty() ? "" : ")");
  if (t.bondLaw == BondLaw::Rock) {
    const RockStrength& k = t.rock;
    std::printf(
        "%s: Kn %g N/m, Kt %g N/m, e %g, mu %g, r %g m; rock bond law: Bn %g Pa, Bt %g Pa, sigma_t %g Pa, c %g Pa, "
        "phi %g deg, G_I %g J/m^2, G_II %g J/m^2\n",
        who, m.normalStiffness, m.tangentialStiffness, m.restitution, m.friction, t.specimen.sweepRadius,
        t.bondNormalModulus, t.bondTangentialModulus, k.tensileStrength, k.cohesion, k.frictionAngleDeg,
        k.fractureEnergyOpening, k.fractureEnergySliding);
    return;
  }
  std::printf("%s: Kn %g N/m, Kt %g N/m, e %g, mu %g, Bn %g Pa, Bt %g Pa, eps_th %g (%s, compression %s), r %g m\n",
              who, m.normalStiffness, m.tangentialStiffness, m.restitution, m.friction, t.bondNormalModulus,
              t.bondTangentialModulus, t.strainThreshold, criterionName(t.criterion),
              t.compressionCountsTowardFailure ? "counts" : "does not count", t.specimen.sweepRadius);
}

// --- -o FILE: the scene as built, for dsem run --------------------------------------

int writeSceneFile(Scene& scene, const RunSettings& s, const char* who) {
  if (s.vtkEvery != SceneRunOptions::kVtkAutomatic || s.checkpointEvery > 0)
    throw UsageError("-o writes the scene only: give --vtk-every, --no-vtk and --checkpoint-every to dsem run");
  // The cap goes with the scene, for `dsem run` to use.
  if (std::isfinite(s.maxStrain)) scene.info["run_max_strain"] = formatNumber(s.maxStrain);
  // The scene as built, before its first step: `dsem run FILE` runs it.
  saveScene(scene, s.sceneFile);
  std::printf("%s: scene written to %s (%s); run it with: dsem run %s --out DIR\n", who, s.sceneFile.c_str(),
              sceneFormatName(sceneFormatOf(s.sceneFile)), s.sceneFile.c_str());
  return 0;
}

// --- The run, and what it writes (apps/SceneRun.hpp) ----------------------------------

int runTest(Scene& scene, const CcnbdScene& test, const RunSettings& s, const char* who, bool brazilian,
            double buildWall) {
  const CcnbdSceneOptions& t = s.test;
  const std::string until = t.targetLoad > 0 ? "until " + formatNumber(t.targetLoad) + " N" : "until failure";
  std::printf("%s: strain rate %g 1/s (platens close at %g m/s), %s, output in %s\n", who, t.strainRate,
              test.loader->closingSpeed(), until.c_str(), s.out.c_str());
  std::fflush(stdout);
  SceneRunOptions run;
  run.out = s.out;
  run.source = brazilian ? "dsem brazilian" : "dsem ccnbd";
  run.maxStrain = s.maxStrain;
  run.historyEvery = s.historyEvery;
  run.vtkEvery = s.vtkEvery;
  run.checkpointEvery = s.checkpointEvery;
  run.quiet = s.quiet;
  run.pictures = s.pictures;
  run.buildWall = buildWall;
  return runScene(scene, run);
}

int platenTestCommand(const Args& args, bool brazilian) {
  const char* who = brazilian ? "brazilian" : "ccnbd";
  RunSettings s;
  if (!readFlags(args, brazilian, s)) return 0;
  completeSettings(s, brazilian);
  Scene scene;
  const auto tBuild = Clock::now();
  const CcnbdScene test = buildScene(scene, s, brazilian);
  printSetup(scene, test, s, who, brazilian);
  if (!s.sceneFile.empty()) return writeSceneFile(scene, s, who);
  return runTest(scene, test, s, who, brazilian, seconds(tBuild, Clock::now()));
}

}  // namespace

int ccnbdCommand(const Args& args) { return platenTestCommand(args, false); }

std::unique_ptr<Scene> platenTestScene(const Args& args, bool brazilian) {
  RunSettings s;
  if (!readFlags(args, brazilian, s)) throw UsageError("--help: nothing to build");
  if (!s.sceneFile.empty() || s.outGiven || s.vtkEvery != SceneRunOptions::kVtkAutomatic || s.checkpointEvery > 0)
    throw UsageError("-o, --out, --vtk-every, --no-vtk and --checkpoint-every belong to the run, not to the scene");
  completeSettings(s, brazilian);
  s.quiet = true;
  auto scene = std::make_unique<Scene>();
  buildScene(*scene, s, brazilian);
  if (std::isfinite(s.maxStrain)) scene->info["run_max_strain"] = formatNumber(s.maxStrain);
  return scene;
}
int brazilianCommand(const Args& args) { return platenTestCommand(args, true); }

}  // namespace dsem::cli
