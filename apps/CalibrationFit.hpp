#pragma once
// The fit of `dsem calibrate`: the CMOD at the calibration load, mapped on a
// grid of Kn/Knr x Bt/Btr at each notch angle, is interpolated bilinearly in
// (log Kn/Knr, log Bt/Btr, log |CMOD|), and the point that minimises the summed squared
// relative errors against the targets of all angles together is found by a
// scan of the grid box and a local refinement.
#include <vector>

namespace dsem::cli {

struct CmodMap {
  std::vector<double> knRatios, btRatios;  // ascending, > 0
  // cmod[i][j] at knRatios[i], btRatios[j]; NaN where the point has no value.
  std::vector<std::vector<double>> cmod;
  // Bilinear in the logs of the ratios (and in log |CMOD| where a cell's
  // corners share a sign), clamped to the box; NaN if a corner is NaN.
  double at(double knRatio, double btRatio) const;
};

struct CalibrationTarget {
  double beta = 0;  // deg
  double cmod = 0;  // m, signed (+ opening)
};

struct CalibrationFit {
  double knRatio = 0, btRatio = 0;
  double misfit = 0;              // sum over targets of ((cmod - target) / target)^2
  std::vector<double> predicted;  // the map's CMOD at the fit, per target
  bool onBoundary = false;        // the minimum lies on the edge of the grid box: not bracketed
};

// maps[k] belongs to targets[k]. Throws std::invalid_argument when the sizes
// disagree or a grid has fewer than 2 values of a ratio.
CalibrationFit fitCalibration(const std::vector<CmodMap>& maps, const std::vector<CalibrationTarget>& targets);

}  // namespace dsem::cli
