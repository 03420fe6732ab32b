// `dsem ucs`: build the ISRM uniaxial compression test (a bonded prism between
// two rigid platens, specimens/UcsScene) and load it to failure, writing
// history.csv (with the axial and lateral strains), cracks.csv, summary.json
// (UCS, tangent E and nu at half the peak) and the pictures to --out
// (apps/SceneRun.hpp, apps/UcsAnalysis.hpp); or, with -o FILE, write the scene
// as built for `dsem run`. Its material flags are dsem ccnbd's.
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
#include "specimens/UcsScene.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace dsem::cli {

namespace {

using Clock = std::chrono::steady_clock;

// Closure / H at which an unfinished run stops: a rock's axial strain at its
// peak is a few 1e-3; 2 % leaves room for the platens' seating and softening.
constexpr double kDefaultUcsMaxStrain = 0.02;

struct UcsSettings {
  UcsSceneOptions test;
  std::string out = "ucs";
  bool particlesGiven = false;
  double maxStrain = kDefaultUcsMaxStrain;
  long historyEvery = 0;  // 0: automatic
  long vtkEvery = SceneRunOptions::kVtkAutomatic;
  std::string sceneFile;  // -o: write the scene there instead of running it
  bool quiet = false, pictures = true;
  int threads = 0;
  std::string material;
  std::string overridden;  // the material's values the command line replaced, comma-separated
};

// The count whose cells are the size of the default CCNBD disc's (3,164 cells
// over the 75 mm disc), so that the prism is the material that disc is.
long discSizedCells(const RectangleGeometry& g) {
  return rectangleCellsForDiscCellSize(g, DiscGeometry{}, DiscMeshOptions{});
}

const char* kUcsAbout =
    "Builds the ISRM uniaxial compression test: a bonded prism W x H (H/W in [2, 3]) extruded by B,\n"
    "between two rigid platens closing at a constant strain rate, and loads it until it fails (the\n"
    "load falls below half its peak). Reports the UCS = peak load / (W B), and Young's modulus and\n"
    "Poisson's ratio as the tangents at 50 % of the peak stress (fitted over 40-60 %) of the axial\n"
    "stress against the axial gauge (H/2 long, on the axis) and of the lateral gauge (across W).\n"
    "Strains are compression positive. Values are SI; a unit suffix converts (30mm, 50GPa, 10MPa).";

const char* kUcsFooter =
    "Writes DIR/history.csv (with axial_strain, lateral_strain), cracks.csv, summary.json,\n"
    "stress_strain.png, cracks.png and final.bin (dsem run DIR/final.bin goes on from it).\n"
    "Exit status: 0 failed (or --until-step), 1 error, 2 bad input, 3 numerical stability stop,\n"
    "4 stopped at --max-strain before failure, 130 interrupted.";

struct UcsPairedFlags {
  CLI::Option *vtkEvery = nullptr, *noVtk = nullptr;
};

void declareSpecimenFlags(CLI::App& app, UcsSettings& s) {
  UcsSceneOptions& u = s.test;
  DiscMeshOptions& mesh = u.test.specimen.mesh;
  auto def = [](double v) { return " (default " + formatNumber(v) + ")"; };
  auto length = [&](const char* name, const std::string& meaning, double& target) {
    quantityFlag(app, std::string("--") + name, Quantity::Length, meaning + def(target),
                 [&target](double v) { target = v; });
  };
  integerFlag(app, "--particles", "N",
              "target number of cells of the prism (default " + std::to_string(discSizedCells(u.geometry)) +
                  ": the default CCNBD disc's cell size; the mesh lands within 3 %)",
              [&s, &mesh](long n) {
                mesh.targetCells = static_cast<int>(std::clamp(n, -(1L << 30), 1L << 30));
                s.particlesGiven = true;
              });
  integerFlag(app, "--seed", "N", "mesh seed (default " + std::to_string(mesh.seed) + ")", [&mesh](long n) {
    if (n < 0) throw UsageError("--seed must be >= 0");
    mesh.seed = static_cast<std::uint64_t>(n);
  });
  choiceFlag(app, "--cell-order", {"hilbert", "mesher"},
             std::string("how the cells are numbered (default ") + cellOrderName(mesh.cellOrder) + ")",
             [&mesh](std::size_t k) { mesh.cellOrder = k == 0 ? CellOrder::Hilbert : CellOrder::Mesher; });
  length("width", "prism width W", u.geometry.width);
  length("height", "prism height H, along the load, 2 W to 3 W", u.geometry.height);
  length("thickness", "prism thickness B (the extrusion)", u.geometry.thickness);
  length("sweep-radius", "particle sweep radius r (bond length 2r)", u.test.specimen.sweepRadius);
}

void declareLawFlags(CLI::App& app, CcnbdSceneOptions& t) {
  textFlag(app, "--criterion", "linear|quadratic",
           std::string("paper law: bond failure by Eq. 2 (linear) or Eq. 1 (quadratic) (default ") +
               criterionName(t.criterion) + ")",
           [&t](const std::string& name) {
             try {
               t.criterion = criterionOrRefuse(name, "--criterion");
             } catch (const std::invalid_argument& e) {
               throw UsageError(e.what());
             }
           });
  declareMaterialFlags(app, t);  // --kn to --density, as dsem ccnbd's
  choiceFlag(app, "--compression-breaks", {"yes", "no"},
             std::string("paper law: whether compressive bond strain counts in the criterion (default ") +
                 (t.compressionCountsTowardFailure ? "yes" : "no") + ")",
             [&t](std::size_t k) { t.compressionCountsTowardFailure = k == 0; });
}

void declareLoadingFlags(CLI::App& app, CcnbdSceneOptions& t) {
  auto def = [](double v) { return " (default " + formatNumber(v) + ")"; };
  quantityFlag(app, "--strain-rate", Quantity::Rate, "platen closing speed / H" + def(t.strainRate),
               [&t](double v) { t.strainRate = v; });
  quantityFlag(app, "--ramp-time", Quantity::Time,
               "time over which the platens' speed rises from 0 (default automatic: two wave transits\n"
               "2 H / sqrt(Bn / density))",
               [&t](double v) { t.rampTime = v; });
  quantityFlag(app, "--damping", Quantity::Dimensionless, "Cundall numerical damping" + def(t.numericalDamping),
               [&t](double v) { t.numericalDamping = v; });
  quantityFlag(app, "--dt", Quantity::Time, "time step, 0 = automatic" + def(t.timeStep),
               [&t](double v) { t.timeStep = v; });
  quantityFlag(app, "--dt-safety", Quantity::Dimensionless,
               "automatic time step / stability limit" + def(t.timeStepSafety), [&t](double v) { t.timeStepSafety = v; });
}

UcsPairedFlags declareRunFlags(CLI::App& app, UcsSettings& s) {
  UcsPairedFlags paired;
  textFlag(app, "--out", "DIR", "output directory (default ucs)", [&s](const std::string& v) { s.out = v; });
  maxStrainFlag(app, "stop unfinished at this platen closure / H (default " + formatNumber(kDefaultUcsMaxStrain) + ")",
                [&s](double v) { s.maxStrain = v; });
  stepCountFlag(app, "--history-every", "steps between history rows (default: 5,000 rows at the --max-strain cap)",
                [&s](long n) { s.historyEvery = n; });
  paired.vtkEvery = stepCountFlag(app, "--vtk-every", "VTK frames every N steps (default: about 50 to the stop)",
                                  [&s](long n) { s.vtkEvery = n; });
  paired.noVtk = switchFlag(app, "--no-vtk", "no VTK frames", [] {});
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
  switchFlag(app, "--no-pictures", "no stress_strain.png and cracks.png", [&s] { s.pictures = false; });
  return paired;
}

UcsPairedFlags declareFlags(CLI::App& app, UcsSettings& s) {
  // Taken out of the arguments before they are parsed (expandMaterial); listed for the help.
  textFlag(app, "--material", "NAME|FILE",
           std::string("micro-parameters from a material (default ") + kDefaultMaterial +
               "), as for dsem ccnbd; flags override its values",
           [](const std::string&) {});
  declareSpecimenFlags(app, s);
  declareLawFlags(app, s.test.test);
  declareLoadingFlags(app, s.test.test);
  return declareRunFlags(app, s);
}

// The material's flags first, then the user's over them, as dsem ccnbd reads
// them. False when --help was asked for (and printed).
bool readFlags(const Args& userArgs, UcsSettings& s) {
  const std::string seeAlso = "dsem ucs --help";
  std::size_t materialWords = 0;
  const Args all = expandMaterial(userArgs, s.material, materialWords);
  const Args materialArgs(all.begin(), all.begin() + static_cast<long>(materialWords));
  const Args args(all.begin() + static_cast<long>(materialWords), all.end());
  {
    const auto app = commandApp("ucs", "", "");
    declareFlags(*app, s);
    parseFlags(*app, materialArgs, seeAlso);
  }
  // Declared again, so that the help shows the material's values as the defaults.
  const auto app = commandApp("ucs", "usage: dsem ucs [flags]", kUcsAbout, kUcsFooter);
  const UcsPairedFlags paired = declareFlags(*app, s);
  if (parseFlags(*app, args, seeAlso)) return false;
  if (givenLast(*app, {paired.vtkEvery, paired.noVtk}) == paired.noVtk) s.vtkEvery = SceneRunOptions::kVtkOff;
  const auto& keys = materialKeys();
  for (const CLI::Option* o : app->parse_order()) {
    const std::string name = o->get_name().substr(2);
    const bool listed = ("," + s.overridden + ",").find("," + name + ",") != std::string::npos;
    if (std::find(keys.begin(), keys.end(), name) != keys.end() && !listed)
      s.overridden += (s.overridden.empty() ? "" : ",") + name;
  }
  return true;
}

void completeSettings(UcsSettings& s) {
  DiscMeshOptions& mesh = s.test.test.specimen.mesh;
  mesh.notch = false;
  // Not given: the disc's cell size, for the prism as sized.
  if (!s.particlesGiven) mesh.targetCells = static_cast<int>(discSizedCells(s.test.geometry));
  if (s.threads > 0) omp_set_num_threads(s.threads);
  try {
    validateUcsSceneOptions(s.test);
  } catch (const std::invalid_argument& e) {
    throwAsUsageError(e);
  }
}

UcsScene buildScene(Scene& scene, const UcsSettings& s) {
  scene.log = s.quiet ? nullptr : &std::cout;
  UcsScene test;
  try {
    test = buildUcsScene(scene, s.test);
  } catch (const std::invalid_argument& e) {
    throwAsUsageError(e);
  }
  if (s.historyEvery > 0) test.history->rowEvery = s.historyEvery;
  scene.info["material"] = s.material;
  scene.info["material_overrides"] = s.overridden;  // "" none
  // The cap goes with the scene: `dsem run` of it, or of its final.bin, keeps it.
  scene.info["run_max_strain"] = formatNumber(s.maxStrain);
  return test;
}

void printSetup(const UcsScene& test, const UcsSettings& s) {
  const CcnbdSceneOptions& t = s.test.test;
  const RectangleGeometry& g = s.test.geometry;
  const Material& m = t.specimen.material;
  std::printf("ucs: prism W %g mm x H %g mm x B %g mm, %zu particles, %d bonds, %d thread(s)\n", g.width * 1e3,
              g.height * 1e3, g.thickness * 1e3, test.specimen.particleBodies.size(), test.specimen.bondCount,
              omp_get_max_threads());
  std::printf("ucs: material %s%s%s%s\n", s.material.c_str(), s.overridden.empty() ? "" : " (overridden: ",
              s.overridden.c_str(), s.overridden.empty() ? "" : ")");
  std::printf("ucs: Kn %g N/m, Kt %g N/m, e %g, mu %g, r %g m, Bn %g Pa, Bt %g Pa, ", m.normalStiffness,
              m.tangentialStiffness, m.restitution, m.friction, t.specimen.sweepRadius, t.bondNormalModulus,
              t.bondTangentialModulus);
  if (t.bondLaw == BondLaw::Rock)
    std::printf("rock bond law: sigma_t %g Pa, c %g Pa, phi %g deg, G_I %g J/m^2, G_II %g J/m^2\n",
                t.rock.tensileStrength, t.rock.cohesion, t.rock.frictionAngleDeg, t.rock.fractureEnergyOpening,
                t.rock.fractureEnergySliding);
  else
    std::printf("paper bond law: eps_th %g (%s, compression %s)\n", t.strainThreshold, criterionName(t.criterion),
                t.compressionCountsTowardFailure ? "counts" : "does not count");
  std::printf("ucs: strain rate %g 1/s (platens close at %g m/s), until failure, output in %s\n", t.strainRate,
              test.loader->closingSpeed(), s.out.c_str());
  std::fflush(stdout);
}

int writeSceneFile(Scene& scene, const UcsSettings& s) {
  if (s.vtkEvery != SceneRunOptions::kVtkAutomatic)
    throw UsageError("-o writes the scene only: give --vtk-every and --no-vtk to dsem run");
  saveScene(scene, s.sceneFile);
  std::printf("ucs: scene written to %s (%s); run it with: dsem run %s --out DIR\n", s.sceneFile.c_str(),
              sceneFormatName(sceneFormatOf(s.sceneFile)), s.sceneFile.c_str());
  return 0;
}

int runTest(Scene& scene, const UcsSettings& s, double buildWall) {
  SceneRunOptions run;
  run.out = s.out;
  run.source = "dsem ucs";
  run.maxStrain = s.maxStrain;
  run.historyEvery = s.historyEvery;
  run.vtkEvery = s.vtkEvery;
  run.quiet = s.quiet;
  run.pictures = s.pictures;
  run.buildWall = buildWall;
  return runScene(scene, run);
}

}  // namespace

std::unique_ptr<Scene> ucsTestScene(const Args& args) {
  UcsSettings s;
  if (!readFlags(args, s)) throw UsageError("--help: nothing to build");
  if (!s.sceneFile.empty() || s.vtkEvery != SceneRunOptions::kVtkAutomatic)
    throw UsageError("-o, --vtk-every and --no-vtk belong to the run, not to the scene");
  completeSettings(s);
  s.quiet = true;
  auto scene = std::make_unique<Scene>();
  buildScene(*scene, s);
  return scene;
}

int ucsCommand(const Args& args) {
  UcsSettings s;
  if (!readFlags(args, s)) return 0;
  completeSettings(s);
  Scene scene;
  const auto tBuild = Clock::now();
  const UcsScene test = buildScene(scene, s);
  const double buildWall = std::chrono::duration<double>(Clock::now() - tBuild).count();
  printSetup(test, s);
  if (!s.sceneFile.empty()) return writeSceneFile(scene, s);
  return runTest(scene, s, buildWall);
}

}  // namespace dsem::cli
