// `dsem study speed-accuracy`: the CCNBD test to failure once per setting of
// each knob (strain rate, time-step safety, density scaling, contact
// kernels, damping, resolution, method), each run its own dsem ccnbd through
// the parallel, resumable pool of `dsem calibrate` and `dsem sweep`; then the
// error of each run's CMOD at 2 kN and peak load against one careful
// reference run (explicit, the slowest rate, the smallest time step), the
// table, the chart (wall time against error, one series per knob) and a page
// that says which method answers which question at what cost.
#include "apps/Commands.hpp"
#include "apps/Flags.hpp"
#include "apps/MaterialFiles.hpp"
#include "apps/OutputFolder.hpp"
#include "apps/PointRuns.hpp"
#include "apps/Units.hpp"
#include "io/Plots.hpp"
#include "io/RunOutput.hpp"
#include "scene/Format.hpp"
#include "specimens/DiscMesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <thread>

namespace dsem::cli {

namespace fs = std::filesystem;

namespace {

const char* kStudyAbout =
    "Runs the CCNBD test to failure once per setting of each knob, each run its own dsem ccnbd\n"
    "in DIR/points/ (N at a time; a rerun skips finished runs and resumes interrupted ones),\n"
    "and measures each run's CMOD at 2 kN and peak load against a reference run: explicit,\n"
    "strain rate 0.25 /s, time step 0.3 x the stability limit.";

const char* kStudyFooter =
    "The knobs: strain rate 4, 2, 1, 0.5, 0.25 /s; dt safety 0.3, 0.5, 0.7, 0.9; density x1, x10, x100;\n"
    "contact kernels planar, 3d; Cundall damping 0, 0.2; method static, hybrid.\n"
    "Writes DIR/study.csv (a row per point, with its command), DIR/speed_accuracy.png and\n"
    "DIR/speed-accuracy.md.";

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

const char* kStudyPlotScript = R"PY(
import csv, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
d = sys.argv[1]
rows = [r for r in csv.DictReader(open(os.path.join(d, "study.csv"))) if r["series"] != "reference"]
fig, axes = plt.subplots(1, 2, figsize=(12, 5))
series = []  # one colour per series in both panels
for r in rows:
    if r["series"] not in series: series.append(r["series"])
for ax, key, title in ((axes[0], "cmod_2000N_error", "CMOD at 2 kN"), (axes[1], "peak_error", "peak load")):
    for i, s in enumerate(series):
        pts = [(float(r["wall_s"]), abs(float(r[key])), r["value"]) for r in rows
               if r["series"] == s and r[key] not in ("", "nan") and r["wall_s"] not in ("", "nan")]
        if not pts: continue
        pts.sort()
        ax.plot([p[0] for p in pts], [max(p[1], 1e-5) for p in pts], "o-", ms=4, lw=0.9, label=s, color="C%d" % (i % 10))
        for p in pts: ax.annotate(p[2], (p[0], max(p[1], 1e-5)), fontsize=6, xytext=(3, 2), textcoords="offset points")
    ax.axhline(0.01, color="0.6", lw=0.6, ls=":")
    ax.set_xscale("log"); ax.set_yscale("log")
    ax.set_xlabel("wall time of the run (s)"); ax.set_ylabel("|error| against the reference (fraction; 1e-5: none)")
    ax.set_title(title); ax.grid(alpha=0.3, which="both")
axes[0].legend(fontsize=7)
fig.suptitle("speed against accuracy: each point one run, to failure or (series to 2 kN) to 2 kN; resolution against the finest")
fig.tight_layout()
fig.savefig(os.path.join(d, "speed_accuracy.tmp.png"), dpi=130)
os.replace(os.path.join(d, "speed_accuracy.tmp.png"), os.path.join(d, "speed_accuracy.png"))
)PY";

std::string commandLine(const Args& args) {
  std::string c = "dsem study";
  for (const auto& a : args) c += " " + a;
  return c;
}

struct StudyReport {
  const std::vector<Point>& points;
  fs::path out;
  const PoolCommandFlags& pool;
  int cells;
  double beta;
  std::string docs;  // also write the page and picture here (the repository's docs/), "" none
  std::string command;
  bool rock = false;  // the material is of the rock law
};

struct PointResult {
  const Point* point = nullptr;
  double wall = NAN, cmod = NAN, peak = NAN, crackStart = NAN, diameter = NAN;
  double marks[4] = {NAN, NAN, NAN, NAN};
  double cmodError = NAN, peakError = NAN;
  std::string stop;
};

// A CSV field: quoted (RFC 4180) when it holds a comma, a quote or a line end.
std::string csvText(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string q = "\"";
  for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string utcDate() {
  const std::time_t now = std::time(nullptr);
  char t[32];
  std::strftime(t, sizeof t, "%Y-%m-%d", std::gmtime(&now));
  return t;
}

std::vector<PointResult> readResults(const StudyReport& r) {
  std::vector<PointResult> results;
  for (const Point& p : r.points) {
    const auto s = readSummary((r.out / "points" / p.folder / "summary.json").string());
    PointResult x;
    x.point = &p;
    x.wall = summaryNumber(s, "wall_s") + summaryNumber(s, "build_wall_s");
    x.cmod = summaryNumber(s, "cmod_at_2000N_m");
    x.peak = summaryNumber(s, "peak_load_N");
    x.crackStart = summaryNumber(s, "first_break_distance_to_notch_tip_m");
    x.diameter = summaryNumber(s, "diameter_m");
    const char* keys[4] = {"cmod_at_500N_m", "cmod_at_1000N_m", "cmod_at_1500N_m", "cmod_at_2000N_m"};
    for (int m = 0; m < 4; ++m) x.marks[m] = summaryNumber(s, keys[m]);
    x.stop = s.count("stop_reason") ? s.at("stop_reason") : std::string("not finished");
    results.push_back(x);
  }
  // Errors: against the reference (the first point); the resolution series, a
  // model change, against its finest member.
  const PointResult& ref = results.front();
  const PointResult* finest = nullptr;
  for (const PointResult& x : results)
    if (x.point->series == "resolution (cells)" && (!finest || x.point->cells > finest->point->cells)) finest = &x;
  for (PointResult& x : results) {
    const PointResult& against = x.point->series == "resolution (cells)" && finest ? *finest : ref;
    x.cmodError = x.cmod / against.cmod - 1;
    x.peakError = x.peak / against.peak - 1;
    if (x.point->series == "to 2 kN") x.peak = x.peakError = NAN;  // stopped at 2 kN: no peak
  }
  return results;
}

const PointResult* find(const std::vector<PointResult>& results, const std::string& series, const std::string& value) {
  for (const PointResult& x : results)
    if (x.point->series == series && x.point->value == value) return &x;
  return nullptr;
}

std::string pointCommand(const Point& p) {
  std::string command = "dsem ccnbd --particles " + std::to_string(p.cells);
  for (const auto& f : p.flags) command += " " + f;
  return command;
}

// The crack starts "in the same place" when the first break lies within a
// cell size of the reference's first break, measured from the notch tip.
bool sameCrackStart(const PointResult& x, const PointResult& ref, double cellSize) {
  return std::abs(x.crackStart - ref.crackStart) <= cellSize;
}

std::string targetsSection(const std::vector<PointResult>& results, double cellSize) {
  const PointResult& ref = results.front();
  const PointResult* dynamic = find(results, "method", "dynamic");
  const PointResult* fixedStatic = find(results, "method", "static");
  const PointResult* hybrid = find(results, "method", "hybrid");
  const PointResult* hybridLate = find(results, "method", "hybrid, handover 0");
  const PointResult* static2k = find(results, "to 2 kN", "static");
  const PointResult* dynamic2k = find(results, "to 2 kN", "dynamic");
  std::ostringstream t;
  t << "## The targets (issue 12, point 5)\n\n"
    << "Benchmarks, not tests. Wall times are those of this study: the runs went side by side, --jobs at a time. "
       "The targets ask for a run on 2 cores; with as many jobs as cores each run here had one, so a time marked "
       "not met here may still be met by the same run alone on two threads (methods.md has such a sitting). Each "
       "ratio is against the explicit run at the default settings to the same end, in this study.\n\n";
  if (static2k) {
    double worst = 0;
    t << "- **Static to 2 kN, CMOD at 500/1,000/1,500/2,000 N within 1 % of the reference, in under 5 s:**";
    for (int m = 0; m < 4; ++m) {
      const double e = static2k->marks[m] / ref.marks[m] - 1;
      worst = std::isfinite(e) ? std::max(worst, std::abs(e)) : INFINITY;
      t << (m ? ", " : " ") << formatWith("%+.2f %%", 100 * e);
    }
    t << "; " << formatWith("%.1f s", static2k->wall);
    if (dynamic2k)
      t << " (the explicit run to 2 kN: " << formatWith("%.1f s", dynamic2k->wall) << ", "
        << formatWith("%.1fx", dynamic2k->wall / static2k->wall) << ")";
    t << ". Accuracy " << (worst <= 0.01 ? "met" : "not met") << ", time " << (static2k->wall < 5 ? "met" : "not met")
      << ".\n";
  }
  auto toFailure = [&](const PointResult* x, const char* name) {
    if (!x) return;
    t << "- **" << name
      << " to failure, the peak within 5 % and the crack starting in the same place, in under 60 s:** "
      << "peak " << formatWith("%.0f N", x->peak) << " (" << formatWith("%+.2f %%", 100 * x->peakError)
      << "), first break " << formatWith("%.1f mm", 1e3 * x->crackStart) << " from a notch tip (reference "
      << formatWith("%.1f mm", 1e3 * ref.crackStart) << "), " << formatWith("%.1f s", x->wall);
    if (dynamic)
      t << " (the explicit run " << formatWith("%.1f s", dynamic->wall) << ": "
        << formatWith("%.2fx", dynamic->wall / x->wall) << ")";
    t << "; stopped: " << x->stop;
    if (x == fixedStatic) t << " (the static run's peak is its last balanced state)";
    t << ". Peak " << (std::abs(x->peakError) <= 0.05 ? "met" : "not met") << ", place "
      << (sameCrackStart(*x, ref, cellSize) ? "met" : "not met") << ", time " << (x->wall < 60 ? "met" : "not met")
      << ".\n";
  };
  toFailure(fixedStatic, "Static");
  toFailure(hybrid, "Hybrid (handover just before the first break, the default)");
  toFailure(hybridLate, "Hybrid (handover where static equilibrium is lost)");
  return t.str();
}

std::string adviceSection(const std::vector<PointResult>& results, double cellSize) {
  struct Best {
    double wall = INFINITY;
    std::string what;
  } cmod, peak, crack, curve;
  const PointResult& ref = results.front();
  auto worstMark = [&](const PointResult& x) {
    double w = 0;
    for (int m = 0; m < 4; ++m) {
      const double e = std::abs(x.marks[m] / ref.marks[m] - 1);
      if (!std::isfinite(e)) return std::numeric_limits<double>::infinity();  // a mark missing: not within
      w = std::max(w, e);
    }
    return w;
  };
  for (const PointResult& x : results) {
    const Point& p = *x.point;
    if (p.series == "resolution (cells)" || p.series == "reference") continue;
    const std::string name = p.series + " " + p.value;
    if (p.series == "to 2 kN") {  // no peak: answers the CMOD question only
      if (std::abs(x.cmodError) <= 0.01 && x.wall < cmod.wall) cmod = {x.wall, name};
      continue;
    }
    if (std::abs(x.cmodError) <= 0.01 && x.wall < cmod.wall) cmod = {x.wall, name};
    if (std::abs(x.peakError) <= 0.05 && x.wall < peak.wall) peak = {x.wall, name};
    if (std::abs(x.peakError) <= 0.05 && worstMark(x) <= 0.02 && x.wall < curve.wall) curve = {x.wall, name};
    if (std::abs(x.peakError) <= 0.05 && sameCrackStart(x, ref, cellSize) && x.stop.rfind("failure", 0) == 0 &&
        x.wall < crack.wall)
      crack = {x.wall, name};
  }
  auto line = [](const char* question, const char* within, const Best& b) {
    std::string l = std::string("- ") + question + ": ";
    if (b.what.empty()) return l + "no point came " + within + ";\n";
    return l + "**" + b.what + "**, the fastest " + within + " (" + formatWith("%.1f s", b.wall) + ");\n";
  };
  std::string a = "## Which to pick, from these runs\n\n";
  a += line("the CMOD at a load", "within 1 %", cmod);
  a += line("the peak load", "within 5 %", peak);
  a += line("the CMOD at 500, 1,000, 1,500 and 2,000 N within 2 % and the peak within 5 % (the default method's aim)",
            "with both", curve);
  a += line("the crack path (run to failure, the peak within 5 %, the first break within a cell of the reference's)",
            "with all three", crack);
  a += "- what no knob here changes: the model. The resolution series moves the answers more than any knob; "
       "compare runs at one resolution.\n";
  return a;
}

void writeStudyReport(const StudyReport& r) {
  const std::vector<PointResult> results = readResults(r);
  const PointResult& ref = results.front();
  // The mean cell size: sqrt(disc area / cells), the disc as the reference run built it.
  const double cellSize = ref.diameter * std::sqrt(3.14159265358979 / 4 / r.cells);
  std::ostringstream csv, table;
  csv << "series,value,cells,wall_s,cmod_2000N_m,peak_load_N,cmod_2000N_error,peak_error,first_break_to_notch_tip_m,"
         "stop_reason,command\n";
  table << "| series | value | wall (s) | CMOD at 2 kN | error | peak load | error | first break from the notch tip | "
           "command |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const PointResult& x : results) {
    const Point& p = *x.point;
    const std::string command = pointCommand(p);
    csv << csvText(p.series) << ',' << csvText(p.value) << ',' << p.cells << ',' << csvNumber(x.wall) << ','
        << csvNumber(x.cmod) << ',' << csvNumber(x.peak) << ',' << csvNumber(x.cmodError) << ','
        << csvNumber(x.peakError) << ',' << csvNumber(x.crackStart) << ',' << csvText(x.stop) << ',' << csvText(command)
        << '\n';
    auto cell = [](const char* format, double v) {
      return std::isfinite(v) ? formatWith(format, v) : std::string("-");
    };
    const std::string row = "| " + p.series + " | " + p.value + " | " + cell("%.1f", x.wall) + " | " +
                            cell("%+.4g um", x.cmod * 1e6) + " | " + cell("%+.2f %%", 100 * x.cmodError) + " | " +
                            cell("%.0f N", x.peak) + " | " + cell("%+.2f %%", 100 * x.peakError) + " | " +
                            cell("%.1f mm", 1e3 * x.crackStart) + " | `" + command + "` |\n";
    table << row;
  }
  writeFileAtomically((r.out / "study.csv").string(), csv.str());
  const std::string plotError = runPlotScript(r.pool.out, "plot_study.py", kStudyPlotScript, {r.pool.out});
  if (!plotError.empty()) std::fprintf(stderr, "dsem study: warning: no picture: %s\n", plotError.c_str());
  auto page = [&](const std::string& picture, const std::string& methodsLink) {
    std::ostringstream o;
    o << "# Speed against accuracy: the chart of methods\n\n"
      << "Generated by `" << r.command << "` on " << utcDate() << ", on a machine with "
      << std::thread::hardware_concurrency() << " cores; rerun that command to regenerate this page.\n\n"
      << "- Every point is one run of the CCNBD test to failure: beta = " << formatExact(r.beta) << " deg, " << r.cells
      << " cells unless the resolution series says otherwise, material " << r.pool.material << ".\n"
      << "- Its wall time is that of the run, the runs going side by side, --jobs of them at a time, "
         "one thread each when there are as many jobs as cores.\n"
      << "- The errors are against the reference run: explicit, strain rate 0.25 /s, time step 0.3 x the "
         "stability limit"
      << (r.rock ? ", the platens' speed ramped up over 0.5 ms" : "")
      << ", the slowest and most careful dynamic run here (CMOD at 2 kN "
      << formatWith("%+.4g um", ref.cmod * 1e6) << ", peak " << formatWith("%.0f N", ref.peak) << ", first break "
      << formatWith("%.1f mm", 1e3 * ref.crackStart) << " from a notch tip, " << formatWith("%.0f s", ref.wall)
      << ").\n"
      << "- The resolution series is a model change and is drawn against its finest member.\n";
    if (!methodsLink.empty())
      o << "- How the methods work, and where each one fails (the explicit guard against the real edge, the static "
           "increment and event limits): ["
        << methodsLink << "](" << methodsLink << ").\n";
    o << "\n![wall time against error](" << picture << ")\n\n"
      << targetsSection(results, cellSize) << "\n"
      << adviceSection(results, cellSize) << "\n## Every point\n\n"
      << table.str();
    return o.str();
  };
  writeFileAtomically((r.out / "speed-accuracy.md").string(), page("speed_accuracy.png", ""));
  if (!r.docs.empty()) {
    const fs::path docs = r.docs;
    fs::create_directories(docs / "img");
    if (plotError.empty())
      fs::copy_file(r.out / "speed_accuracy.png", docs / "img" / "speed_accuracy.png",
                    fs::copy_options::overwrite_existing);
    writeFileAtomically((docs / "speed-accuracy.md").string(), page("img/speed_accuracy.png", "methods.md"));
  }
  std::printf("study: wrote %s/study.csv, speed-accuracy.md%s%s\n", r.pool.out.c_str(),
              plotError.empty() ? " and speed_accuracy.png" : "",
              r.docs.empty() ? "" : (", and " + r.docs + "/speed-accuracy.md").c_str());
}

// The careful reference's start under the rock law: twelve wave transits
// of the 75 mm disc (2 D / sqrt(Bn / density) is about 41 us).
constexpr double kCarefulRampTime = 5e-4;  // s

// The study's points: each series at n cells, the reference first, the
// resolution series at its own sizes.
std::vector<Point> studyPoints(bool rock, int n, const std::vector<double>& resolutions) {
  std::vector<Point> points;
  // Under the rock law the command's default is the hybrid method: the
  // explicit points say so.
  auto add = [&](std::string series, std::string value, std::vector<std::string> flags, int c, double work = 1) {
    const double cost = work * std::pow(static_cast<double>(c), 1.5);
    if (rock && std::find(flags.begin(), flags.end(), "--method") == flags.end() && series != "resolution (cells)")
      flags.insert(flags.begin(), {"--method", "dynamic"});
    points.push_back({std::move(series), std::move(value), std::move(flags), c, "", cost});
  };
  // Under the rock law the reference also starts gently: its platens reach
  // full speed over kCarefulRampTime, where the default ramp of two wave
  // transits still leaves the disc ringing by about 3 % at 500 N.
  std::vector<std::string> reference{"--strain-rate", "0.25", "--dt-safety", "0.3"};
  if (rock) reference.insert(reference.end(), {"--ramp-time", formatExact(kCarefulRampTime)});
  add("reference", rock ? "0.25 /s, dt 0.3, ramp 0.5 ms" : "0.25 /s, dt 0.3", reference, n, 4 * 0.7 / 0.3);
  for (const char* r : {"4", "2", "1", "0.5", "0.25"})
    add("strain rate (/s)", r, {"--strain-rate", r}, n, 1 / std::atof(r));
  for (const char* f : {"0.3", "0.5", "0.7", "0.9"}) add("dt safety", f, {"--dt-safety", f}, n, 0.7 / std::atof(f));
  for (const char* m : {"10", "100"})
    add("density scaling", std::string("x") + m, {"--density", formatExact(2650 * std::atof(m))}, n,
        1 / std::sqrt(std::atof(m)));
  add("density scaling", "x1", {}, n);
  add("contact kernels", "planar", {}, n);
  add("contact kernels", "3d", {"--contact-kernels", "3d"}, n, 2);
  add("Cundall damping", "0", {}, n);
  add("Cundall damping", "0.2", {"--damping", "0.2"}, n);
  add("method", "dynamic", {}, n);
  if (!rock) add("method", "static", {"--method", "static"}, n, 0.05);
  add("method", "hybrid", {"--method", "hybrid"}, n, 0.7);
  if (!rock) add("method", "hybrid, handover 0", {"--method", "hybrid", "--handover-ratio", "0"}, n, 0.6);
  // The CMOD at the marks needs no run to failure: the static method's first
  // target is for a run to 2 kN, against the explicit run to the same load.
  if (!rock) add("to 2 kN", "static", {"--method", "static", "--until-load", "2kN"}, n, 0.02);
  add("to 2 kN", "dynamic", {"--until-load", "2kN"}, n, 0.45);
  for (double r : resolutions) add("resolution (cells)", formatExact(r), {}, static_cast<int>(r));
  return points;
}

// One run of dsem ccnbd per distinct point (the same settings run once), the
// costliest first so that the pool's last runs are short ones.
std::vector<PointRun> studyRuns(std::vector<Point>& points, const PoolCommandFlags& pool, double beta,
                                const fs::path& out) {
  const std::string identity = materialFingerprint(loadMaterial(pool.material));
  std::vector<PointRun> runs;
  std::map<std::string, std::size_t> byFolder;  // the same settings run once
  std::vector<double> runCost;
  for (Point& p : points) {
    p.folder = folderName(p);
    if (byFolder.count(p.folder)) continue;
    PointRun r;
    r.dir = (out / "points" / p.folder).string();
    r.args = {"ccnbd",
              "--material",
              pool.material,
              "--beta",
              formatExact(beta),
              "--particles",
              std::to_string(p.cells),
              "--quiet",
              "--no-vtk",
              "--no-pictures",
              "--out",
              r.dir};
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
  std::stable_sort(longestFirst.begin(), longestFirst.end(),
                   [&](std::size_t a, std::size_t b) { return runCost[a] > runCost[b]; });
  std::vector<PointRun> ordered;
  for (std::size_t i : longestFirst) ordered.push_back(runs[i]);
  return ordered;
}

}  // namespace

int studyCommand(const Args& argsIn) {
  PoolCommandFlags pool{"study", kDefaultMaterial, 0, {}};
  long cells = 800;
  std::vector<double> resolutions{800, 3164, 10000};
  double beta = 0;
  std::string docs;
  const auto app =
      commandApp("study speed-accuracy", "usage: dsem study speed-accuracy [flags] [-- flags for every dsem ccnbd run]",
                 kStudyAbout, kStudyFooter);
  addPoolFlags(*app, pool, "the micro-parameters");
  integerFlag(*app, "--particles", "N",
              "cells of every run but the resolution series (default " + std::to_string(cells) + ")", [&](long n) {
                checkParticlesFlag("--particles", n);
                cells = n;
              });
  textFlag(*app, "--resolutions", "LIST",
           "cells of the resolution series (default 800,3164,10000; drawn against the finest)",
           [&](const std::string& text) {
             resolutions = parseList("--resolutions", text);
             for (double r : resolutions) {
               if (r != std::floor(r)) throw UsageError("--resolutions: whole numbers, not " + formatNumber(r));
               try {
                 checkTargetCells(static_cast<long>(std::clamp(r, 0.0, 1e9)));
               } catch (const ParameterError& e) {  // "must be in [..]": "whole numbers in [..]"
                 throw UsageError("--resolutions: whole numbers " + e.rule.substr(std::string("must be ").size()));
               }
             }
           });
  quantityFlag(*app, "--beta", Quantity::Angle, "notch angle (default " + formatNumber(beta) + ")", [&](double v) {
    checkNotchAngleFlag("--beta", v);
    beta = v;
  });
  textFlag(*app, "--docs", "DIR",
           "also write the page as DIR/speed-accuracy.md, its picture as DIR/img/speed_accuracy.png\n"
           "(the repository's page: --docs docs)",
           [&](const std::string& v) { docs = v; });
  // dsem study --help: the one study's help.
  if (!argsIn.empty() && (argsIn[0] == "--help" || argsIn[0] == "-h")) {
    std::fputs(app->help().c_str(), stdout);
    return 0;
  }
  if (argsIn.empty() || argsIn[0] != "speed-accuracy")
    throw UsageError("dsem study: the one study is speed-accuracy (dsem study speed-accuracy --help)");
  const Args args = splitPassThrough(Args(argsIn.begin() + 1, argsIn.end()), pool);
  if (parseFlags(*app, args, "dsem study speed-accuracy --help; flags for the runs go after --")) return 0;
  const int n = static_cast<int>(cells);
  // Under the rock law runs default to the hybrid method, and the static
  // method and the hybrid's late handover are refused (it softens): the
  // method series is explicit against hybrid.
  const bool rock = isRockLawMaterial(pool.material);
  std::vector<Point> points = studyPoints(rock, n, resolutions);

  const fs::path out = pool.out;
  const auto lock = lockOutputFolder(out.string());
  fs::create_directories(out / "points");
  const std::vector<PointRun> ordered = studyRuns(points, pool, beta, out);
  PointPoolOptions options;
  options.jobs = pool.jobs;
  options.what = "runs";
  options.who = "study";
  const PointPoolResult result = runPointPool(ordered, options);
  if (result.interrupted) {
    std::printf("study: interrupted; run the same command again to go on\n");
    return 130;
  }

  StudyReport report{points, out, pool, n, beta, docs, commandLine(argsIn), rock};
  writeStudyReport(report);
  return result.failed > 0 ? 1 : 0;
}

}  // namespace dsem::cli
