// `dsem study speed-accuracy`: the CCNBD test to failure once per setting of
// each knob (strain rate, time-step safety, density scaling, contact
// kernels, damping, resolution, method), each run its own dsem ccnbd through
// the parallel, resumable pool of `dsem calibrate` and `dsem sweep`; then the
// error of each run's CMOD at 2 kN and peak load against one careful
// reference run (explicit, the slowest rate, the smallest time step), the
// table, the chart (wall time against error, one series per knob) and a page
// that says which method answers which question at what cost.
#include "apps/Commands.hpp"
#include "apps/MaterialFiles.hpp"
#include "apps/PointRuns.hpp"
#include "apps/Units.hpp"
#include "io/Plots.hpp"
#include "io/RunOutput.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

namespace dsem::cli {

namespace fs = std::filesystem;

namespace {

const char* kHelp =
    "usage: dsem study speed-accuracy [flags] [-- flags for every dsem ccnbd run]\n"
    "Runs the CCNBD test to failure once per setting of each knob, each run its own dsem ccnbd\n"
    "in DIR/points/ (N at a time; a rerun skips finished runs and resumes interrupted ones),\n"
    "and measures each run's CMOD at 2 kN and peak load against a reference run: explicit,\n"
    "strain rate 0.25 /s, time step 0.3 x the stability limit.\n\n"
    "  --out DIR            output folder (default study)\n"
    "  --material NAME|FILE the micro-parameters (default brisbane-tuff)\n"
    "  --particles N        cells of every run but the resolution series (default 800)\n"
    "  --resolutions LIST   cells of the resolution series (default 800,3164,10000; drawn against the finest)\n"
    "  --beta DEG           notch angle (default 0)\n"
    "  --jobs N             runs at a time (default: one per core)\n\n"
    "The knobs: strain rate 4, 2, 1, 0.5, 0.25 /s; dt safety 0.3, 0.5, 0.7, 0.9; density x1, x10, x100;\n"
    "contact kernels planar, 3d; Cundall damping 0, 0.2; method static, hybrid.\n"
    "Writes DIR/study.csv (a row per point, with its command), DIR/speed_accuracy.png and\n"
    "DIR/speed-accuracy.md.\n";

struct Point {
  std::string series, value;
  std::vector<std::string> flags;  // what differs from the defaults
  int cells = 0;
  std::string folder;
  // Relative wall time, for running the longest first so that no hour-long
  // point starts last: steps scale as 1 / (rate x dt), dt as the cell size,
  // the work per step as the cells.
  double cost = 1;
};

std::string folderName(const Point& p) {
  std::string n = "n" + std::to_string(p.cells);
  for (const auto& f : p.flags) {
    std::string t = f;
    for (char& c : t)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.') c = '_';
    n += "_" + t;
  }
  return n;
}

const char* kPlotScript = R"PY(
import csv, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
d = sys.argv[1]
rows = [r for r in csv.DictReader(open(os.path.join(d, "study.csv"))) if r["series"] != "reference"]
fig, axes = plt.subplots(1, 2, figsize=(12, 5))
for ax, key, title in ((axes[0], "cmod_2000N_error", "CMOD at 2 kN"), (axes[1], "peak_error", "peak load")):
    series = []
    for r in rows:
        if r["series"] not in series: series.append(r["series"])
    for s in series:
        pts = [(float(r["wall_s"]), abs(float(r[key])), r["value"]) for r in rows
               if r["series"] == s and r[key] not in ("", "nan") and r["wall_s"] not in ("", "nan")]
        if not pts: continue
        pts.sort()
        ax.plot([p[0] for p in pts], [max(p[1], 1e-5) for p in pts], "o-", ms=4, lw=0.9, label=s)
        for p in pts: ax.annotate(p[2], (p[0], max(p[1], 1e-5)), fontsize=6, xytext=(3, 2), textcoords="offset points")
    ax.axhline(0.01, color="0.6", lw=0.6, ls=":")
    ax.set_xscale("log"); ax.set_yscale("log")
    ax.set_xlabel("wall time of the run (s)"); ax.set_ylabel("|error| against the reference (fraction; 1e-5: none)")
    ax.set_title(title); ax.grid(alpha=0.3, which="both")
axes[0].legend(fontsize=7)
fig.suptitle("speed against accuracy: each point one run to failure (resolution: against the finest)")
fig.tight_layout()
fig.savefig(os.path.join(d, "speed_accuracy.tmp.png"), dpi=130)
os.replace(os.path.join(d, "speed_accuracy.tmp.png"), os.path.join(d, "speed_accuracy.png"))
)PY";

}  // namespace

int studyCommand(const Args& argsIn) {
  if (argsIn.empty() || (argsIn[0] != "speed-accuracy" && argsIn[0] != "--help" && argsIn[0] != "-h"))
    throw UsageError("dsem study: the one study is speed-accuracy (dsem study speed-accuracy --help)");
  if (argsIn[0] != "speed-accuracy") {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const Args args(argsIn.begin() + 1, argsIn.end());
  PoolCommandFlags pool{"study", kDefaultMaterial, 0, {}};
  long cells = 800;
  std::vector<double> resolutions{800, 3164, 10000};
  double beta = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (takePoolFlag(args, i, pool)) continue;
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--particles") {
      cells = parseInteger(a, value());
      if (cells < 20 || cells > 2000000) throw UsageError("--particles must be in [20, 2000000]");
    } else if (a == "--resolutions") {
      resolutions = parseList(a, value());
      for (double r : resolutions)
        if (!(r >= 20 && r <= 2000000 && r == std::floor(r))) throw UsageError("--resolutions: whole numbers in [20, 2000000]");
    } else if (a == "--beta") {
      beta = parseQuantity(a, value(), Quantity::Angle);
      if (!(beta >= -90 && beta <= 180)) throw UsageError("--beta must be in [-90, 180] deg");
    } else {
      throw UsageError("unknown flag '" + a + "' (see dsem study speed-accuracy --help; flags for the runs go after --)");
    }
  }
  const int n = static_cast<int>(cells);
  std::vector<Point> points;
  auto add = [&](std::string series, std::string value, std::vector<std::string> flags, int c, double work = 1) {
    const double cost = work * std::pow(static_cast<double>(c), 1.5);
    points.push_back({std::move(series), std::move(value), std::move(flags), c, "", cost});
  };
  add("reference", "0.25 /s, dt 0.3", {"--strain-rate", "0.25", "--dt-safety", "0.3"}, n, 4 * 0.7 / 0.3);
  for (const char* r : {"4", "2", "1", "0.5", "0.25"}) add("strain rate (/s)", r, {"--strain-rate", r}, n, 1 / std::atof(r));
  for (const char* f : {"0.3", "0.5", "0.7", "0.9"}) add("dt safety", f, {"--dt-safety", f}, n, 0.7 / std::atof(f));
  for (const char* m : {"10", "100"})
    add("density scaling", std::string("x") + m, {"--density", exactText(2650 * std::atof(m))}, n, 1 / std::sqrt(std::atof(m)));
  add("density scaling", "x1", {}, n);
  add("contact kernels", "planar", {}, n);
  add("contact kernels", "3d", {"--contact-kernels", "3d"}, n, 2);
  add("Cundall damping", "0", {}, n);
  add("Cundall damping", "0.2", {"--damping", "0.2"}, n);
  add("method", "dynamic", {}, n);
  add("method", "static", {"--method", "static"}, n, 0.05);
  add("method", "hybrid", {"--method", "hybrid"}, n, 0.7);
  for (double r : resolutions) add("resolution (cells)", exactText(r), {}, static_cast<int>(r));

  const std::string identity = materialFingerprint(loadMaterial(pool.material));
  const fs::path out = pool.out;
  fs::create_directories(out / "points");
  std::vector<PointRun> runs;
  std::map<std::string, std::size_t> byFolder;  // the same settings run once
  std::vector<double> runCost;
  for (Point& p : points) {
    p.folder = folderName(p);
    if (byFolder.count(p.folder)) continue;
    PointRun r;
    r.dir = (out / "points" / p.folder).string();
    r.args = {"ccnbd", "--material", pool.material, "--beta", exactText(beta), "--particles", std::to_string(p.cells),
              "--quiet", "--no-vtk", "--no-pictures", "--out", r.dir};
    r.args.insert(r.args.end(), p.flags.begin(), p.flags.end());
    r.args.insert(r.args.end(), pool.passThrough.begin(), pool.passThrough.end());
    r.label = p.series + " " + p.value;
    r.identity = identity;
    byFolder[p.folder] = runs.size();
    runs.push_back(r);
    runCost.push_back(p.cost);
  }
  std::vector<std::size_t> longestFirst(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) longestFirst[i] = i;
  std::stable_sort(longestFirst.begin(), longestFirst.end(), [&](std::size_t a, std::size_t b) { return runCost[a] > runCost[b]; });
  std::vector<PointRun> ordered;
  for (std::size_t i : longestFirst) ordered.push_back(runs[i]);
  PointPoolOptions options;
  options.jobs = pool.jobs;
  options.what = "runs";
  options.who = "study";
  const PointPoolResult result = runPointPool(ordered, options);
  if (result.interrupted) {
    std::printf("study: interrupted; run the same command again to go on\n");
    return 130;
  }

  auto summaryOf = [&](const Point& p) { return readSummary((out / "points" / p.folder / "summary.json").string()); };
  const auto reference = summaryOf(points.front());
  const double refCmod = summaryNumber(reference, "cmod_at_2000N_m"), refPeak = summaryNumber(reference, "peak_load_N");
  // The resolution series is a model change: against its finest member.
  double finestCmod = NAN, finestPeak = NAN;
  int finest = 0;
  for (const Point& p : points)
    if (p.series == "resolution (cells)" && p.cells > finest) {
      const auto s = summaryOf(p);
      finest = p.cells, finestCmod = summaryNumber(s, "cmod_at_2000N_m"), finestPeak = summaryNumber(s, "peak_load_N");
    }
  std::ostringstream csv, table;
  csv << "series,value,cells,wall_s,cmod_2000N_m,peak_load_N,cmod_2000N_error,peak_error,stop_reason,command\n";
  table << "| series | value | wall (s) | CMOD at 2 kN | error | peak load | error | command |\n|---|---|---|---|---|---|---|---|\n";
  struct Best {
    double wall = INFINITY;
    std::string what;
  } bestCmod, bestPeak;
  for (const Point& p : points) {
    const auto s = summaryOf(p);
    const bool resolution = p.series == "resolution (cells)";
    const double cmod = summaryNumber(s, "cmod_at_2000N_m"), peak = summaryNumber(s, "peak_load_N");
    const double wall = summaryNumber(s, "wall_s") + summaryNumber(s, "build_wall_s");
    const double ce = cmod / (resolution ? finestCmod : refCmod) - 1, pe = peak / (resolution ? finestPeak : refPeak) - 1;
    std::string command = "dsem ccnbd --particles " + std::to_string(p.cells);
    for (const auto& f : p.flags) command += " " + f;
    const auto reason = s.count("stop_reason") ? s.at("stop_reason") : std::string("not finished");
    csv << p.series << ',' << p.value << ',' << p.cells << ',' << csvNumber(wall) << ',' << csvNumber(cmod) << ','
        << csvNumber(peak) << ',' << csvNumber(ce) << ',' << csvNumber(pe) << ',' << reason << ',' << command << '\n';
    char row[512];
    std::snprintf(row, sizeof row, "| %s | %s | %.1f | %+.4g um | %+.2f %% | %.0f N | %+.2f %% | `%s` |\n",
                  p.series.c_str(), p.value.c_str(), wall, cmod * 1e6, 100 * ce, peak, 100 * pe, command.c_str());
    table << row;
    if (!resolution && p.series != "reference") {
      if (std::abs(ce) <= 0.01 && wall < bestCmod.wall) bestCmod = {wall, p.series + " " + p.value};
      if (std::abs(pe) <= 0.05 && wall < bestPeak.wall) bestPeak = {wall, p.series + " " + p.value};
    }
  }
  writeFileAtomically((out / "study.csv").string(), csv.str());
  const std::string plotError = runPlotScript(pool.out, "plot_study.py", kPlotScript, {pool.out});
  if (!plotError.empty()) std::fprintf(stderr, "dsem study: warning: no picture: %s\n", plotError.c_str());
  auto seconds = [](double v) {
    char t[32];
    std::snprintf(t, sizeof t, "%.1f s", v);
    return std::string(t);
  };
  std::ostringstream page;
  page << "# Speed against accuracy: the chart (generated by `dsem study speed-accuracy`)\n\n"
       << "Every point is one run of the CCNBD test to failure (beta = " << exactText(beta) << " deg, " << n
       << " cells unless the resolution series says otherwise, material " << pool.material
       << "), its wall time (the runs went side by side, --jobs of them at a time), and its error against the "
          "reference run: "
       << "explicit, strain rate 0.25 /s, time step 0.3 x the stability limit (CMOD at 2 kN "
       << csvNumber(refCmod * 1e6) << " um, peak " << csvNumber(refPeak) << " N). The resolution series is a model "
       << "change and is drawn against its finest member (" << finest << " cells).\n\n"
       << "![wall time against error](speed_accuracy.png)\n\n" << table.str() << "\n"
       << "Which to pick, from these runs:\n\n"
       << "- the CMOD at a load (within 1 %): " << (bestCmod.what.empty() ? "no point came within 1 %" : bestCmod.what)
       << (bestCmod.what.empty() ? "" : ", the fastest within 1 % (" + seconds(bestCmod.wall) + ")") << ";\n"
       << "- the peak load (within 5 %): " << (bestPeak.what.empty() ? "no point came within 5 %" : bestPeak.what)
       << (bestPeak.what.empty() ? "" : ", the fastest within 5 % (" + seconds(bestPeak.wall) + ")") << ";\n"
       << "- the crack path: an explicit or hybrid run (the static method stops where equilibrium is lost, and its "
          "breaks after that are not computed).\n";
  writeFileAtomically((out / "speed-accuracy.md").string(), page.str());
  std::printf("study: wrote %s/study.csv, speed-accuracy.md%s\n", pool.out.c_str(),
              plotError.empty() ? " and speed_accuracy.png" : "");
  return result.failed > 0 ? 1 : 0;
}

}  // namespace dsem::cli
