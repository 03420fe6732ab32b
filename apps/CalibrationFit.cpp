#include "apps/CalibrationFit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dsem::cli {

namespace {

// The cell and fraction of x in the ascending log grid g, clamped.
void locate(const std::vector<double>& g, double x, std::size_t& i, double& f) {
  const double lx = std::log(std::clamp(x, g.front(), g.back()));
  i = 0;
  while (i + 2 < g.size() && lx > std::log(g[i + 1])) ++i;
  const double a = std::log(g[i]), b = std::log(g[i + 1]);
  f = std::clamp((lx - a) / (b - a), 0.0, 1.0);
}

}  // namespace

double CmodMap::at(double knRatio, double btRatio) const {
  std::size_t i, j;
  double fi, fj;
  locate(knRatios, knRatio, i, fi);
  locate(btRatios, btRatio, j, fj);
  const double c00 = cmod[i][j], c10 = cmod[i + 1][j], c01 = cmod[i][j + 1], c11 = cmod[i + 1][j + 1];
  // A corner of zero weight does not count, so a point on the line between a
  // valid cell and an empty one (NaN corners) still has a value.
  auto blend = [&](double a, double b, double c, double d) {
    const double w[4] = {(1 - fi) * (1 - fj), fi * (1 - fj), (1 - fi) * fj, fi * fj};
    const double v[4] = {a, b, c, d};
    double sum = 0;
    for (int k = 0; k < 4; ++k)
      if (w[k] > 0) sum += w[k] * v[k];
    return sum;
  };
  // The CMOD goes nearly as a power of the stiffnesses (paper Fig. 13 is
  // straight on log axes), so a cell whose corners share a sign is blended in
  // log |CMOD|: exact for a power law, where the linear blend is off by ~10 %
  // in the middle of a cell a factor 2 wide.
  const double w[4] = {(1 - fi) * (1 - fj), fi * (1 - fj), (1 - fi) * fj, fi * fj};
  const double c[4] = {c00, c10, c01, c11};
  bool positive = true, negative = true;
  for (int k = 0; k < 4; ++k) {
    if (w[k] <= 0) continue;
    if (!std::isfinite(c[k])) return NAN;
    positive = positive && c[k] > 0;
    negative = negative && c[k] < 0;
  }
  if (positive || negative) {
    const double sign = positive ? 1.0 : -1.0;
    auto lg = [&](double x) { return std::isfinite(x) && sign * x > 0 ? std::log(sign * x) : NAN; };
    return sign * std::exp(blend(lg(c00), lg(c10), lg(c01), lg(c11)));
  }
  return blend(c00, c10, c01, c11);
}

CalibrationFit fitCalibration(const std::vector<CmodMap>& maps, const std::vector<CalibrationTarget>& targets) {
  if (maps.size() != targets.size() || maps.empty())
    throw std::invalid_argument("calibration fit: one map per target is needed");
  for (const auto& m : maps)
    if (m.knRatios.size() < 2 || m.btRatios.size() < 2 || m.cmod.size() != m.knRatios.size())
      throw std::invalid_argument("calibration fit: a map needs at least 2 values of each ratio");
  for (const auto& t : targets)
    if (!(std::abs(t.cmod) > 0))
      throw std::invalid_argument("calibration fit: a target CMOD of zero has no relative error");
  auto misfit = [&](double lk, double lb) {
    double f = 0;
    for (std::size_t k = 0; k < maps.size(); ++k) {
      const double c = maps[k].at(std::exp(lk), std::exp(lb));
      if (!std::isfinite(c)) return std::numeric_limits<double>::infinity();
      const double e = (c - targets[k].cmod) / targets[k].cmod;
      f += e * e;
    }
    return f;
  };
  // The box is the intersection of the maps' boxes.
  double k0 = -INFINITY, k1 = INFINITY, b0 = -INFINITY, b1 = INFINITY;
  for (const auto& m : maps) {
    k0 = std::max(k0, std::log(m.knRatios.front()));
    k1 = std::min(k1, std::log(m.knRatios.back()));
    b0 = std::max(b0, std::log(m.btRatios.front()));
    b1 = std::min(b1, std::log(m.btRatios.back()));
  }
  if (!(k0 < k1 && b0 < b1)) throw std::invalid_argument("calibration fit: the maps' grids do not overlap");
  // A scan fine enough to land in the right valley, then halving pattern search.
  const int n = 400;
  double bestK = k0, bestB = b0, best = INFINITY;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b) {
      const double lk = k0 + (k1 - k0) * a / n, lb = b0 + (b1 - b0) * b / n;
      const double f = misfit(lk, lb);
      if (f < best) best = f, bestK = lk, bestB = lb;
    }
  double hk = (k1 - k0) / n, hb = (b1 - b0) / n;
  for (int it = 0; it < 200 && (hk > 1e-12 || hb > 1e-12); ++it) {
    bool moved = false;
    for (const auto& [dk, db] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}}) {
      const double lk = std::clamp(bestK + dk * hk, k0, k1), lb = std::clamp(bestB + db * hb, b0, b1);
      const double f = misfit(lk, lb);
      if (f < best) best = f, bestK = lk, bestB = lb, moved = true;
    }
    if (!moved) hk *= 0.5, hb *= 0.5;
  }
  CalibrationFit fit;
  fit.knRatio = std::exp(bestK);
  fit.btRatio = std::exp(bestB);
  fit.misfit = best;
  for (const auto& m : maps) fit.predicted.push_back(m.at(fit.knRatio, fit.btRatio));
  const double tk = 1e-6 * (k1 - k0), tb = 1e-6 * (b1 - b0);
  fit.onBoundary = bestK - k0 < tk || k1 - bestK < tk || bestB - b0 < tb || b1 - bestB < tb;
  return fit;
}

}  // namespace dsem::cli
