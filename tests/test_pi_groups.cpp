// Dimensional analysis of the CCNBD model (the paper's Eq. 3):
//
//   CMOD / R = Phi(Bt / Bn, Kn / (Bn R))   at fixed Bn F / Kn^2
//
// with eps_th, e, mu, the shape ratios, the mesh and the loading rate in wave
// transits also fixed. Scaling every length by k, Kn and Kt by k (N/m goes as a
// length when Bn, a pressure, is kept) and the strain rate by 1/k (the platen
// speed kept) keeps every group: the run must be the same run, step for step,
// with loads k^2 and CMODs k times larger and a time step k times longer.
// Changing one group alone (Kn / (Bn R) here) must show.
//
// What the runs showed (the figures are printed):
//  - k = 4, a power of two, scales every floating-point operation exactly: the
//    run is bit-identical, breaks included, so no dimensional constant acts in
//    the loop (the loader's minimum peak, 10 N, is scaled with the loads here;
//    it only gates the failure test and does not bind in these runs).
//  - k = 3 rounds the inputs differently, and the model is not smooth at zero
//    overlap, where the platens and every bonded face start (the dashpot and
//    the damping share switch on when a pair touches). The k = 3 copy then
//    differs by what a relative change of 1e-15 in all the inputs (k = 1 + 2^-50)
//    gives too: ~1e-4 of the peak load. With the platens at exactly zero
//    overlap, rounding even decides whether the first step already touches
//    (the k = 3 copy touched one step earlier: 39 % of the peak load apart at
//    step 1), so these runs start the platens a small gap away (kPlatenGap).
#include "TestThreads.hpp"
#include "engines/CmodRecorder.hpp"
#include "engines/PlatenLoader.hpp"
#include "scene/Scene.hpp"
#include "specimens/CcnbdScene.hpp"
#include "specimens/DiscMesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace dsem;

// ------------------------------------------------------------------ the mesh

TEST(DiscMesh, ScaledDiscGetsTheScaledMesh) {
  DiscGeometry small;  // D = 75 mm, the reference diameter
  DiscGeometry large = small;
  large.diameter *= 3;
  large.thickness *= 3;
  large.notchWidth *= 3;
  large.notchHalfLength *= 3;
  DiscMeshOptions o;
  o.targetCells = 1200;
  const TriangleMesh a = meshDisc(small, o), b = meshDisc(large, o);
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  ASSERT_EQ(a.points.size(), b.points.size());
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.neighbourPairs, b.neighbourPairs);
  EXPECT_EQ(a.rimSegments, b.rimSegments);
  double worst = 0;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    worst = std::max(worst, (b.points[i] - 3 * a.points[i]).norm() / (0.5 * large.diameter));
  std::printf(
      "[ figures ] 1,200-cell target: %zu cells at D = 75 mm and %zu at D = 225 mm; worst |p(225) - 3 p(75)| / R "
      "= %.3g\n",
      a.triangles.size(), b.triangles.size(), worst);
  EXPECT_LE(worst, 1e-12);
  EXPECT_NEAR(b.spacing, 3 * a.spacing, 1e-12 * b.spacing);
}

// ------------------------------------------------------------- the whole test

// A small notched disc loaded fast, with a low threshold so that bonds break,
// the load peaks and the specimen fails within 3,000 steps.
CcnbdSceneOptions smallDisc() {
  CcnbdSceneOptions o;
  o.specimen.mesh.targetCells = 150;
  o.strainRate = 20;
  o.strainThreshold = 0.004;
  return o;
}

// Every length x k, Kn and Kt x k, strain rate / k; moduli, eps_th, density,
// restitution and friction kept.
CcnbdSceneOptions scaledBy(CcnbdSceneOptions o, double k) {
  DiscGeometry& g = o.specimen.geometry;
  g.diameter *= k;
  g.thickness *= k;
  g.notchWidth *= k;
  g.notchHalfLength *= k;
  o.specimen.sweepRadius *= k;
  o.specimen.material.normalStiffness *= k;
  o.specimen.material.tangentialStiffness *= k;
  o.strainRate /= k;
  return o;
}

// Each platen starts this many sweep radii r away from its zero-overlap place
// (a length, so it scales with the copy): about 40 steps of travel at 20 /s,
// and the first touch no longer falls on a rounding tie.
constexpr double kPlatenGap = 0.01;

struct Trace {
  double dt = 0, R = 0;
  std::vector<double> load, cmod;  // N, m, after each step
  std::vector<long> breaks;        // broken bonds so far, after each step
  long finishStep = -1, firstLoaded = -1, firstBreak = -1;
  double gapInSteps = 0;  // the platen gap over one step's travel of a platen
};

Trace run(const CcnbdSceneOptions& o, long steps, double loadScale = 1) {
  Scene scene;
  const CcnbdScene t = buildCcnbdScene(scene, o);
  // The only force constant in the loop, a floor under the peak before the
  // failure test applies: scaled with the loads.
  t.loader->minimumPeak *= loadScale;
  const double gap = kPlatenGap * o.specimen.sweepRadius;
  scene.bodies[t.topPlaten].position.y() += gap;
  scene.bodies[t.bottomPlaten].position.y() -= gap;
  scene.prepare();
  Trace tr;
  tr.dt = scene.clock.dt;
  tr.R = 0.5 * o.specimen.geometry.diameter;
  tr.gapInSteps = gap / (0.5 * t.loader->closingSpeed() * tr.dt);
  for (long s = 0; s < steps; ++s) {
    scene.step();
    tr.load.push_back(t.loader->load());
    tr.cmod.push_back(t.cmod->cmod());
    tr.breaks.push_back(static_cast<long>(scene.bonds.breaks.size()));
    if (tr.firstLoaded < 0 && tr.load.back() > 0) tr.firstLoaded = s;
    if (tr.firstBreak < 0 && tr.breaks.back() > 0) tr.firstBreak = s;
  }
  tr.finishStep = t.loader->finishStep();
  return tr;
}

double peakAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// Largest differences of `b`, scaled back by k, from `a` at the same steps, as
// fractions of a's peak load and peak CMOD: before the first break, up to a's
// peak load, and over the whole run; the most the break counts differ; and the
// relative difference of the peak loads.
struct Difference {
  double loadBefore = 0, cmodBefore = 0, loadToPeak = 0, cmodToPeak = 0, load = 0, cmod = 0, peak = 0;
  long breaks = 0, peakStep = 0;
};
Difference compare(const Trace& a, const Trace& b, double k) {
  Difference d;
  const double L = peakAbs(a.load), C = peakAbs(a.cmod);
  d.peak = peakAbs(b.load) / (k * k) / L - 1;
  d.peakStep = static_cast<long>(std::max_element(a.load.begin(), a.load.end()) - a.load.begin());
  const long before = std::min(a.firstBreak, b.firstBreak);
  for (std::size_t s = 0; s < a.load.size(); ++s) {
    d.load = std::max(d.load, std::abs(b.load[s] / (k * k) - a.load[s]) / L);
    d.cmod = std::max(d.cmod, std::abs(b.cmod[s] / k - a.cmod[s]) / C);
    if (static_cast<long>(s) < before) d.loadBefore = d.load, d.cmodBefore = d.cmod;
    if (static_cast<long>(s) <= d.peakStep) d.loadToPeak = d.load, d.cmodToPeak = d.cmod;
    d.breaks = std::max(d.breaks, std::abs(b.breaks[s] - a.breaks[s]));
  }
  return d;
}

constexpr long kSteps = 3000;

TEST(PiGroups, ScalingAllDimensionalInputsKeepsCmodOverRCurve) {
  dsem::testing::ScopedThreads one(1);
  const Trace a = run(smallDisc(), kSteps);
  const Trace b = run(scaledBy(smallDisc(), 3), kSteps, 9);
  // Control: the same scaling by 1 + 2^-50, a change at the rounding level.
  const double tiny = 1 + 0x1.0p-50;
  const Trace c = run(scaledBy(smallDisc(), tiny), kSteps, tiny * tiny);
  const Difference d = compare(a, b, 3), dc = compare(a, c, tiny);
  std::printf(
      "[ figures ] %ld steps, dt %.6g s and %.6g s (ratio / 3 - 1 = %.2g); first load at step %ld and %ld (gap "
      "%.2f steps of travel); first break at step %ld and %ld; %ld and %ld bonds broken; failure at step %ld and "
      "%ld; peak load %.6g N, peak CMOD %.4g m\n",
      kSteps, a.dt, b.dt, b.dt / (3 * a.dt) - 1, a.firstLoaded, b.firstLoaded, a.gapInSteps, a.firstBreak, b.firstBreak,
      a.breaks.back(), b.breaks.back(), a.finishStep, b.finishStep, peakAbs(a.load), peakAbs(a.cmod));
  auto show = [](const char* what, const Difference& x) {
    std::printf(
        "[ figures ] %s: worst difference at the same step, as a fraction of the peak, of load / k^2 and CMOD "
        "/ k: before the first break %.2g and %.2g; up to the peak load (step %ld) %.2g and %.2g; whole run %.2g "
        "and %.2g; peak loads %.2g apart; break counts at most %ld apart\n",
        what, x.loadBefore, x.cmodBefore, x.peakStep, x.loadToPeak, x.cmodToPeak, x.load, x.cmod, x.peak, x.breaks);
  };
  show("x3 copy", d);
  show("control, all inputs x (1 + 2^-50)", dc);
  RecordProperty("x3_load_difference", std::to_string(d.load));
  RecordProperty("x3_cmod_difference", std::to_string(d.cmod));

  ASSERT_GT(a.firstBreak, a.firstLoaded + 100);  // well into the elastic range first
  EXPECT_GT(a.breaks.back(), 50);                // then past many breaks
  EXPECT_GT(a.finishStep, 0);                    // and failure
  EXPECT_NEAR(b.dt / a.dt, 3, 3 * 1e-11);
  EXPECT_EQ(b.firstLoaded, a.firstLoaded);
  EXPECT_EQ(b.firstBreak, a.firstBreak);
  EXPECT_LE(std::abs(b.breaks.back() - a.breaks.back()), 2);
  EXPECT_LE(std::abs(b.finishStep - a.finishStep), 1);
  EXPECT_LE(d.breaks, 3);
  EXPECT_LT(std::abs(d.peak), 5e-4);
  // Measured (here, and over platen gaps of 0.005 to 0.07 r): load and CMOD
  // at most 2e-4 and 9e-7 apart before the first break, 7e-4 and 2e-4 up to
  // the peak; over the whole run the CMOD 4e-3, while the load, which jumps
  // at bursts of breaks, can be half the peak apart at a step where one
  // copy's burst comes a step later (so it is not compared there). The
  // control's differences are of the same size. Break counts equal at the
  // end, at most 1 apart on the way, failure at the same step or one apart.
  EXPECT_LT(d.loadBefore, 1e-3);
  EXPECT_LT(d.cmodBefore, 1e-5);
  EXPECT_LT(d.loadToPeak, 5e-3);
  EXPECT_LT(d.cmodToPeak, 5e-3);
  EXPECT_LT(d.cmod, 2e-2);
}

// A power of two scales every rounding with it: bit for bit the same run.
TEST(PiGroups, ScalingByFourIsBitExact) {
  dsem::testing::ScopedThreads one(1);
  const Trace a = run(smallDisc(), kSteps);
  const Trace b = run(scaledBy(smallDisc(), 4), kSteps, 16);
  std::vector<double> scaledLoad, scaledCmod;
  for (double v : b.load) scaledLoad.push_back(v / 16);
  for (double v : b.cmod) scaledCmod.push_back(v / 4);
  EXPECT_EQ(b.dt, 4 * a.dt);
  EXPECT_EQ(std::memcmp(scaledLoad.data(), a.load.data(), a.load.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(scaledCmod.data(), a.cmod.data(), a.cmod.size() * sizeof(double)), 0);
  EXPECT_EQ(b.breaks, a.breaks);
  EXPECT_GT(a.breaks.back(), 50);
}

// CMOD per load before damage, made dimensionless: c = (dCMOD / dF) Bn R, the
// least-squares slope of CMOD on load over the second half of the first 4,000
// steps of a slower run (4 /s and the paper's eps_th, as the other small-disc
// tests: the first break comes after ~4,500 steps). A function of the groups.
double compliance(const CcnbdSceneOptions& o) {
  constexpr long steps = 4000;
  const Trace t = run(o, steps);
  EXPECT_EQ(t.firstBreak, -1) << "damage before the end of the window";
  double n = 0, sf = 0, sc = 0, sff = 0, sfc = 0;
  for (long s = steps / 2; s < steps; ++s) {
    const double f = t.load[s], c = t.cmod[s];
    n += 1, sf += f, sc += c, sff += f * f, sfc += f * c;
  }
  const double slope = (n * sfc - sf * sc) / (n * sff - sf * sf);
  return slope * o.bondNormalModulus * t.R;
}

TEST(PiGroups, ChangingOneGroupMovesTheCmod) {
  dsem::testing::ScopedThreads one(1);
  CcnbdSceneOptions base = smallDisc();
  base.strainRate = 4;
  base.strainThreshold = 0.015;
  CcnbdSceneOptions stiffer = base;  // Kn / (Bn R) x 2, nothing else
  stiffer.specimen.material.normalStiffness *= 2;
  stiffer.specimen.material.tangentialStiffness *= 2;
  const double c0 = compliance(base), c2 = compliance(stiffer), c3 = compliance(scaledBy(base, 3));
  std::printf(
      "[ figures ] dimensionless CMOD compliance (dCMOD/dF) Bn R before damage: %.6g; Kn/(Bn R) x 2: %.6g (%+.1f "
      "%%); every length x3 (groups kept): %.6g (%+.2g %%)\n",
      c0, c2, 100 * (c2 / c0 - 1), c3, 100 * (c3 / c0 - 1));
  // Measured: -49.6 % and -1e-4 % (up to 4e-3 % with other platen gaps).
  EXPECT_LT(c2, 0.9 * c0);
  EXPECT_NEAR(c3, c0, 1e-3 * c0);
}

}  // namespace
