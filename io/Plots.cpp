#include "io/Plots.hpp"

#include <sys/wait.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace dsem {
namespace {

// Reads the two CSVs with the csv module only (no numpy-specific parsing), so a
// short or empty file draws an empty picture instead of failing.
const char* kRunPlotScript = R"PY(
import csv, math, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.patches import Circle, Polygon

d, D, w, a, beta, notch, mark, title = sys.argv[1], *map(float, sys.argv[2:6]), sys.argv[6] == "1", float(sys.argv[7]), sys.argv[8]
lateral = sys.argv[6] == "L"

def rows(name):
    with open(os.path.join(d, name), newline="") as f:
        return list(csv.DictReader(f))

def save(fig, name):
    tmp = os.path.join(d, name + ".tmp.png")
    fig.savefig(tmp, dpi=130)
    os.replace(tmp, os.path.join(d, name))

h = rows("history.csv")
load = [float(r["load_N"]) / 1e3 for r in h]
gauge = "lateral_extension_m" if h and "lateral_extension_m" in h[0] else "cmod_m"  # earlier files: cmod_m
cmod = [float(r[gauge]) * 1e6 for r in h]
disp = [float(r["platen_disp_m"]) * 1e6 for r in h]
m1 = [int(r["broken_mode1"]) for r in h]
m2 = [int(r["broken_mode2"]) for r in h]

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.4))
if notch:
    ax1.plot(cmod, load, color="tab:blue", lw=1.2)
    ax1.set_xlabel("CMOD (um, + opening)")
    ax1.axvline(0, color="0.7", lw=0.6)
    for i in range(1, len(load)):
        if load[i - 1] * 1e3 < mark <= load[i] * 1e3:
            f = (mark / 1e3 - load[i - 1]) / (load[i] - load[i - 1])
            c = cmod[i - 1] + f * (cmod[i] - cmod[i - 1])
            ax1.plot([c], [mark / 1e3], "o", color="tab:red")
            ax1.annotate(" %.3g um at %.0f N" % (c, mark), (c, mark / 1e3), color="tab:red")
            break
elif lateral:
    ax1.plot(cmod, load, color="tab:blue", lw=1.2)
    ax1.set_xlabel("lateral extension of the diameter across the load (um)")
else:
    ax1.text(0.5, 0.5, "no notch: no CMOD", ha="center", transform=ax1.transAxes)
ax1.set_ylabel("load (kN)")
ax1.set_title("load - lateral extension" if lateral else "load - CMOD")
ax1.grid(alpha=0.3)
ax2.plot(disp, load, color="tab:blue", lw=1.2, label="load")
if load:
    k = max(range(len(load)), key=lambda i: load[i])
    ax2.plot([disp[k]], [load[k]], "v", color="tab:red")
    ax2.annotate(" peak %.0f N" % (load[k] * 1e3), (disp[k], load[k]), color="tab:red")
ax2.set_xlabel("platen displacement (um)")
ax2.set_ylabel("load (kN)")
ax2.grid(alpha=0.3)
ax3 = ax2.twinx()
ax3.plot(disp, m1, color="tab:orange", lw=1, label="broken, mode I")
ax3.plot(disp, m2, color="tab:green", lw=1, label="broken, mode II")
ax3.set_ylabel("broken bonds")
ax3.legend(loc="upper left", fontsize=8)
ax2.set_title("load and damage - platen displacement")
fig.suptitle(title)
fig.tight_layout()
save(fig, "load_cmod.png")

c = rows("cracks.csv")
fig, ax = plt.subplots(figsize=(6.2, 6))
R = D / 2 * 1e3
ax.add_patch(Circle((0, 0), R, fill=False, color="0.3"))
if notch:
    b = math.radians(beta)
    ax_ = (-math.sin(b), math.cos(b))   # notch axis: +y rotated by beta
    nx = (ax_[1], -ax_[0])              # notch normal
    A, W = a * 1e3, w * 1e3 / 2
    pts = [(s * A * ax_[0] + t * W * nx[0], s * A * ax_[1] + t * W * nx[1]) for s, t in ((1, 1), (1, -1), (-1, -1), (-1, 1))]
    ax.add_patch(Polygon(pts, closed=True, color="0.5"))
for mode, cmap, lab in (("I", "Oranges", "mode I (tensile)"), ("II", "Greens", "mode II (shear or compression)")):
    sel = [r for r in c if r["mode"] == mode]
    if sel:
        ax.scatter([float(r["x_m"]) * 1e3 for r in sel], [float(r["y_m"]) * 1e3 for r in sel], s=6,
                   c=[int(r["step"]) for r in sel], cmap=cmap, vmin=-0.3 * max(int(r["step"]) for r in c),
                   label="%s: %d" % (lab, len(sel)))
ax.set_xlim(-R * 1.05, R * 1.05)
ax.set_ylim(-R * 1.05, R * 1.05)
ax.set_aspect("equal")
ax.set_xlabel("x (mm)")
ax.set_ylabel("y (mm), loading axis")
ax.set_title("broken bonds (darker = later)\n" + title, fontsize=9)
if c:
    ax.legend(loc="lower right", fontsize=8)
fig.tight_layout()
save(fig, "cracks.png")
)PY";

std::string python() {
  if (const char* p = std::getenv("DSEM_PYTHON"); p && *p) return p;
  if (std::filesystem::exists("/usr/bin/python3")) return "/usr/bin/python3";
  return "python3";
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string runPlotScript(const std::string& dir, const std::string& scriptName, const std::string& script,
                          const std::vector<std::string>& args) {
  const std::string path = (std::filesystem::path(dir) / scriptName).string();
  {
    std::ofstream f(path);
    f << script;
    if (!f) return "cannot write " + path;
  }
  const std::string log = (std::filesystem::path(dir) / (scriptName + ".log")).string();
  std::ostringstream cmd;
  cmd << quote(python()) << ' ' << quote(path);
  for (const auto& a : args) cmd << ' ' << quote(a);
  cmd << " 2>" << quote(log);
  const int status = std::system(cmd.str().c_str());
  if (status == 0) {
    std::filesystem::remove(log);
    return "";
  }
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return "the plotting script failed (" + (last.empty() ? "exit " + std::to_string(WEXITSTATUS(status)) : last) +
         "; see " + log + ")";
}

std::string drawRunPlots(const std::string& dir, const PlotGeometry& g, const std::string& title) {
  auto number = [](double v) {
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
  };
  return runPlotScript(
      dir, "plot_run.py", kRunPlotScript,
      {dir, number(g.diameter), number(g.notchWidth), number(g.notchHalfLength), number(g.notchAngleDeg),
       g.notch          ? "1"
       : g.lateralGauge ? "L"
                        : "0",
       number(g.markLoad), title});
}

}  // namespace dsem
