// `dsem ccnbd`: build the Cracked Chevron Notched Brazilian Disc test and run it
// to failure (or to a target load), writing history.csv, cracks.csv,
// summary.json and the pictures to --out (apps/SceneRun.hpp); or, with -o FILE,
// write the scene as built to a scene file for `dsem run`.
#include "apps/Commands.hpp"
#include "apps/MaterialFiles.hpp"
#include "apps/SceneRun.hpp"
#include "apps/Units.hpp"
#include "engines/HistoryRecorder.hpp"
#include "engines/PlatenLoader.hpp"
#include "io/SceneArchive.hpp"
#include "scene/Scene.hpp"
#include "specimens/CcnbdScene.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <sstream>
#include <vector>

namespace dsem::cli {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

std::string shortNumber(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

struct RunSettings {
  CcnbdSceneOptions test;
  std::string out;
  long historyEvery = 0;  // steps between history rows; 0 = automatic
  // Platen closure / D at which an unfinished run stops: 0.3 % is 225 um on the
  // default disc, half again past the furthest any run here got without failing.
  double maxStrain = NAN;  // not given: SceneRunOptions::kDefaultMaxStrain
  long vtkEvery = SceneRunOptions::kVtkAutomatic, checkpointEvery = 0;
  std::string sceneFile;  // -o: write the scene there instead of running it
  bool quiet = false;
  bool pictures = true;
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

std::string helpText(const std::vector<QuantityFlag>& flags, const RunSettings& s, bool brazilian,
                     const std::string& material) {
  std::ostringstream os;
  if (brazilian)
    os << "usage: dsem brazilian [flags]\n"
          "Builds a plain (un-notched) Brazilian disc of bonded sphero-prisms between two rigid platens,\n"
          "loads it at a constant strain rate until it fails (the load falls below half its peak) and\n"
          "reports the tensile strength 2P/(pi D B) at the peak load P and, from the lateral extension\n"
          "before the first break, the Young's modulus. The same flags as dsem ccnbd, less the notch.\n";
  else
    os << "usage: dsem ccnbd [flags]\n"
          "Builds a CCNBD specimen of bonded sphero-prisms between two rigid platens and loads it\n"
          "at a constant strain rate until it fails (the load falls below half its peak).\n";
  os << "Values are SI; a unit suffix converts (75mm, 50GPa, 2kN, 1e7N/m, 2.65g/cm3, 5ns).\n"
        "Defaults shown are those of the material in use ("
     << material << ").\n\n";
  os << "  --material NAME|FILE      micro-parameters from a material (default " << kDefaultMaterial << "; built in:";
  for (const auto& n : builtInMaterialNames()) os << " " << n;
  os << ");\n"
        "                            flags given after it, or anywhere, override its values\n";
  os << "  --out DIR                 output directory (default " << (brazilian ? "brazilian" : "ccnbd_beta<BETA>")
     << ")\n";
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
  os << "  --method dynamic|static|hybrid  how the test is solved (default dynamic): explicit dynamics;\n"
        "                            static: one equilibrium per load increment (Newton, sparse), bonds\n"
        "                            breaking one event at a time; hybrid: static until the first bond is about\n"
        "                            to break, then dynamics at the loading rate (docs/methods.md)\n";
  os << "  --contact-kernels planar|3d  feature pairs measured in the plane (default) or with the 3D kernels\n";
  os << "  --edge-force-point closest|mean  where a pair of level edges is loaded in the explicit law: its closest\n"
        "                            points (default, as calibrated) or the static method's continuous mean point\n";
  os << "  --static-increment -      static/hybrid: platen closure / D per load increment (default "
     << shortNumber(s.test.staticIncrementStrain) << ")\n";
  os << "  --handover-ratio -        hybrid: hand over when the worst bond reaches this fraction of its criterion\n"
        "                            (default 1: just before the first break; 0: static, breaks one event at a time,\n"
        "                            for as long as static equilibrium holds)\n";
  os << "  --until-failure           stop when the load falls below half its peak (the default)\n";
  os << "  --until-load N            stop when the load reaches N newtons instead\n";
  os << "  --max-strain -            stop unfinished at this platen closure / D (default "
     << SceneRunOptions::kDefaultMaxStrain << ")\n";
  os << "  --history-every N         steps between history rows (default: 5,000 rows at the --max-strain cap)\n";
  os << "  --vtk-every N             VTK frames every N steps (default: about 50 to the stop, and the last)\n";
  os << "  --no-vtk                  no VTK frames (else DIR/vtk/*.vtu, listed by DIR/scene.pvd and scene.visit)\n";
  os << "  --checkpoint-every N      write DIR/checkpoint.bin every N steps (resume: dsem run DIR/checkpoint.bin)\n";
  os << "  -o FILE                   write the scene to FILE (.xml, .xml.gz or .bin) instead of running it\n";
  os << "  --threads N               OpenMP threads (default: all cores)\n";
  os << "  --quiet                   no progress lines\n";
  os << "  --no-pictures             no load_cmod.png and cracks.png (the numbers only)\n\n";
  os << "Writes DIR/history.csv, cracks.csv, summary.json, load_cmod.png, cracks.png and final.bin\n"
        "(the final state: dsem run DIR/final.bin goes on from it).\n"
        "Exit status: 0 finished, 1 error, 2 bad input, 3 numerical stability stop,\n"
        "4 stopped at --max-strain before failure or the target load, 5 static equilibrium lost\n"
        "(--method static: the message says where; the files hold the curve up to there), 130 interrupted\n"
        "(Ctrl-C or SIGTERM ends the run after the current step and still writes every file).\n";
  return os.str();
}

void positive(const char* what, double v) {
  if (!(v > 0) || !std::isfinite(v)) throw UsageError(std::string("--") + what + " must be > 0");
}
void nonNegative(const char* what, double v) {
  if (!(v >= 0) || !std::isfinite(v)) throw UsageError(std::string("--") + what + " must be >= 0");
}

}  // namespace

namespace {

bool isMaterialKey(const std::string& flag) {
  const auto& keys = materialKeys();
  return std::find(keys.begin(), keys.end(), flag) != keys.end();
}

int platenTestCommand(const Args& userArgs, bool brazilian) {
  std::string materialName;
  std::size_t materialFlagCount = 0;  // args[0, this) are the material's, the rest the user's
  const Args args = expandMaterial(userArgs, materialName, materialFlagCount);
  std::vector<std::string> overridden;
  RunSettings s;
  CcnbdSceneOptions& t = s.test;
  DiscGeometry& g = t.specimen.geometry;
  Material& m = t.specimen.material;
  // Material's defaults are the paper's Table 4 and the tuff's density.

  const std::vector<QuantityFlag> flags = {
      {"beta", Quantity::Angle, "notch angle from the loading axis", &g.notchAngleDeg,
       [](double v) {
         if (!(v >= -90 && v <= 180)) throw UsageError("--beta must be in [-90, 180] deg");
       }},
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
       [](double v) {
         if (!(v > 0 && v <= 1)) throw UsageError("--restitution must be in (0, 1]");
       }},
      {"mu", Quantity::Dimensionless, "contact friction coefficient", &m.friction,
       [](double v) { nonNegative("mu", v); }},
      {"bn", Quantity::Pressure, "bond normal modulus Bn", &t.bondNormalModulus, [](double v) { positive("bn", v); }},
      {"bt", Quantity::Pressure, "bond tangential modulus Bt", &t.bondTangentialModulus,
       [](double v) { positive("bt", v); }},
      {"eps-th", Quantity::Dimensionless, "bond failure strain threshold", &t.strainThreshold,
       [](double v) {
         if (!(v > 0 && v < 1)) throw UsageError("--eps-th must be in (0, 1)");
       }},
      {"density", Quantity::Density, "particle density", &m.density, [](double v) { positive("density", v); }},
      {"strain-rate", Quantity::Rate, "platen closing speed / D", &t.strainRate,
       [](double v) { positive("strain-rate", v); }},
      {"damping", Quantity::Dimensionless, "Cundall numerical damping in the integrator (0: none, the paper's model)",
       &t.numericalDamping,
       [](double v) {
         if (!(v >= 0 && v < 1)) throw UsageError("--damping must be in [0, 1)");
       }},
      {"dt", Quantity::Time, "time step, 0 = automatic (--dt-safety x stability limit)", &t.timeStep,
       [](double v) { nonNegative("dt", v); }},
      {"dt-safety", Quantity::Dimensionless, "automatic time step / stability limit", &t.timeStepSafety,
       [](double v) {
         if (!(v > 0 && v <= 1)) throw UsageError("--dt-safety must be in (0, 1]");
       }},
  };

  bool outGiven = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(helpText(flags, s, brazilian, materialName).c_str(), stdout);
      return 0;
    }
    bool matched = false;
    for (const auto& f : flags) {
      if (a == std::string("--") + f.name) {
        const double v = parseQuantity(a, value(), f.quantity);
        f.check(v);
        *f.target = v;
        matched = true;
        if (i >= materialFlagCount && isMaterialKey(f.name)) overridden.push_back(f.name);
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
      if (i >= materialFlagCount) overridden.push_back("criterion");
      const std::string c = value();
      if (c == "linear")
        t.criterion = FailureCriterion::Linear;
      else if (c == "quadratic")
        t.criterion = FailureCriterion::Quadratic;
      else
        throw UsageError("--criterion must be linear or quadratic, not '" + c + "'");
    } else if (a == "--compression-breaks") {
      if (i >= materialFlagCount) overridden.push_back("compression-breaks");
      const std::string c = value();
      if (c == "yes")
        t.compressionCountsTowardFailure = true;
      else if (c == "no")
        t.compressionCountsTowardFailure = false;
      else
        throw UsageError("--compression-breaks must be yes or no, not '" + c + "'");
    } else if (a == "--method") {
      const std::string c = value();
      if (c == "dynamic")
        t.method = SolutionMethod::Dynamic;
      else if (c == "static")
        t.method = SolutionMethod::Static;
      else if (c == "hybrid")
        t.method = SolutionMethod::Hybrid;
      else
        throw UsageError("--method must be dynamic, static or hybrid, not '" + c + "'");
    } else if (a == "--edge-force-point") {
      const std::string c = value();
      if (c == "closest")
        t.edgeMeanForcePoint = false;
      else if (c == "mean")
        t.edgeMeanForcePoint = true;
      else
        throw UsageError("--edge-force-point must be closest or mean, not '" + c + "'");
    } else if (a == "--contact-kernels") {
      const std::string c = value();
      if (c == "planar")
        t.planarContactKernels = true;
      else if (c == "3d")
        t.planarContactKernels = false;
      else
        throw UsageError("--contact-kernels must be planar or 3d, not '" + c + "'");
    } else if (a == "--static-increment") {
      t.staticIncrementStrain = parseQuantity(a, value(), Quantity::Dimensionless);
      if (!(t.staticIncrementStrain > 0 && t.staticIncrementStrain <= 1e-3))
        throw UsageError("--static-increment must be in (0, 1e-3] (platen closure / D per load increment)");
    } else if (a == "--handover-ratio") {
      t.handoverRatio = parseQuantity(a, value(), Quantity::Dimensionless);
      if (!(t.handoverRatio >= 0 && t.handoverRatio <= 1))
        throw UsageError("--handover-ratio must be in [0, 1] (0: where static equilibrium is lost)");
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
    } else if (a == "-o") {
      s.sceneFile = value();
      try {
        sceneFormatOf(s.sceneFile);
      } catch (const SceneFileError& e) {
        throw UsageError(std::string("-o ") + e.what());
      }
    } else if (a == "--vtk-every") {
      s.vtkEvery = parseInteger(a, value());
      if (s.vtkEvery < 1) throw UsageError("--vtk-every must be >= 1");
    } else if (a == "--no-vtk") {
      s.vtkEvery = SceneRunOptions::kVtkOff;
    } else if (a == "--checkpoint-every") {
      s.checkpointEvery = parseInteger(a, value());
      if (s.checkpointEvery < 1) throw UsageError("--checkpoint-every must be >= 1");
    } else if (a == "--quiet") {
      s.quiet = true;
    } else if (a == "--no-pictures") {
      s.pictures = false;
    } else {
      throw UsageError("unknown flag '" + a + "' (see dsem " + (brazilian ? "brazilian" : "ccnbd") + " --help)");
    }
  }
  if (brazilian) t.specimen.mesh.notch = false;
  if (!outGiven) s.out = brazilian ? std::string("brazilian") : "ccnbd_beta" + shortNumber(g.notchAngleDeg);
  if (s.threads > 0) omp_set_num_threads(s.threads);

  // Every input is checked before anything is built or written.
  try {
    validateDiscInputs(g, t.specimen.mesh);
    validateCcnbdSceneOptions(t);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

  Scene scene;
  scene.log = s.quiet ? nullptr : &std::cout;
  const auto tBuild = Clock::now();
  CcnbdScene test;
  try {
    test = buildCcnbdScene(scene, t);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (s.historyEvery > 0) test.history->rowEvery = s.historyEvery;
  scene.info["material"] = materialName;
  {
    std::string list;
    for (const auto& name : overridden)
      if (list.find(name) == std::string::npos) list += (list.empty() ? "" : ",") + name;
    // Which of the material's values the command line replaced ("" none).
    scene.info["material_overrides"] = list;
    if (brazilian) scene.info["builder"] = "dsem brazilian";
  }
  const Specimen& sp = test.specimen;
  const std::string criterionName = t.criterion == FailureCriterion::Linear ? "linear" : "quadratic";
  const char* who = brazilian ? "brazilian" : "ccnbd";
  if (brazilian)
    std::printf("%s: plain disc, D %g mm, B %g mm, %zu particles, %d bonds, %d thread(s)\n", who, g.diameter * 1e3,
                g.thickness * 1e3, sp.particleBodies.size(), sp.bondCount, omp_get_max_threads());
  else
    std::printf("%s: beta %g deg, D %g mm, B %g mm, notch %g x %g mm, %zu particles, %d bonds, %d thread(s)\n", who,
                g.notchAngleDeg, g.diameter * 1e3, g.thickness * 1e3, 2 * g.notchHalfLength * 1e3, g.notchWidth * 1e3,
                sp.particleBodies.size(), sp.bondCount, omp_get_max_threads());
  std::printf("%s: material %s%s%s%s\n", who, materialName.c_str(),
              overridden.empty() ? "" : " (overridden: ", scene.info["material_overrides"].c_str(),
              overridden.empty() ? "" : ")");
  std::printf("%s: Kn %g N/m, Kt %g N/m, e %g, mu %g, Bn %g Pa, Bt %g Pa, eps_th %g (%s, compression %s), r %g m\n",
              who, m.normalStiffness, m.tangentialStiffness, m.restitution, m.friction, t.bondNormalModulus,
              t.bondTangentialModulus, t.strainThreshold, criterionName.c_str(),
              t.compressionCountsTowardFailure ? "counts" : "does not count", t.specimen.sweepRadius);
  if (!s.sceneFile.empty()) {
    if (s.vtkEvery != SceneRunOptions::kVtkAutomatic || s.checkpointEvery > 0)
      throw UsageError("-o writes the scene only: give --vtk-every, --no-vtk and --checkpoint-every to dsem run");
    // The cap goes with the scene, for `dsem run` to use.
    if (std::isfinite(s.maxStrain)) scene.info["run_max_strain"] = shortNumber(s.maxStrain);
    // The scene as built, before its first step: `dsem run FILE` runs it.
    saveScene(scene, s.sceneFile);
    std::printf("%s: scene written to %s (%s); run it with: dsem run %s --out DIR\n", who, s.sceneFile.c_str(),
                sceneFormatName(sceneFormatOf(s.sceneFile)), s.sceneFile.c_str());
    return 0;
  }
  std::printf("%s: strain rate %g 1/s (platens close at %g m/s), %s, output in %s\n", who, t.strainRate,
              test.loader->closingSpeed(),
              t.targetLoad > 0 ? ("until " + shortNumber(t.targetLoad) + " N").c_str() : "until failure",
              s.out.c_str());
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
  run.buildWall = seconds(tBuild, Clock::now());
  return runScene(scene, run);
}

}  // namespace

int ccnbdCommand(const Args& args) { return platenTestCommand(args, false); }
int brazilianCommand(const Args& args) { return platenTestCommand(args, true); }

}  // namespace dsem::cli
