// Issue 11: named materials, the calibration fit, the Brazilian disc's closed
// forms, and the resumable runs of `dsem calibrate` and `dsem sweep`.
#include "TestSupport.hpp"
#include "apps/CalibrationFit.hpp"
#include "apps/Commands.hpp"
#include "apps/MaterialFiles.hpp"
#include "apps/PointRuns.hpp"
#include "apps/Units.hpp"
#include "io/SceneArchive.hpp"
#include "scene/Scene.hpp"
#include "specimens/BrazilianDisc.hpp"
#include "specimens/CcnbdScene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>

namespace {

using dsem::testing::CommandResult;
using dsem::testing::runDsem;
using dsem::testing::slurp;
using dsem::testing::TempDir;

double infoNumber(const dsem::Scene& s, const std::string& key) { return std::stod(s.info.at(key)); }

TEST(Materials, PaperTable4ReproducesTheTableExactly) {
  TempDir dir;
  const CommandResult r = runDsem("ccnbd --material paper-table4 --particles 100 -o " + dir.file("s.xml"));
  ASSERT_EQ(r.status, 0) << r.output;
  const auto scene = dsem::loadScene(dir.file("s.xml"));
  // Table 4 of the paper, as SI.
  EXPECT_EQ(infoNumber(*scene, "kn_N_per_m"), 1e7);
  EXPECT_EQ(infoNumber(*scene, "kt_N_per_m"), 1e7);
  EXPECT_EQ(infoNumber(*scene, "restitution"), 0.2);
  EXPECT_EQ(infoNumber(*scene, "mu"), 0.3);
  EXPECT_EQ(infoNumber(*scene, "bn_Pa"), 50e9);
  EXPECT_EQ(infoNumber(*scene, "bt_Pa"), 10e9);
  EXPECT_EQ(infoNumber(*scene, "eps_th"), 0.015);
  EXPECT_EQ(scene->info.at("criterion"), "linear");
  EXPECT_EQ(scene->info.at("compression_breaks"), "yes");
  EXPECT_EQ(scene->info.at("material"), "paper-table4");
  EXPECT_EQ(scene->info.at("material_overrides"), "");
}

TEST(Materials, TheDefaultIsTheCalibratedSetAndFlagsOverrideIt) {
  TempDir dir;
  const auto tuff = dsem::cli::loadMaterial("brisbane-tuff");
  ASSERT_EQ(runDsem("ccnbd --particles 100 -o " + dir.file("a.xml")).status, 0);
  const auto a = dsem::loadScene(dir.file("a.xml"));
  EXPECT_EQ(a->info.at("material"), dsem::cli::kDefaultMaterial);
  EXPECT_EQ(std::string(dsem::cli::kDefaultMaterial), "brisbane-tuff");
  using dsem::cli::parseQuantity;
  using dsem::cli::Quantity;
  int checked = 0;
  for (const auto& [key, value] : tuff.values) {
    if (key == "kn") {
      EXPECT_EQ(infoNumber(*a, "kn_N_per_m"), parseQuantity("kn", value, Quantity::Stiffness));
      ++checked;
    } else if (key == "bt") {
      EXPECT_EQ(infoNumber(*a, "bt_Pa"), parseQuantity("bt", value, Quantity::Pressure));
      ++checked;
    } else if (key == "tensile-strength") {
      EXPECT_EQ(infoNumber(*a, "bond_tensile_strength_Pa"), parseQuantity("tensile-strength", value, Quantity::Pressure));
      ++checked;
    } else if (key == "bond-law") {
      EXPECT_EQ(a->info.at("bond_law"), value);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4);
  EXPECT_EQ(a->info.at("bond_law"), "rock");
  // An explicit flag wins over the material, before or after --material.
  ASSERT_EQ(
      runDsem("ccnbd --kn 3.5e7 --material paper-table4 --beta 30 --particles 100 -o " + dir.file("b.xml")).status, 0);
  const auto b = dsem::loadScene(dir.file("b.xml"));
  EXPECT_EQ(infoNumber(*b, "kn_N_per_m"), 3.5e7);
  EXPECT_EQ(infoNumber(*b, "kt_N_per_m"), 1e7);
  EXPECT_EQ(b->info.at("material_overrides"), "kn");  // beta is not a material value
}

// Programs that build the test without the command line (bench_ccnbd_run)
// get the command's default disc from applyMaterial.
TEST(Materials, ApplyingTheDefaultMaterialBuildsTheCommandsDisc) {
  TempDir dir;
  ASSERT_EQ(runDsem("ccnbd --particles 100 -o " + dir.file("c.xml")).status, 0);
  const auto command = dsem::loadScene(dir.file("c.xml"));
  dsem::Scene built;
  dsem::CcnbdSceneOptions o;
  o.specimen.mesh.targetCells = 100;
  dsem::cli::applyMaterial(dsem::cli::loadMaterial(dsem::cli::kDefaultMaterial), o);
  dsem::buildCcnbdScene(built, o);
  for (const char* key : {"kn_N_per_m", "kt_N_per_m", "restitution", "mu", "density_kg_per_m3", "bn_Pa", "bt_Pa",
                          "bond_law", "bond_tensile_strength_Pa", "bond_cohesion_Pa", "bond_friction_angle_deg",
                          "fracture_energy_I_J_per_m2", "fracture_energy_II_J_per_m2", "platen_stiffness_Pa_per_m"})
    EXPECT_EQ(built.info.at(key), command->info.at(key)) << key;
}

TEST(Materials, BadMaterialFilesGiveOneClearError) {
  TempDir dir;
  const struct {
    const char* text;
    const char* message;
  } cases[] = {
      {"kn = 1e7 N/m\nstiffness = 3\n", "line 2: unknown field 'stiffness'"},
      {"kn = 1e7 N/m\nkn = 2e7 N/m\n", "line 2: 'kn' is given twice"},
      {"kn 1e7\n", "line 1: expected 'key = value'"},
      {"# nothing\n", "no material fields"},
      {"kn = soft\n", "'soft' is not a number"},
      {"kn = -1e7 N/m\n", "--kn must be > 0"},
      {"bn = 50 GN/m\n", "unknown unit 'GN/m'"},
      {"kn = 1e7 N/m\ncompression-breaks = maybe\n", "line 2: 'compression-breaks' must be yes or no, not 'maybe'"},
      // A value that passes its own rule but derives a stiffness no step can sum.
      {"kn = 1e7 N/m\nbt = 1e300\n", "--bt must be at most 3.33333e+19 Pa (the stiffness it gives a bond or contact"},
  };
  int k = 0;
  for (const auto& c : cases) {
    std::string name = "m";  // piece by piece: `"m" + std::string` trips GCC 12's false -Wrestrict (PR 105329)
    name += std::to_string(k++);
    name += ".material";
    const std::string path = dir.file(name);
    std::ofstream(path) << c.text;
    const CommandResult r = runDsem("ccnbd --material " + path + " --particles 100 -o " + dir.file("x.xml"));
    EXPECT_EQ(r.status, 2) << c.text << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.text << " -> " << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir.file("x.xml")));
  }
  const CommandResult missing = runDsem("ccnbd --material no-such-rock -o " + dir.file("x.xml"));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.output.find("not a built-in material (brisbane-tuff, brisbane-tuff-eq2, paper-table4)"), std::string::npos)
      << missing.output;
}

// A synthetic map, CMOD = c kn^p bt^q at each angle, is a power law: the
// log-log interpolation is exact for it, so the fit must land on the point
// that made the targets.
TEST(CalibrationFit, RecoversThePointOfAPowerLawMap) {
  const std::vector<double> kn{0.5, 1, 2, 4, 8}, bt{0.03, 0.1, 0.3, 1, 3};
  auto law = [](double c, double p, double q) {
    return [=](double k, double b) { return c * std::pow(k, p) * std::pow(b, q); };
  };
  const auto open = law(12.8e-6, -0.9, -0.05), close = law(-21.8e-6, -0.8, -0.2);
  std::vector<dsem::cli::CmodMap> maps(2);
  for (int m = 0; m < 2; ++m) {
    maps[m].knRatios = kn;
    maps[m].btRatios = bt;
    maps[m].cmod.assign(kn.size(), std::vector<double>(bt.size()));
    for (std::size_t i = 0; i < kn.size(); ++i)
      for (std::size_t j = 0; j < bt.size(); ++j)
        maps[m].cmod[i][j] = m == 0 ? open(kn[i], bt[j]) : close(kn[i], bt[j]);
  }
  const double kTrue = 2.9, bTrue = 0.37;
  const std::vector<dsem::cli::CalibrationTarget> targets{{0, open(kTrue, bTrue)}, {70, close(kTrue, bTrue)}};
  const auto fit = dsem::cli::fitCalibration(maps, targets);
  EXPECT_NEAR(fit.knRatio / kTrue - 1, 0, 1e-6);
  EXPECT_NEAR(fit.btRatio / bTrue - 1, 0, 1e-6);
  EXPECT_LT(fit.misfit, 1e-12);
  EXPECT_FALSE(fit.onBoundary);
  // Targets beyond the grid: the best point sits on its edge, and says so.
  const std::vector<dsem::cli::CalibrationTarget> far{{0, open(20, 0.3)}, {70, close(20, 0.3)}};
  EXPECT_TRUE(dsem::cli::fitCalibration(maps, far).onBoundary);
}

// The lateral extension of a Brazilian disc, from the Hondros point-load
// stresses integrated numerically along the diameter across the load, against
// the closed form that dsem brazilian uses for the Young's modulus.
TEST(BrazilianDisc, LateralExtensionClosedFormMatchesTheIntegratedStrain) {
  const double P = 1e4, D = 0.075, B = 0.03, E = 20e9, nu = 0.24, pi = std::numbers::pi;
  const int n = 200000;  // Simpson intervals over -D/2..D/2
  double sumX = 0, sumY = 0;
  for (int k = 0; k <= n; ++k) {
    const double x = -D / 2 + D * k / n;
    const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
    const double q = D * D + 4 * x * x;
    const double sxx = 2 * P / (pi * D * B) * std::pow((D * D - 4 * x * x) / q, 2);
    const double syy = -2 * P / (pi * D * B) * (4 * std::pow(D, 4) / (q * q) - 1);
    sumX += w * (sxx - nu * syy) / E;
    sumY += w * syy;
  }
  const double h = D / n / 3;
  EXPECT_NEAR(sumY * h * B / -P, 1, 1e-9);  // equilibrium: the diameter carries P
  const double dD = sumX * h;
  EXPECT_NEAR(dD / (P * (4 / pi - 1 + nu) / (E * B)) - 1, 0, 1e-9);
  EXPECT_NEAR(dsem::youngsModulusFromLateralExtension(dD / P, B, nu) / E - 1, 0, 1e-9);
  EXPECT_DOUBLE_EQ(dsem::brazilianTensileStrength(P, D, B), 2 * P / (pi * D * B));
}

TEST(BrazilianDisc, CommandReportsTheStrengthOfItsPeakLoad) {
  TempDir dir;
  const CommandResult r =
      runDsem("brazilian --material brisbane-tuff-eq2 --particles 120 --strain-rate 20 --no-vtk --quiet --threads 1 --out " + dir.file("run"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("tensile strength 2P/(pi D B)"), std::string::npos) << r.output;
  const auto s = dsem::cli::readSummary(dir.file("run/summary.json"));
  EXPECT_EQ(s.at("gauge"), "lateral");
  EXPECT_EQ(s.at("notch"), "no");
  const double peak = dsem::cli::summaryNumber(s, "peak_load_N");
  EXPECT_GT(peak, 0);
  EXPECT_DOUBLE_EQ(dsem::cli::summaryNumber(s, "tensile_strength_Pa"), 2 * peak / (std::numbers::pi * 0.075 * 0.03));
  EXPECT_TRUE(std::isfinite(dsem::cli::summaryNumber(s, "lateral_extension_per_load_before_damage_m_per_N")));
  EXPECT_EQ(s.count("cmod_at_2000N_m"), 0u);  // a plain disc has no CMOD
  // Its gauge column is named for what it measures.
  const std::string history = slurp(dir.file("run/history.csv"));
  EXPECT_EQ(history.substr(0, history.find('\n')).find("cmod_m"), std::string::npos);
  EXPECT_NE(history.substr(0, history.find('\n')).find(",lateral_extension_m,"), std::string::npos);
  // Where matplotlib is there, the picture reads the renamed column.
  if (std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(std::filesystem::exists(dir.file("run/load_cmod.png"))) << r.output;
    EXPECT_EQ(r.output.find("no pictures"), std::string::npos) << r.output;
  }
}

// The CMOD columns of a calibration.csv (all but the wall time and folder).
std::vector<std::string> tableWithoutWallTimes(const std::string& csv) {
  std::vector<std::string> rows;
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::string x;
    std::istringstream l(line);
    while (std::getline(l, x, ',')) f.push_back(x);
    if (f.size() > 14) f[14] = "";  // wall_s
    std::string joined;
    for (const auto& v : f) joined += v + ",";
    rows.push_back(joined);
  }
  return rows;
}

// A calibration killed (SIGKILL, as a crash would) after its first finished
// point resumes: the rerun skips what was finished, resumes the points that
// were running from their final state, and writes the same table, bit for bit
// in every CMOD, as a calibration that ran at once.
TEST(Calibrate, ResumesAfterAKillAndReproducesTheTable) {
  TempDir dir;
  const std::string common =
      "calibrate --material brisbane-tuff-eq2 --particles 60 --kn-ratios 2,8 --bt-ratios 0.1,3 --refine 1 --confirm-particles 60 --jobs 2 -- "
      "--strain-rate 5";
  const CommandResult once = runDsem(common.substr(0, 9) + " --out " + dir.file("once") + common.substr(9));
  ASSERT_EQ(once.status, 0) << once.output;
  const CommandResult killed =
      runDsem(common.substr(0, 9) + " --out " + dir.file("twice") + common.substr(9), "DSEM_TEST_KILL_POOL_AFTER=1");
  EXPECT_EQ(killed.status, -1) << killed.output;  // SIGKILL
  EXPECT_FALSE(std::filesystem::exists(dir.file("twice/calibration.csv")));
  const CommandResult resumed = runDsem(common.substr(0, 9) + " --out " + dir.file("twice") + common.substr(9));
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  // The first two points run side by side; the second (Bt/Btr = 3: a time
  // step 2.4 times shorter) is still running when the pool dies, and resumes.
  EXPECT_NE(resumed.output.find("8 grid points, 1 finished earlier, 7 to run"), std::string::npos) << resumed.output;
  EXPECT_NE(slurp(dir.file("twice/points/b0_kn2_bt3/run.log")).find("resuming at step"), std::string::npos);
  EXPECT_EQ(tableWithoutWallTimes(slurp(dir.file("once/calibration.csv"))),
            tableWithoutWallTimes(slurp(dir.file("twice/calibration.csv"))));
  EXPECT_EQ(slurp(dir.file("once/fit.json")), slurp(dir.file("twice/fit.json")));
  EXPECT_NE(once.output.find("calibrate: fit 1: Kn/Knr ="), std::string::npos) << once.output;
  EXPECT_TRUE(std::filesystem::exists(dir.file("once/calibrated.material")));
  // The fitted material loads as a material file.
  EXPECT_NO_THROW(dsem::cli::loadMaterial(dir.file("once/calibrated.material")));
  // A third run has nothing left to do.
  const CommandResult again = runDsem(common.substr(0, 9) + " --out " + dir.file("twice") + common.substr(9));
  EXPECT_NE(again.output.find("8 finished earlier, 0 to run"), std::string::npos) << again.output;
}

TEST(Sweep, ResumesAfterAKillAndWritesTheTable) {
  TempDir dir;
  // One at a time: the pool dies between two runs.
  const std::string args =
      "sweep --material brisbane-tuff-eq2 --betas 0,70 --seeds 1,2 --particles 60 --jobs 1 --out " + dir.file("s") + " -- --strain-rate 20";
  const CommandResult killed = runDsem(args, "DSEM_TEST_KILL_POOL_AFTER=1");
  EXPECT_EQ(killed.status, -1) << killed.output;
  const CommandResult resumed = runDsem(args);
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("4 runs, 1 finished earlier, 3 to run"), std::string::npos) << resumed.output;
  const std::string csv = slurp(dir.file("s/sweep.csv"));
  int rows = 0;
  for (char c : csv) rows += c == '\n';
  EXPECT_EQ(rows, 5) << csv;  // header + 2 angles x 2 seeds
  EXPECT_EQ(csv.find("not finished"), std::string::npos) << csv;
  EXPECT_NE(resumed.output.find("beta 70: 2 run(s)"), std::string::npos) << resumed.output;
  const std::string byAngle = slurp(dir.file("s/sweep_by_angle.csv"));
  EXPECT_NE(byAngle.find("cmod_2000N_mean_m"), std::string::npos);
}

}  // namespace

namespace {

// A summary.json that is not UTF-8 (bytes 0xff in a string) keeps its fields,
// the bad bytes read as U+FFFD.
TEST(PointRuns, ASummaryThatIsNotUtf8KeepsWhatItHolds) {
  dsem::testing::TempDir dir;
  std::ofstream(dir.file("summary.json")) << "{\"stop_reason\": \"failure at \xff\xfe\", \"peak_load_N\": 4598.5}";
  const auto s = dsem::cli::readSummary(dir.file("summary.json"));
  EXPECT_EQ(dsem::cli::summaryNumber(s, "peak_load_N"), 4598.5);
  ASSERT_EQ(s.count("stop_reason"), 1u);
  EXPECT_EQ(s.at("stop_reason"), "failure at \xEF\xBF\xBD\xEF\xBF\xBD");
  // Well-formed multi-byte text is kept as it is.
  std::ofstream(dir.file("ok.json")) << "{\"note\": \"\xCE\xBC = 0.6, \xE2\x80\x94\"}";
  EXPECT_EQ(dsem::cli::readSummary(dir.file("ok.json")).at("note"), "\xCE\xBC = 0.6, \xE2\x80\x94");
}

}  // namespace
