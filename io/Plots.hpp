#pragma once
// Pictures of a run, drawn by matplotlib (Debian's python3-matplotlib, run with
// /usr/bin/python3 or $DSEM_PYTHON) from the CSV files the run wrote:
//  - load_cmod.png: load against CMOD, and load against platen displacement with
//    the broken-bond counts, peak and the 2 kN point marked;
//  - cracks.png: the disc outline, the notch and every broken bond, coloured by
//    mode (I tensile, II shear) and shaded by the step it broke at.
// Each picture is written to a temporary name and renamed, like every output.
// Plotting is a convenience on top of the numbers: when Python or matplotlib is
// missing, or the script fails, the reason is returned and the run goes on.
#include <string>
#include <vector>

namespace dsem {

struct PlotGeometry {
  double diameter = 0, notchWidth = 0, notchHalfLength = 0, notchAngleDeg = 0;
  bool notch = true;
  bool lateralGauge = false;  // no notch: the history's gauge column is the lateral extension
  double markLoad = 2000;     // N, the load whose CMOD is marked
};

// Returns "" on success, otherwise why the pictures were not drawn.
std::string drawRunPlots(const std::string& dir, const PlotGeometry& geometry, const std::string& title);

// Writes `script` to DIR/scriptName and runs it with matplotlib's Python and
// these arguments; "" on success, otherwise why it failed (its stderr is kept
// in DIR/scriptName.log). For the pictures of dsem calibrate and sweep.
std::string runPlotScript(const std::string& dir, const std::string& scriptName, const std::string& script,
                          const std::vector<std::string>& args);

}  // namespace dsem
