// `dsem calibrate`: the paper's calibration (Section 3.1, Fig. 13) as a command.
// The CMOD at 2 kN is mapped over a grid of Kn/Knr x Bt/Btr at two notch
// angles, all else fixed; the map is fitted to the laboratory's CMOD at both
// angles together, and the fit is confirmed by full-size runs (and, where the
// full size differs from the map's specimen, the targets are corrected by that
// difference and the fit repeated: --refine).
#include "apps/CalibrationFit.hpp"
#include "apps/Commands.hpp"
#include "apps/Flags.hpp"
#include "apps/MaterialFiles.hpp"
#include "apps/OutputFolder.hpp"
#include "apps/PointRuns.hpp"
#include "apps/Units.hpp"
#include "io/Plots.hpp"
#include "io/RunOutput.hpp"
#include "scene/Format.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace dsem::cli {

namespace fs = std::filesystem;

namespace {

using Json = nlohmann::ordered_json;

// A number, or null where there is none (NaN: a run that did not get there).
Json jsonOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

// Table 2 of the paper: the reference values the ratios are taken against.
constexpr double kKnReference = 1e7;    // Knr, N/m
constexpr double kKtReference = 1e7;    // Ktr, N/m
constexpr double kBtReference = 100e9;  // Btr, Pa

const char* kCalibrateAbout =
    "Maps the CMOD at 2 kN over a grid of Kn/Knr x Bt/Btr (Knr = 1e7 N/m, Btr = 100 GPa, the\n"
    "paper's Table 2) at each notch angle, all other inputs from the material; fits both angles\n"
    "together (least squares in relative error) and confirms the fit with full-size runs.\n"
    "Each grid point is its own dsem ccnbd run in DIR/points/; a rerun skips finished points and\n"
    "resumes interrupted ones, so a calibration survives Ctrl-C and crashes.";

const char* kCalibrateFooter =
    "Writes DIR/calibration.csv (one row per grid point), DIR/calibration_beta<B>.png (paper Fig. 13),\n"
    "DIR/fit.json and DIR/calibrated.material (the material with the fitted Kn, Kt and Bt).";

std::string listText(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ",") + formatNumber(x);
  return s;
}

struct CalibrateSettings {
  PoolCommandFlags pool{"calibration", kDefaultMaterial, 0, {}};
  std::vector<double> knRatios{0.5, 1, 2, 4, 8}, btRatios{0.03, 0.1, 0.3, 1, 3};
  std::vector<CalibrationTarget> targets;
  bool ktFixed = false;
  long particles = 800, confirmParticles = 0;
  int refine = 1;
  bool quiet = false, includeDamaged = false;
};

std::string pointName(double beta, double kn, double bt) {
  // Appended piece by piece: `"b" + std::string` trips GCC 12's false -Wrestrict (GCC PR 105329).
  std::string name = "b";
  name += formatExact(beta);
  name += "_kn";
  name += formatExact(kn);
  name += "_bt";
  name += formatExact(bt);
  return name;
}

std::vector<std::string> runArgs(const CalibrateSettings& s, double beta, double kn, double bt, long particles,
                                 const std::string& dir) {
  std::vector<std::string> a = {"ccnbd",
                                "--material",
                                s.pool.material,
                                "--beta",
                                formatExact(beta),
                                "--kn",
                                formatExact(kn * kKnReference),
                                "--bt",
                                formatExact(bt * kBtReference)};
  if (!s.ktFixed) a.insert(a.end(), {"--kt", formatExact(kn * kKtReference)});
  if (particles > 0) a.insert(a.end(), {"--particles", std::to_string(particles)});
  a.insert(a.end(), {"--until-load", "2000", "--no-vtk", "--no-pictures", "--quiet", "--out", dir});
  a.insert(a.end(), s.pool.passThrough.begin(), s.pool.passThrough.end());
  return a;
}

const char* kCalibratePlotScript = R"PY(
import csv, json, math, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
d = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(d, "calibration.csv"))))
fit = json.load(open(os.path.join(d, "fit.json")))
for t in fit["targets"]:
    beta = t["beta_deg"]
    sel = [r for r in rows if float(r["beta_deg"]) == beta and r["cmod_2000N_m"]]
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    bts = sorted(set(float(r["bt_ratio"]) for r in sel))
    for bt in bts:
        pts = sorted((float(r["kn_ratio"]), float(r["cmod_2000N_m"]) * 1e6, r["load_at_first_break_N"] != "")
                     for r in sel if float(r["bt_ratio"]) == bt)
        line, = ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", ms=4, label="Bt/Btr = %g" % bt)
        # Hollow: a bond broke before 2 kN (left out of the fit).
        dmg = [p for p in pts if p[2]]
        if dmg:
            ax.plot([p[0] for p in dmg], [p[1] for p in dmg], "o", ms=8, mfc="white", color=line.get_color())
    c = t["cmod_m"] * 1e6
    ax.axhspan(c * 0.9, c * 1.1, color="tab:red", alpha=0.15, label="target %+g um +-10 %%" % c)
    ax.axhline(c, color="tab:red", lw=0.8)
    f = fit["fit"]
    ax.plot([f["kn_ratio"]], [t["map_cmod_m"] * 1e6], "*", ms=14, color="k",
            label="fit: Kn/Knr = %.3g, Bt/Btr = %.3g" % (f["kn_ratio"], f["bt_ratio"]))
    if t.get("full_size_cmod_m") is not None:
        ax.plot([f["kn_ratio"]], [t["full_size_cmod_m"] * 1e6], "D", ms=8, color="tab:purple",
                label="full-size run at the fit: %+.3g um" % (t["full_size_cmod_m"] * 1e6))
    ax.set_xscale("log")
    ax.set_xlabel("Kn / Knr  (Knr = 1e7 N/m)")
    ax.set_ylabel("CMOD at 2 kN (um, + opening)")
    ax.set_title("CMOD at 2 kN, beta = %g deg (%s cells; paper Fig. 13)\nhollow: a bond broke before 2 kN (not fitted)"
                 % (beta, fit["map_particles"]), fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    fig.tight_layout()
    name = "calibration_beta%g.png" % beta
    fig.savefig(os.path.join(d, name + ".tmp.png"), dpi=130)
    os.replace(os.path.join(d, name + ".tmp.png"), os.path.join(d, name))
)PY";

// The material a command line names (the last --material before `--`), or the default.
std::string materialNamed(const Args& args) {
  const Args before(args.begin(), std::find(args.begin(), args.end(), "--"));
  std::string name;
  std::size_t words = 0;
  expandMaterial(before, name, words);  // the commands' own reading of --material
  return name;
}

// Declares the grid calibration's flags, storing into `s`.
void declareGridFlags(CLI::App& app, CalibrateSettings& s) {
  addPoolFlags(app, s.pool, "the inputs held fixed");
  auto ratios = [&](const char* name, const char* what, std::vector<double>& target) {
    textFlag(app, name, "LIST", std::string(what) + " values (default " + listText(target) + ")",
             [name, &target](const std::string& text) {
               const std::string flag = name;
               auto list = parseList(flag, text);
               for (double v : list)
                 if (!(v > 0)) throw UsageError(flag + ": ratios must be > 0");
               std::sort(list.begin(), list.end());
               if (list.size() < 2) throw UsageError(flag + " needs at least 2 values");
               target = list;
             });
  };
  ratios("--kn-ratios", "Kn/Knr", s.knRatios);
  ratios("--bt-ratios", "Bt/Btr", s.btRatios);
  // Every --target given counts (each one an angle).
  app.add_option("--target",
                  "a target, e.g. \"0:5um\"; repeat for each angle\n"
                  "(default the paper's Table 3: 0:5um and 70:-9um)")
      ->type_name("BETA:CMOD")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->each([&s](const std::string& t) {
        const auto colon = t.find(':');
        if (colon == std::string::npos) throw UsageError("--target must be BETA:CMOD, such as 0:5um, not '" + t + "'");
        CalibrationTarget target;
        target.beta = parseQuantity("--target", t.substr(0, colon), Quantity::Angle);
        target.cmod = parseQuantity("--target", t.substr(colon + 1), Quantity::Length);
        if (target.cmod == 0) throw UsageError("--target: a CMOD of zero has no relative error");
        s.targets.push_back(target);
      });
  switchFlag(app, "--kt-fixed", "keep the material's Kt (default: Kt/Ktr follows Kn/Knr)", [&] { s.ktFixed = true; });
  auto cells = [&](const char* name, const std::string& help, long& target) {
    integerFlag(app, name, "N", help, [name, &target](long n) {
      checkParticlesFlag(name, n);
      target = n;
    });
  };
  cells("--particles",
        "cells of the map's specimen (default " + std::to_string(s.particles) +
            "; the confirmation\nruns use the material's full-size default unless --confirm-particles)",
        s.particles);
  cells("--confirm-particles", "cells of the confirmation runs (default: dsem ccnbd's default)", s.confirmParticles);
  integerFlag(app, "--refine", "N",
              "confirmation rounds (default " + std::to_string(s.refine) +
                  "; 0: none): after each but the last, the\ntargets are corrected by the full-size/map ratio at the "
                  "fit and the\nfit repeated",
              [&](long n) {
                if (n < 0 || n > 10) throw UsageError("--refine must be in [0, 10]");
                s.refine = static_cast<int>(n);
              });
  switchFlag(app, "--include-damaged",
             "fit also the grid points where a bond broke before 2 kN (default:\nleft out, the CMOD is read before "
             "damage)",
             [&] { s.includeDamaged = true; });
  switchFlag(app, "--quiet", "only the progress lines and the result", [&] { s.quiet = true; });
}

// calibration.csv, one row per grid point, and the maps the fit reads (a
// point damaged before 2 kN left out unless --include-damaged).
std::vector<CmodMap> tabulateGrid(const CalibrateSettings& s, const fs::path& out, const std::vector<PointRun>& points,
                                  const PointPoolResult& mapped) {
  // The table, and the maps it makes.
  std::ostringstream csv;
  csv << "kn_ratio,bt_ratio,beta_deg,kn_N_per_m,kt_N_per_m,bt_Pa,particles,cmod_500N_m,cmod_1000N_m,cmod_1500N_m,"
         "cmod_2000N_m,cmod_per_load_before_first_break_m_per_N,load_at_first_break_N,steps,wall_s,stop_reason,"
         "folder\n";
  std::vector<CmodMap> maps(s.targets.size());
  std::size_t k = 0;
  int excluded = 0;
  for (std::size_t ti = 0; ti < s.targets.size(); ++ti) {
    maps[ti].knRatios = s.knRatios;
    maps[ti].btRatios = s.btRatios;
    maps[ti].cmod.assign(s.knRatios.size(), std::vector<double>(s.btRatios.size(), NAN));
    for (std::size_t i = 0; i < s.knRatios.size(); ++i)
      for (std::size_t j = 0; j < s.btRatios.size(); ++j, ++k) {
        const auto sum = readSummary((fs::path(points[k].dir) / "summary.json").string());
        const double c2 = pointFinished(points[k]) ? summaryNumber(sum, "cmod_at_2000N_m") : NAN;
        // The laboratory's CMOD is read "well before failure": a point where a
        // bond broke before the calibration load is not elastic, and is left out
        // of the fit (it stays in the table).
        const bool damaged = std::isfinite(summaryNumber(sum, "load_at_first_break_N"));
        maps[ti].cmod[i][j] = damaged && !s.includeDamaged ? NAN : c2;
        excluded += damaged && !s.includeDamaged && std::isfinite(c2) ? 1 : 0;
        csv << csvNumber(s.knRatios[i]) << ',' << csvNumber(s.btRatios[j]) << ',' << csvNumber(s.targets[ti].beta)
            << ',' << csvNumber(summaryNumber(sum, "kn_N_per_m")) << ',' << csvNumber(summaryNumber(sum, "kt_N_per_m"))
            << ',' << csvNumber(summaryNumber(sum, "bt_Pa")) << ',' << csvNumber(summaryNumber(sum, "particles")) << ','
            << csvNumber(summaryNumber(sum, "cmod_at_500N_m")) << ','
            << csvNumber(summaryNumber(sum, "cmod_at_1000N_m")) << ','
            << csvNumber(summaryNumber(sum, "cmod_at_1500N_m")) << ',' << csvNumber(c2) << ','
            << csvNumber(summaryNumber(sum, "cmod_per_load_before_damage_m_per_N")) << ','
            << csvNumber(summaryNumber(sum, "load_at_first_break_N")) << ',' << csvNumber(summaryNumber(sum, "steps"))
            << ',' << csvNumber(summaryNumber(sum, "wall_s")) << ','
            << (sum.count("stop_reason") ? sum.at("stop_reason") : "not run") << ','
            << fs::relative(points[k].dir, out).string() << '\n';
      }
  }
  writeFileAtomically((out / "calibration.csv").string(), csv.str());
  if (excluded > 0)
    std::printf(
        "calibrate: %d grid point(s) broke a bond before 2 kN and are left out of the fit "
        "(--include-damaged keeps them)\n",
        excluded);
  if (mapped.failed > 0)
    std::printf("calibrate: %d grid point(s) failed; the fit uses the others (cells next to them are left out)\n",
                mapped.failed);

  return maps;
}

struct Confirmed {
  CalibrationFit fit;
  std::vector<CalibrationTarget> aims;
  std::vector<double> fullSize;
  Json rounds = Json::array();
  bool interrupted = false;
};

// Fits, confirms at full size, then (--refine) corrects the targets by the
// full-size/map ratio and fits again.
Confirmed fitAndConfirm(const CalibrateSettings& s, const fs::path& out, const std::vector<CmodMap>& maps,
                        const std::string& identity, PointPoolOptions pool) {
  Confirmed c;
  std::vector<CalibrationTarget>& aims = c.aims;
  aims = s.targets;
  CalibrationFit& fit = c.fit;
  fit = fitCalibration(maps, aims);
  std::vector<double>& fullSize = c.fullSize;
  fullSize.assign(s.targets.size(), NAN);
  Json& rounds = c.rounds;
  for (int round = 1; round <= s.refine; ++round) {
    std::printf("calibrate: fit %d: Kn/Knr = %.4g, Bt/Btr = %.4g (Kn = %.4g N/m, Bt = %.4g GPa), map misfit %.2g%s\n",
                round, fit.knRatio, fit.btRatio, fit.knRatio * kKnReference, fit.btRatio * kBtReference * 1e-9,
                std::sqrt(fit.misfit), fit.onBoundary ? " — ON THE GRID'S EDGE: widen the grid" : "");
    std::vector<PointRun> confirm;
    for (const auto& t : s.targets) {
      PointRun p;
      p.dir = (out / "confirm" / ("round" + std::to_string(round) + "_b" + formatExact(t.beta))).string();
      p.args = runArgs(s, t.beta, fit.knRatio, fit.btRatio, s.confirmParticles, p.dir);
      p.label = "confirmation " + std::to_string(round) + ", beta " + formatExact(t.beta);
      p.identity = identity;
      confirm.push_back(p);
    }
    pool.what = "confirmation runs";
    const PointPoolResult confirmed = runPointPool(confirm, pool);
    if (confirmed.interrupted) {
      c.interrupted = true;
      return c;
    }
    bool allClose = true;
    Json line{{"round", round}, {"kn_ratio", jsonOrNull(fit.knRatio)}, {"bt_ratio", jsonOrNull(fit.btRatio)}};
    Json runs = Json::array();
    for (std::size_t ti = 0; ti < s.targets.size(); ++ti) {
      const auto sum = readSummary((fs::path(confirm[ti].dir) / "summary.json").string());
      fullSize[ti] = summaryNumber(sum, "cmod_at_2000N_m");
      const double err = (fullSize[ti] - s.targets[ti].cmod) / s.targets[ti].cmod;
      if (std::isfinite(fullSize[ti]))
        std::printf(
            "calibrate:   beta %g: full size (%s cells) CMOD at 2 kN %+.4g um, target %+.4g um (%+.1f %%); the "
            "map said %+.4g um (full size / map %.4f)\n",
            s.targets[ti].beta, sum.count("particles") ? sum.at("particles").c_str() : "?", fullSize[ti] * 1e6,
            s.targets[ti].cmod * 1e6, 100 * err, fit.predicted[ti] * 1e6, fullSize[ti] / fit.predicted[ti]);
      else
        std::printf("calibrate:   beta %g: the full-size run did not reach 2 kN (%s, peak %.0f N)\n",
                    s.targets[ti].beta, sum.count("stop_reason") ? sum.at("stop_reason").c_str() : "no result",
                    summaryNumber(sum, "peak_load_N"));
      allClose = allClose && std::abs(err) < 0.03;
      runs.push_back(Json{{"beta_deg", s.targets[ti].beta},
                          {"map_cmod_m", jsonOrNull(fit.predicted[ti])},
                          {"full_size_cmod_m", jsonOrNull(fullSize[ti])}});
    }
    line["runs"] = runs;
    rounds.push_back(line);
    if (allClose || round == s.refine) break;
    // The map's specimen differs from the full size by about this ratio at the
    // fit: aim the map at target / ratio, so that the full size lands on target.
    for (std::size_t ti = 0; ti < s.targets.size(); ++ti)
      if (std::isfinite(fullSize[ti]) && fullSize[ti] / fit.predicted[ti] > 0)
        aims[ti].cmod = s.targets[ti].cmod * fit.predicted[ti] / fullSize[ti];
    fit = fitCalibration(maps, aims);
  }
  if (s.refine == 0)
    std::printf("calibrate: fit: Kn/Knr = %.4g, Bt/Btr = %.4g (Kn = %.4g N/m, Bt = %.4g GPa), map misfit %.2g%s\n",
                fit.knRatio, fit.btRatio, fit.knRatio * kKnReference, fit.btRatio * kBtReference * 1e-9,
                std::sqrt(fit.misfit), fit.onBoundary ? " — ON THE GRID'S EDGE: widen the grid" : "");

  return c;
}

// fit.json and calibrated.material.
void writeGridFit(const CalibrateSettings& s, const fs::path& out, const Confirmed& c) {
  const CalibrationFit& fit = c.fit;
  const std::vector<CalibrationTarget>& aims = c.aims;
  const std::vector<double>& fullSize = c.fullSize;
  const Json& rounds = c.rounds;
  Json targets = Json::array();
  for (std::size_t ti = 0; ti < s.targets.size(); ++ti)
    targets.push_back(Json{{"beta_deg", s.targets[ti].beta},
                           {"cmod_m", s.targets[ti].cmod},
                           {"map_aim_m", jsonOrNull(aims[ti].cmod)},
                           {"map_cmod_m", jsonOrNull(fit.predicted[ti])},
                           {"full_size_cmod_m", jsonOrNull(fullSize[ti])}});
  const Json json{{"material", s.pool.material},
                  {"map_particles", s.particles},
                  {"kn_reference_N_per_m", kKnReference},
                  {"bt_reference_Pa", kBtReference},
                  {"fit",
                   {{"kn_ratio", jsonOrNull(fit.knRatio)},
                    {"bt_ratio", jsonOrNull(fit.btRatio)},
                    {"kn_N_per_m", jsonOrNull(fit.knRatio * kKnReference)},
                    {"kt_N_per_m", s.ktFixed ? Json(nullptr) : jsonOrNull(fit.knRatio * kKtReference)},
                    {"bt_Pa", jsonOrNull(fit.btRatio * kBtReference)},
                    {"map_rms_relative_error", jsonOrNull(std::sqrt(fit.misfit / static_cast<double>(s.targets.size())))},
                    {"on_grid_edge", fit.onBoundary}}},
                  {"targets", targets},
                  {"rounds", rounds}};
  writeFileAtomically((out / "fit.json").string(), json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");

  // The fitted material, ready for --material FILE.
  {
    MaterialSet base = loadMaterial(s.pool.material);
    std::ostringstream m;
    m << "# Written by dsem calibrate from the material '" << s.pool.material << "' with Kn, Kt and Bt fitted\n"
      << "# to the CMOD at 2 kN (targets";
    for (const auto& t : s.targets) m << " beta " << t.beta << ": " << t.cmod * 1e6 << " um";
    m << "). See fit.json.\n";
    for (auto [key, value] : base.values) {
      if (key == "kn") value = csvNumber(fit.knRatio * kKnReference) + "N/m";
      if (key == "kt" && !s.ktFixed) value = csvNumber(fit.knRatio * kKtReference) + "N/m";
      if (key == "bt") value = csvNumber(fit.btRatio * kBtReference) + "Pa";
      m << key << " = " << value << "\n";
    }
    writeFileAtomically((out / "calibrated.material").string(), m.str());
  }
}

}  // namespace

int calibrateCommand(const Args& argsIn) {
  // The rock law's figures are fitted by their own search; the grid below is the paper's.
  if (isRockLawMaterial(materialNamed(argsIn))) return rockCalibrateCommand(argsIn);
  CalibrateSettings s;
  const Args args = splitPassThrough(argsIn, s.pool);
  const auto app =
      commandApp("calibrate", "usage: dsem calibrate [flags] [-- flags for every dsem ccnbd run]", kCalibrateAbout, kCalibrateFooter);
  declareGridFlags(*app, s);
  if (parseFlags(*app, args, "dsem calibrate --help; flags for the runs go after --")) return 0;
  if (s.targets.empty()) s.targets = {{0, 5e-6}, {70, -9e-6}};  // the paper's Table 3
  // The values the runs take from the material: all but the fitted ones, which
  // every point sets itself (so a calibrated material, used as the base of the
  // same calibration, finds its own map finished).
  MaterialSet held = loadMaterial(s.pool.material);
  std::erase_if(held.values, [&](const auto& kv) {
    return kv.first == "kn" || kv.first == "bt" || (kv.first == "kt" && !s.ktFixed);
  });
  held.name = "held fixed";
  const std::string identity = materialFingerprint(held);

  const fs::path out = s.pool.out;
  const auto lock = lockOutputFolder(out.string());
  fs::create_directories(out / "points");
  std::vector<PointRun> points;
  for (const auto& t : s.targets)
    for (double kn : s.knRatios)
      for (double bt : s.btRatios) {
        PointRun p;
        p.dir = (out / "points" / pointName(t.beta, kn, bt)).string();
        p.args = runArgs(s, t.beta, kn, bt, s.particles, p.dir);
        p.label = "beta " + formatExact(t.beta) + ", Kn/Knr " + formatExact(kn) + ", Bt/Btr " + formatExact(bt);
        p.identity = identity;
        points.push_back(p);
      }
  PointPoolOptions pool;
  pool.jobs = s.pool.jobs;
  pool.what = "grid points";
  pool.who = "calibrate";
  const PointPoolResult mapped = runPointPool(points, pool);
  if (mapped.interrupted) {
    std::printf("calibrate: interrupted; run the same command again to go on\n");
    return 130;
  }

  const std::vector<CmodMap> maps = tabulateGrid(s, out, points, mapped);

  const Confirmed c = fitAndConfirm(s, out, maps, identity, pool);
  if (c.interrupted) {
    std::printf("calibrate: interrupted; run the same command again to go on\n");
    return 130;
  }
  writeGridFit(s, out, c);
  const std::string plotError = runPlotScript(s.pool.out, "plot_calibration.py", kCalibratePlotScript, {s.pool.out});
  if (!plotError.empty()) std::fprintf(stderr, "dsem calibrate: warning: no pictures: %s\n", plotError.c_str());
  std::printf("calibrate: wrote %s/calibration.csv, fit.json, calibrated.material%s\n", s.pool.out.c_str(),
              plotError.empty() ? " and calibration_beta<B>.png" : "");
  return mapped.failed > 0 ? 1 : 0;
}

}  // namespace dsem::cli
