#include "engines/HistoryRecorder.hpp"

#include "engines/CmodRecorder.hpp"
#include "engines/Integrator.hpp"
#include "engines/PlatenLoader.hpp"
#include "scene/ParameterRules.hpp"
#include "scene/Scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dsem {

double HistoryRecorder::unbalancedForce(const Scene& scene) {
  double worst = 0;
  for (std::size_t i = 0; i < scene.bodies.size() && i < scene.force.size(); ++i)
    if (!scene.bodies[i].isFixed(kDofAll)) worst = std::max(worst, scene.force[i].norm());
  return worst;
}

void HistoryRecorder::checkOwnParameters(const Scene* scene) const {
  const ParameterRules rules(*this);
  if (rowEvery != 0) rules.atLeast("row_every", rowEvery, 1, "0: automatic", "rowEvery");
  if (period != 1) rules.fail("period", "period = " + std::to_string(period) + " must be 1 (it reads every step)");
  if (!scene || !restored) return;
  if (breaksCounted_ > scene->bonds.breaks.size())
    rules.fail("breaks_counted", "it has counted more breaks than the scene has");
  long previous = -1;
  for (const HistoryRow& row : rows_) {
    if (row.step <= previous) rules.fail("rows", "its rows are not in increasing step order");
    previous = row.step;
    for (double v : {row.time_s, row.platen_disp_m, row.load_N, row.load_top_N, row.load_bottom_N, row.cmod_m,
                     row.kinetic_J, row.unbalanced_force_N})
      rules.finite("rows", v, "a history value");
  }
}

void HistoryRecorder::prepare(Scene& scene) {
  checkParameters(&scene);
  int self = -1, loaderAt = -1, cmodAt = -1, integratorAt = -1;
  loader_ = nullptr;
  cmod_ = nullptr;
  for (int k = 0; k < static_cast<int>(scene.engines.size()); ++k) {
    Engine* e = scene.engines[k].get();
    if (e == this) self = k;
    if (auto* p = dynamic_cast<PlatenLoader*>(e); p && !loader_) loader_ = p, loaderAt = k;
    if (auto* c = dynamic_cast<CmodRecorder*>(e); c && !cmod_) cmod_ = c, cmodAt = k;
    if (dynamic_cast<Integrator*>(e) && integratorAt < 0) integratorAt = k;
  }
  if (!loader_) throw std::invalid_argument("HistoryRecorder records a platen test: the scene has no PlatenLoader");
  if (self >= 0) {
    if (loaderAt > self || (cmod_ && cmodAt > self))
      throw std::invalid_argument(
          "HistoryRecorder reads this step's load and CMOD: put the PlatenLoader and the "
          "CmodRecorder before it");
    if (integratorAt >= 0 && integratorAt < self)
      throw std::invalid_argument(
          "HistoryRecorder must run before the NewtonIntegrator (or QuasiStaticSolver), or a row would mix two "
          "configurations");
  }
}

void HistoryRecorder::run(Scene& scene) {
  const auto& breaks = scene.bonds.breaks;
  for (; breaksCounted_ < breaks.size(); ++breaksCounted_)
    (breaks[breaksCounted_].mode == BreakMode::ModeI ? mode1_ : mode2_)++;
  const double load = loader_->load();
  const double cmod = cmod_ ? cmod_->cmod() : 0.0;
  // Every step, so that the marks do not depend on the row spacing.
  for (std::size_t k = 0; k < markLoads.size(); ++k)
    if (std::isnan(cmodAtMark_[k]) && load >= markLoads[k] && previousLoad_ < markLoads[k])
      cmodAtMark_[k] = previousCmod_ + (markLoads[k] - previousLoad_) / (load - previousLoad_) * (cmod - previousCmod_);
  // The peak's step: where the load the peak is read from (filtered or not) was at it.
  if (loader_->watchedLoad() >= loader_->peakLoad() && load > 0) {
    peakCmod_ = cmod;
    peakClosure_ = loader_->platenDisplacement();
    peakStep_ = scene.clock.step;
  }
  previousLoad_ = load;
  previousCmod_ = cmod;

  HistoryRow& row = latest_;
  row.step = scene.clock.step;
  row.time_s = scene.clock.time;
  row.platen_disp_m = loader_->platenDisplacement();
  row.load_N = load;
  row.load_top_N = loader_->loadTop();
  row.load_bottom_N = loader_->loadBottom();
  row.cmod_m = cmod;
  row.broken_mode1 = mode1_;
  row.broken_mode2 = mode2_;
  hasLatest_ = true;
  if (scene.clock.step % (rowEvery > 0 ? rowEvery : kDefaultRowEvery) == 0) {
    // The specimen's (the platens move as prescribed); O(bodies), so only for
    // the rows that are kept.
    row.kinetic_J = scene.kineticEnergyOfFreeBodies();
    row.unbalanced_force_N = unbalancedForce(scene);
    rows_.push_back(row);
  }
}

void HistoryRecorder::appendLatestRow(const Scene& scene) {
  if (!hasLatest_ || (!rows_.empty() && rows_.back().step == latest_.step)) return;
  latest_.kinetic_J = scene.kineticEnergyOfFreeBodies();
  latest_.unbalanced_force_N = unbalancedForce(scene);
  rows_.push_back(latest_);
}

}  // namespace dsem
