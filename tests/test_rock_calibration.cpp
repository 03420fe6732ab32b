// dsem calibrate under the rock law: the targets, NLopt's search against a
// model whose answer is known, and the command's resumable runs.
#include "TestSupport.hpp"
#include "apps/Commands.hpp"
#include "apps/MaterialFiles.hpp"
#include "apps/RockFit.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace {

using dsem::cli::FitTarget;
using dsem::cli::parseFitTarget;
using dsem::testing::CommandResult;
using dsem::testing::runDsem;
using dsem::testing::slurp;
using dsem::testing::TempDir;

TEST(RockFit, ATargetMissesByItsRelativeDistanceFromTheRangeOrValue) {
  const FitTarget e = parseFitTarget("--target", "E=19..25GPa");
  EXPECT_EQ(e.kind, dsem::cli::FigureKind::YoungsModulus);
  EXPECT_EQ(e.low, 19e9);
  EXPECT_EQ(e.high, 25e9);
  EXPECT_EQ(e.residual(22e9), 0.0);
  EXPECT_DOUBLE_EQ(e.residual(27e9), 2.0 / 22);
  EXPECT_DOUBLE_EQ(e.residual(17e9), -2.0 / 22);
  EXPECT_TRUE(e.met(25e9));
  EXPECT_FALSE(e.met(25.1e9));
  const FitTarget c = parseFitTarget("--target", "cmod@70=-9um");
  EXPECT_EQ(c.kind, dsem::cli::FigureKind::CcnbdCmod);
  EXPECT_EQ(c.beta, 70);
  EXPECT_DOUBLE_EQ(c.residual(-8.1e-6), 0.1);
  EXPECT_EQ(c.residual(NAN), dsem::cli::kMissingFigureResidual);
  const FitTarget p = parseFitTarget("--target", "peak@0=5kN");
  EXPECT_EQ(p.low, 5000);
  // The misfit is the weighted sum of squares.
  FitTarget w = c;
  w.weight = 3;
  EXPECT_DOUBLE_EQ(dsem::cli::targetMisfit({c, w}, {-8.1e-6, -9.9e-6}), 0.01 + 3 * 0.01);
}

TEST(RockFit, BadTargetsAreRefusedWithTheirReason) {
  auto message = [](const std::string& text) {
    try {
      parseFitTarget("--target", text);
    } catch (const dsem::cli::UsageError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("G=1").find("unknown target 'G'"), std::string::npos) << message("G=1");
  EXPECT_NE(message("E").find("KEY=VALUE"), std::string::npos);
  EXPECT_NE(message("E=25GPa..19GPa").find("lower end above its upper"), std::string::npos);
  EXPECT_NE(message("peak@=5kN").find("needs a notch angle"), std::string::npos);
  EXPECT_NE(message("bts=8kN").find("--target"), std::string::npos);  // a force is not a pressure
  EXPECT_NE(message("cmod@0=-1um..1um").find("centred on zero"), std::string::npos);
}

TEST(RockFit, ReadsTargetsFromAFile) {
  TempDir dir;
  std::ofstream(dir.file("t.json"))
      << R"({"targets": [{"key": "E", "min": "19GPa", "max": 25e9, "weight": 2}, {"key": "cmod@70", "value": "-9um"}]})";
  const auto t = dsem::cli::readFitTargets(dir.file("t.json"));
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].low, 19e9);
  EXPECT_EQ(t[0].high, 25e9);
  EXPECT_EQ(t[0].weight, 2);
  EXPECT_EQ(t[1].low, -9e-6);
  std::ofstream(dir.file("bad.json")) << R"({"targets": [{"key": "E", "value": 1, "min": 0}]})";
  EXPECT_THROW(dsem::cli::readFitTargets(dir.file("bad.json")), dsem::cli::UsageError);
}

// The plane-stress lattice of docs/design.md (E and nu from Bn and Bt/Bn) and
// a strength proportional to sigma_t: NLopt, from 30-40 % off, finds the
// parameters whose figures the targets were made from.
TEST(RockFit, NLoptRecoversTheParametersOfAModelWithAKnownAnswer) {
  auto figures = [](const std::vector<double>& p) {
    const double a = p[1] / p[0];
    return std::vector<double>{0.92 * 4 * a * p[0] / (1 + 3 * a), (1 - a) / (1 + 3 * a), 0.93 * p[2]};
  };
  const std::vector<double> truth{30e9, 12e9, 10e6};
  const auto aim = figures(truth);
  const std::vector<FitTarget> targets{parseFitTarget("t", "E=" + std::to_string(aim[0])),
                                       parseFitTarget("t", "nu=" + std::to_string(aim[1])),
                                       parseFitTarget("t", "bts=" + std::to_string(aim[2]))};
  const std::vector<dsem::cli::FitParameter> parameters{
      {"bn", 40e9, 20e9, 80e9}, {"bt", 8e9, 4e9, 16e9}, {"tensile-strength", 7e6, 3.5e6, 14e6}};
  for (const std::string algorithm : {"bobyqa", "neldermead"}) {
    dsem::cli::FitOptions o;
    o.algorithm = algorithm;
    o.maxEvaluations = 400;
    o.relativeTolerance = 1e-6;
    int calls = 0;
    const auto r = dsem::cli::minimiseMisfit(
        parameters,
        [&](const std::vector<double>& p) {
          ++calls;
          return dsem::cli::targetMisfit(targets, figures(p));
        },
        o);
    EXPECT_EQ(r.evaluations, calls);
    for (std::size_t i = 0; i < truth.size(); ++i) EXPECT_NEAR(r.best[i] / truth[i], 1, 1e-4) << algorithm << " " << i;
    EXPECT_LT(r.misfit, 1e-10) << algorithm;
  }
}

TEST(RockFit, AnObjectiveThatThrowsStopsTheSearchAndTheErrorComesThrough) {
  int calls = 0;
  EXPECT_THROW(dsem::cli::minimiseMisfit({{"bn", 1, 0.5, 2}},
                                         [&](const std::vector<double>&) -> double {
                                           if (++calls == 3) throw std::runtime_error("interrupted");
                                           return calls;
                                         },
                                         {}),
               std::runtime_error);
  EXPECT_EQ(calls, 3);
}

// Two free parameters, two figures of two runs per evaluation at 200 cells:
// the search moves them toward the targets, and the same command again replays
// the search over the finished runs to the same table and fit.
TEST(Calibrate, RockLawFitWritesItsFitAndARerunReplaysIt) {
  TempDir dir;
  const std::string args = "calibrate --material brisbane-tuff --particles 200 --ccnbd-particles 200 --free tensile-strength,bn "
                           "--target bts=7MPa --target cmod@0=3.5um --max-evaluations 5 --jobs 2 --out " +
                           dir.file("fit") + " -- --threads 1";
  const CommandResult once = runDsem(args);
  ASSERT_EQ(once.status, 0) << once.output;
  EXPECT_NE(once.output.find("calibrate: evaluation 5:"), std::string::npos) << once.output;
  const auto fit = nlohmann::json::parse(slurp(dir.file("fit/fit.json")));
  ASSERT_EQ(fit["targets"].size(), 2u);
  EXPECT_LT(fit["misfit"].get<double>(), fit["misfit_start"].get<double>()) << fit.dump(1);
  for (const auto& t : fit["targets"]) {
    ASSERT_TRUE(t["figure"].is_number()) << t.dump();
    const double aim = t["low"].get<double>(), figure = t["figure"].get<double>();
    EXPECT_DOUBLE_EQ(t["residual"].get<double>(), (figure - aim) / std::abs(aim));
  }
  EXPECT_EQ(fit["parameters"][0]["key"], "tensile-strength");
  // The fitted material loads, with the fitted values in it.
  const auto m = dsem::cli::loadMaterial(dir.file("fit/calibrated.material"));
  bool found = false;
  for (const auto& [key, value] : m.values)
    if (key == "tensile-strength")
      found = std::abs(std::stod(value) / fit["parameters"][0]["fitted"].get<double>() - 1) < 1e-9;
  EXPECT_TRUE(found) << slurp(dir.file("fit/calibrated.material"));
  const std::string table = slurp(dir.file("fit/rock_fit.csv"));
  const CommandResult again = runDsem(args);
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(slurp(dir.file("fit/rock_fit.csv")), table);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir.file("fit/fit.json"))), fit);
  // Every run of the second search was found finished, but for those that
  // failed (which the pool tries again, and which fail again the same way).
  int failed = 0;
  for (auto at = once.output.find("failed (exit"); at != std::string::npos; at = once.output.find("failed (exit", at + 1))
    ++failed;
  const std::string counts = "calibrate: " + std::to_string(failed) + " run(s) made, " + std::to_string(10 - failed) +
                             " found finished earlier";
  EXPECT_NE(again.output.find(counts), std::string::npos) << counts << "\n" << again.output;
}

TEST(Calibrate, RockLawRefusesAnUnknownFreeParameter) {
  const CommandResult r = runDsem("calibrate --material brisbane-tuff --free eps-th");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--free: 'eps-th' is not a parameter the fit can move"), std::string::npos) << r.output;
}

}  // namespace
