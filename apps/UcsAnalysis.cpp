#include "apps/UcsAnalysis.hpp"

#include "io/RunOutput.hpp"

#include "engines/HistoryRecorder.hpp"
#include "engines/StrainGaugeRecorder.hpp"
#include "io/Plots.hpp"
#include "scene/Scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace dsem::cli {
namespace {

double infoNumber(const Scene& scene, const char* key) {
  const auto it = scene.info.find(key);
  if (it == scene.info.end() || it->second.empty()) return NAN;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  return *end == '\0' ? v : NAN;
}

// The least-squares slope of y on x; NaN when x does not vary.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < x.size(); ++k) mx += x[k] / n, my += y[k] / n;
  double sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) sxx += (x[k] - mx) * (x[k] - mx), sxy += (x[k] - mx) * (y[k] - my);
  return sxx > 0 ? sxy / sxx : NAN;
}

// E and nu: the tangents over the fit window of the rising branch (the rows
// up to the largest stress).
void fitTangents(const UcsCurve& c, UcsMeasures& m) {
  m.youngsModulus = m.poissonRatio = NAN;
  if (c.stress.empty()) return;
  const auto peakAt = static_cast<std::size_t>(std::max_element(c.stress.begin(), c.stress.end()) - c.stress.begin());
  const double peak = c.stress[peakAt];
  m.axialAtPeak = c.axial[peakAt];
  m.lateralAtPeak = c.lateral[peakAt];
  std::vector<double> stress, axial, lateral;
  for (std::size_t k = 0; k <= peakAt; ++k)
    if (c.stress[k] >= UcsMeasures::kFitLow * peak && c.stress[k] <= UcsMeasures::kFitHigh * peak) {
      stress.push_back(c.stress[k]);
      axial.push_back(c.axial[k]);
      lateral.push_back(c.lateral[k]);
    }
  m.fitRows = static_cast<long>(stress.size());
  if (m.fitRows < UcsMeasures::kMinFitRows) return;
  m.youngsModulus = slope(axial, stress);
  m.poissonRatio = -slope(axial, lateral);
}

void locateBreaks(const Scene& scene, UcsMeasures& m) {
  for (const BondBreak& b : scene.bonds.breaks)
    (std::abs(b.position.y()) > 0.5 * m.height - 0.5 * m.width ? m.breaksNearPlatens : m.breaksInMiddle)++;
}

// Reads history.csv and cracks.csv by column name with the csv module, so a
// short file draws a short curve instead of failing.
const char* kUcsPlotScript = R"PY(
import csv, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.patches import Rectangle

d, W, H, area, E, title = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5]), sys.argv[6]

def rows(name):
    with open(os.path.join(d, name), newline="") as f:
        return list(csv.DictReader(f))

def save(fig, name):
    tmp = os.path.join(d, name + ".tmp.png")
    fig.savefig(tmp, dpi=130)
    os.replace(tmp, os.path.join(d, name))

h = rows("history.csv")
stress = [float(r["load_N"]) / area / 1e6 for r in h]
axial = [float(r["axial_strain"]) * 1e3 for r in h]
lateral = [float(r["lateral_strain"]) * 1e3 for r in h]
fig, ax = plt.subplots(figsize=(7.5, 5))
ax.plot(axial, stress, color="tab:blue", lw=1.2, label="axial strain")
ax.plot(lateral, stress, color="tab:orange", lw=1.2, label="lateral strain")
if stress:
    k = max(range(len(stress)), key=lambda i: stress[i])
    ax.plot([axial[k]], [stress[k]], "v", color="tab:red")
    ax.annotate(" UCS %.4g MPa" % stress[k], (axial[k], stress[k]), color="tab:red")
    if E == E and E > 0:
        s = [0, 0.5 * stress[k]]
        ax.plot([v / E * 1e9 for v in s], s, "--", color="0.5", lw=0.8, label="tangent at 50 %%: E = %.3g GPa" % (E / 1e9))
ax.axvline(0, color="0.7", lw=0.6)
ax.set_xlabel("strain (1e-3, compression positive)")
ax.set_ylabel("axial stress (MPa)")
ax.set_title("stress - strain\n" + title, fontsize=9)
ax.grid(alpha=0.3)
ax.legend(loc="lower right", fontsize=8)
fig.tight_layout()
save(fig, "stress_strain.png")

c = rows("cracks.csv")
key = "mechanism" if c and "mechanism" in c[0] else "mode"
fig, ax = plt.subplots(figsize=(4.2, 7.5))
ax.add_patch(Rectangle((-W / 2 * 1e3, -H / 2 * 1e3), W * 1e3, H * 1e3, fill=False, color="0.3"))
cmaps = {"tension": "Oranges", "shear": "Greens", "mixed": "Purples", "I": "Oranges", "II": "Greens"}
last = max([int(r["step"]) for r in c] or [1])
for name in sorted({r[key] for r in c}):
    sel = [r for r in c if r[key] == name]
    ax.scatter([float(r["x_m"]) * 1e3 for r in sel], [float(r["y_m"]) * 1e3 for r in sel], s=6,
               c=[int(r["step"]) for r in sel], cmap=cmaps.get(name, "Greys"), vmin=-0.3 * last,
               label="%s: %d" % (name if key == "mechanism" else "mode " + name, len(sel)))
ax.set_xlim(-W * 1e3, W * 1e3)
ax.set_ylim(-H / 2 * 1e3 * 1.05, H / 2 * 1e3 * 1.05)
ax.set_aspect("equal")
ax.set_xlabel("x (mm)")
ax.set_ylabel("y (mm), loading axis")
ax.set_title("broken bonds (darker = later)", fontsize=9)
if c:
    ax.legend(loc="upper right", fontsize=7)
fig.tight_layout()
save(fig, "cracks.png")
)PY";

}  // namespace

bool isUcsScene(const Scene& scene) {
  const auto builder = scene.info.find("builder");
  return builder != scene.info.end() && builder->second == "dsem ucs" && scene.findEngine<StrainGaugeRecorder>() &&
         infoNumber(scene, "width_m") > 0 && infoNumber(scene, "thickness_m") > 0;
}

UcsCurve ucsCurve(const HistoryRecorder& history, const StrainGaugeRecorder& gauges, double width, double thickness) {
  UcsCurve c;
  for (const HistoryRow& r : history.rows()) {
    double axial = 0, lateral = 0;
    if (!gauges.strainsAt(r.step, axial, lateral)) continue;
    c.stress.push_back(r.load_N / (width * thickness));
    c.axial.push_back(axial);
    c.lateral.push_back(lateral);
  }
  return c;
}

UcsMeasures measureUcs(const Scene& scene, const HistoryRecorder& history, const StrainGaugeRecorder& gauges,
                       double peakLoad) {
  UcsMeasures m;
  m.width = infoNumber(scene, "width_m");
  m.height = infoNumber(scene, "height_m");
  m.thickness = infoNumber(scene, "thickness_m");
  m.peakLoad = peakLoad;
  m.strength = peakLoad / (m.width * m.thickness);
  fitTangents(ucsCurve(history, gauges, m.width, m.thickness), m);
  locateBreaks(scene, m);
  return m;
}

std::vector<std::pair<std::string, JsonValue>> ucsSummaryFields(const UcsMeasures& m) {
  auto orNull = [](double v) -> JsonValue { return std::isfinite(v) ? JsonValue(v) : JsonValue(nullptr); };
  return {{"ucs_Pa", m.strength},
          {"youngs_modulus_Pa", orNull(m.youngsModulus)},
          {"poisson_ratio", orNull(m.poissonRatio)},
          {"modulus_fit_stress_fraction_low", UcsMeasures::kFitLow},
          {"modulus_fit_stress_fraction_high", UcsMeasures::kFitHigh},
          {"modulus_fit_rows", m.fitRows},
          {"axial_strain_at_peak", m.axialAtPeak},
          {"lateral_strain_at_peak", m.lateralAtPeak},
          {"breaks_near_platens", m.breaksNearPlatens},
          {"breaks_in_middle", m.breaksInMiddle}};
}

void printUcsReport(const UcsMeasures& m) {
  std::printf("  UCS %.4g MPa (peak load %.1f N over W B = %g x %g mm)\n", m.strength * 1e-6, m.peakLoad, m.width * 1e3,
              m.thickness * 1e3);
  if (std::isfinite(m.youngsModulus))
    std::printf("  tangent at 50 %% of the peak (%ld rows, %g-%g %% of it): E %.4g GPa, nu %.3f\n", m.fitRows,
                100 * UcsMeasures::kFitLow, 100 * UcsMeasures::kFitHigh, m.youngsModulus * 1e-9, m.poissonRatio);
  else
    std::printf("  tangent at 50 %% of the peak: too few history rows (%ld) between %g and %g %% of the peak\n",
                m.fitRows, 100 * UcsMeasures::kFitLow, 100 * UcsMeasures::kFitHigh);
  std::printf("  strain at the peak: axial %.4g, lateral %.4g (1e-3, compression positive)\n", m.axialAtPeak * 1e3,
              m.lateralAtPeak * 1e3);
  std::printf("  breaks within W/2 of a platen %ld, in the middle %ld\n", m.breaksNearPlatens, m.breaksInMiddle);
}

std::string drawUcsPlots(const std::string& dir, const UcsMeasures& m, const std::string& title) {
  return runPlotScript(dir, "plot_ucs.py", kUcsPlotScript,
                       {dir, roundTripText(m.width), roundTripText(m.height), roundTripText(m.width * m.thickness),
                        std::isfinite(m.youngsModulus) ? roundTripText(m.youngsModulus) : "nan", title});
}

}  // namespace dsem::cli
