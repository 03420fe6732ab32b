// `dsem sweep`: the CCNBD test at several notch angles (and mesh seeds, and
// notch lengths), each to failure in its own folder, through the same
// parallel, resumable pool as `dsem calibrate`; then the table of results per
// run and per angle (mean and spread over seeds) and the pictures of the
// paper's Figs. 15 (load against CMOD) and 10 (crack patterns).
#include "apps/Commands.hpp"
#include "apps/Flags.hpp"
#include "apps/MaterialFiles.hpp"
#include "apps/OutputFolder.hpp"
#include "apps/PointRuns.hpp"
#include "apps/Units.hpp"
#include "io/Plots.hpp"
#include "io/RunOutput.hpp"
#include "scene/Format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

namespace dsem::cli {

namespace fs = std::filesystem;

namespace {

const char* kSweepAbout =
    "Runs the CCNBD test to failure at each notch angle (x each mesh seed, x each notch\n"
    "half-length), each run its own dsem ccnbd in DIR/points/, N at a time; a rerun skips\n"
    "finished runs and resumes interrupted ones.";

const char* kSweepFooter =
    "Writes DIR/sweep.csv (a row per run), DIR/sweep_by_angle.csv (mean and spread over seeds),\n"
    "DIR/sweep_load_cmod.png (paper Fig. 15) and DIR/sweep_cracks.png (paper Fig. 10).";

struct SweepSettings {
  PoolCommandFlags pool{"sweep", kDefaultMaterial, 0, {}};
  std::vector<double> betas{0, 28, 30, 33, 45, 70}, seeds{1}, halfLengths;
  long particles = 0;
  bool vtk = false;
};

// Positions of the first `count` breaks along the notch, as s / a with s the
// coordinate along the notch axis from its centre (|s/a| = 1 at a tip).
std::vector<double> firstBreaksAlongNotch(const fs::path& cracks, double betaDeg, double a, int count) {
  std::vector<double> out;
  std::ifstream f(cracks);
  std::string line;
  std::getline(f, line);  // header: step,time_s,x_m,y_m,...
  const double b = betaDeg * std::numbers::pi / 180;
  const double ax = -std::sin(b), ay = std::cos(b);  // +y rotated by beta
  while (static_cast<int>(out.size()) < count && std::getline(f, line)) {
    std::istringstream in(line);
    std::string field;
    std::vector<std::string> fields;
    while (std::getline(in, field, ',')) fields.push_back(field);
    if (fields.size() < 4) continue;
    const double x = std::strtod(fields[2].c_str(), nullptr), y = std::strtod(fields[3].c_str(), nullptr);
    out.push_back((x * ax + y * ay) / a);
  }
  return out;
}

const char* kSweepPlotScript = R"PY(
import csv, math, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.patches import Circle, Polygon
d = sys.argv[1]
runs = list(csv.DictReader(open(os.path.join(d, "sweep.csv"))))
def save(fig, name):
    fig.savefig(os.path.join(d, name + ".tmp.png"), dpi=130)
    os.replace(os.path.join(d, name + ".tmp.png"), os.path.join(d, name))
# One run per angle for the pictures: the first seed and notch length listed.
first = {}
for r in runs:
    first.setdefault(float(r["beta_deg"]), r)
fig, ax = plt.subplots(figsize=(7, 5))
for beta, r in sorted(first.items()):
    h = list(csv.DictReader(open(os.path.join(d, r["folder"], "history.csv"))))
    ax.plot([float(x["cmod_m"]) * 1e6 for x in h], [float(x["load_N"]) / 1e3 for x in h], lw=1.1,
            label="beta = %g deg" % beta)
ax.axvline(0, color="0.6", lw=0.6)
ax.axhline(2, color="0.6", lw=0.6, ls=":")
ax.set_xlabel("CMOD (um, + opening)")
ax.set_ylabel("load (kN)")
ax.set_title("load against CMOD (paper Fig. 15)")
ax.grid(alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
save(fig, "sweep_load_cmod.png")
n = len(first)
cols = min(3, n)
rowsn = int(math.ceil(n / cols))
fig, axes = plt.subplots(rowsn, cols, figsize=(4.2 * cols, 4.2 * rowsn), squeeze=False)
for k, (beta, r) in enumerate(sorted(first.items())):
    ax = axes[k // cols][k % cols]
    D, w, a = float(r["diameter_m"]) * 1e3, float(r["notch_width_m"]) * 1e3, float(r["notch_half_length_m"]) * 1e3
    R = D / 2
    ax.add_patch(Circle((0, 0), R, fill=False, color="0.3"))
    b = math.radians(beta)
    u = (-math.sin(b), math.cos(b)); v = (u[1], -u[0])
    ax.add_patch(Polygon([(s * a * u[0] + t * w / 2 * v[0], s * a * u[1] + t * w / 2 * v[1])
                          for s, t in ((1, 1), (1, -1), (-1, -1), (-1, 1))], closed=True, color="0.5"))
    c = list(csv.DictReader(open(os.path.join(d, r["folder"], "cracks.csv"))))
    for mode, col in (("I", "tab:orange"), ("II", "tab:green")):
        sel = [x for x in c if x["mode"] == mode]
        ax.scatter([float(x["x_m"]) * 1e3 for x in sel], [float(x["y_m"]) * 1e3 for x in sel], s=4, color=col,
                   label="mode %s: %d" % (mode, len(sel)))
    ax.set_xlim(-R * 1.05, R * 1.05); ax.set_ylim(-R * 1.05, R * 1.05); ax.set_aspect("equal")
    ax.set_title("beta = %g deg, peak %.0f N" % (beta, float(r["peak_load_N"])), fontsize=9)
    ax.legend(loc="lower right", fontsize=7)
    ax.set_xticks([]); ax.set_yticks([])
for k in range(n, rowsn * cols):
    axes[k // cols][k % cols].axis("off")
fig.suptitle("broken bonds at the end of each run (load along y; paper Fig. 10)")
fig.tight_layout()
save(fig, "sweep_cracks.png")
)PY";

// Declares the sweep's flags, storing into `s`.
void declareSweepFlags(CLI::App& app, SweepSettings& s) {
  addPoolFlags(app, s.pool, "the micro-parameters");
  textFlag(app, "--betas", "LIST", "notch angles, deg (default 0,28,30,33,45,70: the experiments)",
           [&](const std::string& text) {
             s.betas = parseList("--betas", text);
             for (double b : s.betas) checkNotchAngleFlag("--betas: an angle", b);
           });
  textFlag(app, "--seeds", "LIST", "mesh seeds (default 1)", [&](const std::string& text) {
    s.seeds = parseList("--seeds", text);
    for (double v : s.seeds)
      if (!(v >= 0 && v == std::floor(v))) throw UsageError("--seeds: seeds are whole numbers >= 0");
  });
  textFlag(app, "--notch-half-lengths", "LIST", "notch half-lengths a, m (default: dsem ccnbd's, a/R = 0.65)",
           [&](const std::string& text) {
             std::string all = text;
             for (char& c : all)
               if (c == ',') c = ' ';
             std::istringstream words(all);
             std::string w;
             while (words >> w) s.halfLengths.push_back(parseQuantity("--notch-half-lengths", w, Quantity::Length));
             if (s.halfLengths.empty()) throw UsageError("--notch-half-lengths needs a list of lengths");
           });
  integerFlag(app, "--particles", "N", "cells (default: dsem ccnbd's)", [&](long n) {
    checkParticlesFlag("--particles", n);
    s.particles = n;
  });
  switchFlag(app, "--vtk", "VTK frames for each run (default none)", [&] { s.vtk = true; });
}

// One dsem ccnbd run per notch half-length x seed x angle.
std::vector<PointRun> sweepPoints(const SweepSettings& s, const fs::path& out, const std::string& identity) {
  std::vector<double> halfLengths = s.halfLengths;
  if (halfLengths.empty()) halfLengths.push_back(NAN);  // dsem ccnbd's own
  std::vector<PointRun> points;
  for (double a : halfLengths)
    for (double seed : s.seeds)
      for (double beta : s.betas) {
        PointRun p;
        std::string name = "b";  // piece by piece: see pointName in CalibrateCommand.cpp
        name += formatExact(beta);
        name += "_s";
        name += formatExact(seed);
        if (std::isfinite(a)) name += "_a" + formatExact(a * 1e3) + "mm";
        p.dir = (out / "points" / name).string();
        p.args = {"ccnbd",  "--material",      s.pool.material, "--beta", formatExact(beta),
                  "--seed", formatExact(seed), "--quiet",       "--out",  p.dir};
        if (std::isfinite(a)) p.args.insert(p.args.end(), {"--notch-half-length", formatExact(a)});
        if (s.particles > 0) p.args.insert(p.args.end(), {"--particles", std::to_string(s.particles)});
        if (!s.vtk) p.args.push_back("--no-vtk");
        p.args.insert(p.args.end(), s.pool.passThrough.begin(), s.pool.passThrough.end());
        p.label = "beta " + formatExact(beta) + ", seed " + formatExact(seed) +
                  (std::isfinite(a) ? ", a " + formatExact(a * 1e3) + " mm" : "");
        p.identity = identity;
        points.push_back(p);
      }
  return points;
}

struct AngleStats {
  std::vector<double> cmod2, peak;
};

// sweep.csv, a row per run, and the table on the terminal; the finished runs'
// CMOD and peak by (notch half-length, angle).
std::map<std::pair<double, double>, AngleStats> writeSweepTable(const std::vector<PointRun>& points,
                                                                const fs::path& out) {
  std::ostringstream csv;
  csv << "beta_deg,seed,notch_half_length_m,diameter_m,notch_width_m,particles,cmod_500N_m,cmod_1000N_m,"
         "cmod_1500N_m,cmod_2000N_m,peak_load_N,cmod_at_peak_m,broken_mode1,broken_mode2,broken_tension,broken_shear,"
         "broken_mixed,first_break_s_over_a,first_break_load_N,"
         "first10_breaks_s_over_a,first10_mean_abs_s_over_a,steps,wall_s,particle_steps_per_s,stop_reason,folder\n";
  std::map<std::pair<double, double>, AngleStats> byAngle;  // (a, beta)
  std::printf("\n%-6s %-5s %-9s %9s %9s %9s %9s %9s %6s %6s %5s %5s %5s %7s  %-22s %8s\n", "beta", "seed", "a (mm)",
              "CMOD500", "CMOD1000", "CMOD1500", "CMOD2000", "peak (N)", "I", "II", "ten", "shear", "mixed", "first",
              "first 10 breaks |s/a|", "wall (s)");
  for (const auto& p : points) {
    auto sum = readSummary((fs::path(p.dir) / "summary.json").string());
    const bool done = pointFinished(p);
    const double beta = summaryNumber(sum, "beta_deg"), a = summaryNumber(sum, "notch_half_length_m");
    const auto along =
        done ? firstBreaksAlongNotch(fs::path(p.dir) / "cracks.csv", beta, a, 10) : std::vector<double>{};
    std::string alongText;
    double meanAbs = 0;
    for (double v : along) {
      alongText += (alongText.empty() ? "" : ";") + csvNumber(std::round(v * 1000) / 1000);
      meanAbs += std::abs(v) / static_cast<double>(along.size());
    }
    if (along.empty()) meanAbs = NAN;
    const double c2 = summaryNumber(sum, "cmod_at_2000N_m"), peak = summaryNumber(sum, "peak_load_N");
    csv << csvNumber(beta) << ',' << sum["seed"] << ',' << csvNumber(a) << ','
        << csvNumber(summaryNumber(sum, "diameter_m")) << ',' << csvNumber(summaryNumber(sum, "notch_width_m")) << ','
        << csvNumber(summaryNumber(sum, "particles")) << ',' << csvNumber(summaryNumber(sum, "cmod_at_500N_m")) << ','
        << csvNumber(summaryNumber(sum, "cmod_at_1000N_m")) << ',' << csvNumber(summaryNumber(sum, "cmod_at_1500N_m"))
        << ',' << csvNumber(c2) << ',' << csvNumber(peak) << ',' << csvNumber(summaryNumber(sum, "cmod_at_peak_m"))
        << ',' << csvNumber(summaryNumber(sum, "broken_mode1")) << ',' << csvNumber(summaryNumber(sum, "broken_mode2"))
        << ',' << csvNumber(summaryNumber(sum, "broken_tension")) << ','
        << csvNumber(summaryNumber(sum, "broken_shear")) << ',' << csvNumber(summaryNumber(sum, "broken_mixed")) << ','
        << csvNumber(summaryNumber(sum, "first_break_s_over_a")) << ','
        << csvNumber(summaryNumber(sum, "load_at_first_break_N")) << ',' << alongText << ','
        << csvNumber(meanAbs) << ',' << csvNumber(summaryNumber(sum, "steps")) << ','
        << csvNumber(summaryNumber(sum, "wall_s")) << ',' << csvNumber(summaryNumber(sum, "particle_steps_per_s"))
        << ',' << (done ? sum["stop_reason"] : "not finished") << ',' << fs::relative(p.dir, out).string() << '\n';
    if (done) {
      auto& st = byAngle[{a, beta}];
      st.cmod2.push_back(c2);
      st.peak.push_back(peak);
      // ten/shear/mixed: the rock law's mechanisms; first: |s/a| of the first break.
      std::printf("%-6g %-5s %-9.4g %+9.4g %+9.4g %+9.4g %+9.4g %9.0f %6.0f %6.0f %5.0f %5.0f %5.0f %7.3f  %-22s %8.0f\n",
                  beta, sum["seed"].c_str(), a * 1e3, summaryNumber(sum, "cmod_at_500N_m") * 1e6,
                  summaryNumber(sum, "cmod_at_1000N_m") * 1e6, summaryNumber(sum, "cmod_at_1500N_m") * 1e6, c2 * 1e6,
                  peak, summaryNumber(sum, "broken_mode1"), summaryNumber(sum, "broken_mode2"),
                  summaryNumber(sum, "broken_tension"), summaryNumber(sum, "broken_shear"),
                  summaryNumber(sum, "broken_mixed"), std::abs(summaryNumber(sum, "first_break_s_over_a")),
                  (csvNumber(meanAbs) + " (mean)").c_str(), summaryNumber(sum, "wall_s"));
    }
  }
  writeFileAtomically((out / "sweep.csv").string(), csv.str());

  return byAngle;
}

// sweep_by_angle.csv: the mean and spread over seeds.
void writeSweepByAngle(const std::map<std::pair<double, double>, AngleStats>& byAngle, const fs::path& out) {
  auto meanSd = [](const std::vector<double>& v, double& mean, double& sd) {
    mean = 0, sd = 0;
    int n = 0;
    for (double x : v)
      if (std::isfinite(x)) mean += x, ++n;
    mean = n ? mean / n : NAN;
    for (double x : v)
      if (std::isfinite(x)) sd += (x - mean) * (x - mean);
    sd = n > 1 ? std::sqrt(sd / (n - 1)) : NAN;
    return n;
  };
  std::ostringstream agg;
  agg << "notch_half_length_m,beta_deg,runs,cmod_2000N_mean_m,cmod_2000N_sd_m,cmod_2000N_cv,peak_load_mean_N,"
         "peak_load_sd_N,peak_load_cv\n";
  std::printf("\nper angle (over seeds): beta, runs, CMOD at 2 kN mean +- sd (cv), peak load mean +- sd (cv)\n");
  for (const auto& [key, st] : byAngle) {
    double cm, cs, pm, ps;
    const int n = meanSd(st.cmod2, cm, cs);
    meanSd(st.peak, pm, ps);
    agg << csvNumber(key.first) << ',' << csvNumber(key.second) << ',' << n << ',' << csvNumber(cm) << ','
        << csvNumber(cs) << ',' << csvNumber(cs / std::abs(cm)) << ',' << csvNumber(pm) << ',' << csvNumber(ps) << ','
        << csvNumber(ps / pm) << '\n';
    std::printf("  a %.4g mm, beta %g: %d run(s), CMOD %+.4g +- %.2g um (%.1f %%), peak %.0f +- %.0f N (%.1f %%)\n",
                key.first * 1e3, key.second, n, cm * 1e6, std::isfinite(cs) ? cs * 1e6 : 0.0,
                std::isfinite(cs) ? 100 * cs / std::abs(cm) : 0.0, pm, std::isfinite(ps) ? ps : 0.0,
                std::isfinite(ps) ? 100 * ps / pm : 0.0);
  }
  writeFileAtomically((out / "sweep_by_angle.csv").string(), agg.str());
}

}  // namespace

int sweepCommand(const Args& argsIn) {
  SweepSettings s;
  const Args args = splitPassThrough(argsIn, s.pool);
  const auto app =
      commandApp("sweep", "usage: dsem sweep [flags] [-- flags for every dsem ccnbd run]", kSweepAbout, kSweepFooter);
  declareSweepFlags(*app, s);
  if (parseFlags(*app, args, "dsem sweep --help; flags for the runs go after --")) return 0;
  const std::string identity = materialFingerprint(loadMaterial(s.pool.material));
  const fs::path out = s.pool.out;
  const auto lock = lockOutputFolder(out.string());
  fs::create_directories(out / "points");
  const std::vector<PointRun> points = sweepPoints(s, out, identity);
  PointPoolOptions pool;
  pool.jobs = s.pool.jobs;
  pool.what = "runs";
  pool.who = "sweep";
  const PointPoolResult result = runPointPool(points, pool);
  if (result.interrupted) {
    std::printf("sweep: interrupted; run the same command again to go on\n");
    return 130;
  }

  const auto byAngle = writeSweepTable(points, out);
  writeSweepByAngle(byAngle, out);
  const std::string plotError = runPlotScript(s.pool.out, "plot_sweep.py", kSweepPlotScript, {s.pool.out});
  if (!plotError.empty()) std::fprintf(stderr, "dsem sweep: warning: no pictures: %s\n", plotError.c_str());
  std::printf("sweep: wrote %s/sweep.csv, sweep_by_angle.csv%s\n", s.pool.out.c_str(),
              plotError.empty() ? ", sweep_load_cmod.png and sweep_cracks.png" : "");
  return result.failed > 0 ? 1 : 0;
}

}  // namespace dsem::cli
