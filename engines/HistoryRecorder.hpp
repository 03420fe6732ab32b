#pragma once
// The loading history of a platen test, kept in the scene (so a checkpoint
// carries it and a resumed run continues it exactly):
//  - a HistoryRow (below: step, time, closure, loads, CMOD, breaks by
//    mode, kinetic energy of the specimen) every `rowEvery` steps;
//  - read every step, so that nothing depends on the row spacing: the CMOD where
//    the load first reaches each of `markLoads` (interpolated between steps)
//    and the state at the peak load.
//
// It reads what the PlatenLoader and the CmodRecorder measured this step, so it
// comes after both and before the NewtonIntegrator (checked at prepare()): a
// row then describes one configuration, the one at the start of the step it is
// labelled with. Without a CmodRecorder (a plain Brazilian disc) the CMOD reads 0.
#include "scene/Engine.hpp"

#include <array>
#include <limits>
#include <vector>

namespace dsem {

// One row of history.csv (io/RunOutput.hpp writes it).
struct HistoryRow {
  long step = 0;
  double time_s = 0, platen_disp_m = 0, load_N = 0, load_top_N = 0, load_bottom_N = 0, cmod_m = 0;
  long broken_mode1 = 0, broken_mode2 = 0;
  double kinetic_J = 0;
  // The largest net force on any free body (N): zero at an exact equilibrium,
  // the static method's residual; in a dynamic run the inertial force m a.
  double unbalanced_force_N = 0;
};

class PlatenLoader;
class CmodRecorder;

class HistoryRecorder : public Engine {
 public:
  // Its scene-file fields in file order, the period aside (docs/adding-an-engine.md).
  template <class Fields>
  void fields(Fields& f) {
    f("row_every", rowEvery)("rows", rows_)("has_latest", hasLatest_)("latest", latest_);
    for (std::size_t k = 0; k < cmodAtMark_.size(); ++k)
      f.maybeNonFinite("cmod_at_mark" + std::to_string(k), cmodAtMark_[k]);
    f("previous_load", previousLoad_)("previous_cmod", previousCmod_)("peak_cmod", peakCmod_);
    f("peak_closure", peakClosure_)("peak_step", peakStep_)("mode1", mode1_)("mode2", mode2_);
    f("breaks_counted", breaksCounted_);
  }

  std::string name() const override { return "HistoryRecorder"; }
  void prepare(Scene& scene) override;

 protected:
  void checkOwnParameters(const Scene* scene) const override;  // its rules for checkParameters()

 public:
  void run(Scene& scene) override;

  // Steps between rows. 0: automatic, chosen by the run driver before the first
  // step (about 5,000 rows to its closure cap); kDefaultRowEvery if nobody does.
  long rowEvery = 0;
  static constexpr long kDefaultRowEvery = 100;
  // 2 kN is the paper's calibration load; the lower ones read the elastic part
  // of specimens that fail before it.
  static constexpr std::array<double, 4> markLoads = {500, 1000, 1500, 2000};

  const std::vector<HistoryRow>& rows() const { return rows_; }
  // The largest net force on a free body in scene.force (N), as a row records
  // it: read before the integrator, it is the out-of-balance force of the
  // configuration the row describes.
  static double unbalancedForce(const Scene& scene);
  // The row of the last step run, whether or not it was due: a run that stops
  // between rows appends it so that its history ends where the run ended. Its
  // kinetic energy is taken then, from the velocities after that step (half a
  // step later than in the other rows; computing it every step would cost an
  // O(bodies) loop in every step for one row).
  void appendLatestRow(const Scene& scene);

  // CMOD (m) where the load first reached markLoads[k]; NaN while it has not.
  double cmodAtMark(std::size_t k) const { return cmodAtMark_[k]; }
  double cmodAtPeak() const { return peakCmod_; }
  double closureAtPeak() const { return peakClosure_; }
  long stepAtPeak() const { return peakStep_; }
  bool hasCmodGauge() const { return cmod_ != nullptr; }

 private:
  // Found at prepare(), not stored: they are engines of the same scene.
  const PlatenLoader* loader_ = nullptr;
  const CmodRecorder* cmod_ = nullptr;

  std::vector<HistoryRow> rows_;
  HistoryRow latest_;
  bool hasLatest_ = false;
  static constexpr double kNotReached = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 4> cmodAtMark_ = {kNotReached, kNotReached, kNotReached, kNotReached};
  double previousLoad_ = 0, previousCmod_ = 0;
  double peakCmod_ = 0, peakClosure_ = 0;
  long peakStep_ = 0;
  // Breaks counted so far, by mode, and how many of scene.bonds.breaks that covers.
  long mode1_ = 0, mode2_ = 0;
  std::size_t breaksCounted_ = 0;
};

}  // namespace dsem
