// dsem ucs, the uniaxial compression test: a small rock-law prism run to
// failure, whose modulus and Poisson's ratio are checked against what the
// run's own history gives directly and against the bonded lattice's closed
// form (specimens/UcsScene.hpp); the strain gauges (engines/StrainGaugeRecorder)
// against rigid motions and a known stretch; and bad input refused in one line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "TestSupport.hpp"
#include "engines/StrainGaugeRecorder.hpp"
#include "io/RunOutput.hpp"
#include "scene/Scene.hpp"
#include "scene/ShapeBuilder.hpp"
#include "specimens/UcsScene.hpp"

namespace {

using dsem::testing::runDsem;
using dsem::testing::slurp;
using dsem::testing::TempDir;

// history.csv as columns by name.
std::map<std::string, std::vector<double>> readHistory(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t k = 0; k < names.size() && std::getline(row, cell, ','); ++k)
      columns[names[k]].push_back(std::stod(cell));
  }
  return columns;
}

// Bn = 50 GPa, Bt = 10 GPa (a = 0.2): E = 25 GPa, nu = 0.5 on the regular lattice.
const char* kRockArgs =
    "ucs --bond-law rock --bn 50GPa --bt 10GPa --tensile-strength 10MPa --cohesion 40MPa --friction-angle 35 "
    "--fracture-energy-i 40 --fracture-energy-ii 400 --kn 1e9 --kt 1e9 --particles 150 --strain-rate 2 "
    "--no-vtk --no-pictures --quiet --threads 2";

class UcsRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    result_ = new dsem::testing::CommandResult(runDsem(std::string(kRockArgs) + " --out " + dir_->file("run")));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete dir_;
  }
  static nlohmann::json summary() { return nlohmann::json::parse(slurp(dir_->file("run/summary.json"))); }
  static TempDir* dir_;
  static dsem::testing::CommandResult* result_;
};
TempDir* UcsRun::dir_ = nullptr;
dsem::testing::CommandResult* UcsRun::result_ = nullptr;

TEST_F(UcsRun, FailsAndReportsStrengthModulusPoissonRatioAndTheStrainColumns) {
  ASSERT_EQ(result_->status, 0) << result_->output;
  const auto s = summary();
  EXPECT_EQ(s["finished"], true);
  EXPECT_NE(s["stop_reason"].get<std::string>().find("failure"), std::string::npos);
  for (const char* key : {"ucs_Pa", "youngs_modulus_Pa", "poisson_ratio"}) {
    ASSERT_TRUE(s[key].is_number()) << key << " in " << s.dump(1);
    EXPECT_TRUE(std::isfinite(s[key].get<double>())) << key;
  }
  EXPECT_GT(s["ucs_Pa"].get<double>(), 1e6);
  EXPECT_EQ(s["builder"], "dsem ucs");
  // The rock law's breaks by mechanism add up to the paper's modes.
  const long byMechanism = s["broken_tension"].get<long>() + s["broken_shear"].get<long>() + s["broken_mixed"].get<long>();
  EXPECT_EQ(byMechanism, s["broken_mode1"].get<long>() + s["broken_mode2"].get<long>());
  EXPECT_GT(byMechanism, 0);
  EXPECT_EQ(s["breaks_near_platens"].get<long>() + s["breaks_in_middle"].get<long>(), byMechanism);
  // The strains come after the standard columns, which stay as dsem ccnbd writes them.
  std::ifstream in(dir_->file("run/history.csv"));
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, std::string(dsem::kHistoryHeader) + ",axial_strain,lateral_strain");
}

// The tangent at half the peak is the secant of the rows on either side of it,
// read from history.csv without the fit: the elastic branch is straight.
TEST_F(UcsRun, ModulusAndPoissonRatioAgreeWithTheHistorySecant) {
  ASSERT_EQ(result_->status, 0) << result_->output;
  const auto s = summary();
  auto h = readHistory(dir_->file("run/history.csv"));
  const std::vector<double>&load = h["load_N"], &axial = h["axial_strain"], &lateral = h["lateral_strain"];
  ASSERT_FALSE(load.empty());
  std::size_t peak = 0;
  for (std::size_t k = 0; k < load.size(); ++k) peak = load[k] > load[peak] ? k : peak;
  std::size_t lo = 0, hi = 0;  // the first rows past 30 % and 70 % of the peak
  while (lo < peak && load[lo] < 0.3 * load[peak]) ++lo;
  while (hi < peak && load[hi] < 0.7 * load[peak]) ++hi;
  ASSERT_LT(lo, hi);
  const double area = s["width_m"].get<double>() * s["thickness_m"].get<double>();
  const double secantE = (load[hi] - load[lo]) / area / (axial[hi] - axial[lo]);
  const double secantNu = -(lateral[hi] - lateral[lo]) / (axial[hi] - axial[lo]);
  EXPECT_NEAR(s["youngs_modulus_Pa"].get<double>(), secantE, 0.05 * secantE);
  EXPECT_NEAR(s["poisson_ratio"].get<double>(), secantNu, 0.05 * std::abs(secantNu));
  EXPECT_NEAR(s["ucs_Pa"].get<double>(), s["peak_load_N"].get<double>() / area, 1e-9 * s["ucs_Pa"].get<double>());
}

// The regular lattice's closed form, loosely: the mesh is irregular and its
// faces are eroded by the sweep radius.
TEST_F(UcsRun, ModulusAndPoissonRatioAreNearTheLatticeClosedForm) {
  ASSERT_EQ(result_->status, 0) << result_->output;
  const auto s = summary();
  const double E = dsem::latticeYoungsModulus(50e9, 10e9), nu = dsem::latticePoissonRatio(50e9, 10e9);
  EXPECT_NEAR(E, 25e9, 1);
  EXPECT_NEAR(nu, 0.5, 1e-12);
  EXPECT_NEAR(s["youngs_modulus_Pa"].get<double>(), E, 0.15 * E);
  EXPECT_NEAR(s["poisson_ratio"].get<double>(), nu, 0.15 * nu);
}

TEST(UcsCommand, TooFewParticlesIsOneClearError) {
  TempDir dir;
  const auto r = runDsem("ucs --particles 3 --out " + dir.file("run"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;  // one line
  EXPECT_NE(r.output.find("--particles"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("run")));
}

TEST(UcsCommand, RefusesASlendernessOutsideTheIsrmRange) {
  const auto r = runDsem("ucs --width 30mm --height 40mm --out /nonexistent/never");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--height"), std::string::npos) << r.output;
}

// Two cubes carry the gauges: rigid motions read no strain; moving the upper
// and the right point by known amounts reads those over the lengths.
TEST(StrainGaugeRecorder, ReadsRelativeDisplacementOverTheInitialLengthCompressionPositive) {
  dsem::Scene scene;
  const int cube = scene.addShape(dsem::boxShape(dsem::Vec3(1e-3, 1e-3, 1e-3), 1e-4));
  const int material = scene.addMaterial(dsem::Material{});
  scene.addBody(cube, material, dsem::Vec3(0, 0, 0));
  scene.addBody(cube, material, dsem::Vec3(4e-3, 10e-3, 0));
  dsem::StrainGaugeRecorder gauges;
  gauges.setAxialPoints(scene, 0, dsem::Vec3(0, 0, 0), 1, dsem::Vec3(4e-3, 10e-3, 0));
  gauges.setLateralPoints(scene, 0, dsem::Vec3(-1e-3, 0, 0), 1, dsem::Vec3(5e-3, 10e-3, 0));
  EXPECT_NEAR(gauges.axialGauge().length0, 10e-3, 1e-15);
  EXPECT_NEAR(gauges.lateralGauge().length0, 6e-3, 1e-15);
  // A rigid translation of both bodies.
  for (auto& b : scene.bodies) b.position += dsem::Vec3(1e-3, -2e-3, 0);
  gauges.run(scene);
  EXPECT_NEAR(gauges.axialStrain(), 0, 1e-12);
  EXPECT_NEAR(gauges.lateralStrain(), 0, 1e-12);
  // Body 1 moves down by 10 um and right by 3 um: 1e-3 shortening, 5e-4 widening.
  scene.bodies[1].position += dsem::Vec3(3e-6, -10e-6, 0);
  gauges.run(scene);
  EXPECT_NEAR(gauges.axialStrain(), 1e-3, 1e-12);
  EXPECT_NEAR(gauges.lateralStrain(), -5e-4, 1e-12);
  double axial = 0, lateral = 0;
  EXPECT_TRUE(gauges.strainsAt(scene.clock.step, axial, lateral));  // the last step run
  EXPECT_FALSE(gauges.strainsAt(scene.clock.step + 7, axial, lateral));
  EXPECT_THROW(gauges.setAxialPoints(scene, 0, dsem::Vec3(0, 1, 0), 1, dsem::Vec3(0, 0, 0)), std::invalid_argument);
  EXPECT_THROW(gauges.setLateralPoints(scene, 0, dsem::Vec3(0, 0, 0), 0, dsem::Vec3(1, 0, 0)), std::invalid_argument);
}

}  // namespace
