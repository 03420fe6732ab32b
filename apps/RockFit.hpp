#pragma once
// The fit of `dsem calibrate` under the rock law: named figures of the rock
// (targets: a value or a range, each with a weight) against the figures the
// runs give, and a derivative-free search over the micro-parameters by NLopt
// (Debian libnlopt-dev), in the logarithm of each parameter so that a step
// means the same fraction of every one.
//
// The misfit is sum_i w_i r_i^2, r_i the target's relative miss (residual()).
// A figure a run did not give (NaN: the disc did not fail, a run crashed)
// counts as a miss of kMissingFigureResidual, so the search turns away from it.
#include <functional>
#include <string>
#include <vector>

namespace dsem::cli {

inline constexpr double kMissingFigureResidual = 2.0;

// What a target names, and where its figure comes from.
enum class FigureKind {
  YoungsModulus,         // "E": dsem ucs, the tangent modulus at 50 % of the peak (ISRM)
  PoissonRatio,          // "nu": dsem ucs, from the axial and lateral gauges
  Ucs,                   // "ucs": dsem ucs, the peak stress
  Bts,                   // "bts": dsem brazilian, 2 P / (pi D B)
  BrazilianModulus,      // "E-brazilian": dsem brazilian, from the lateral extension
  CcnbdPeak,             // "peak@BETA": dsem ccnbd at notch angle BETA, the peak load
  CcnbdCmod              // "cmod@BETA": dsem ccnbd at BETA, the CMOD at 2 kN (signed, + opening)
};

struct FitTarget {
  std::string key;  // as written: "E", "nu", "ucs", "bts", "E-brazilian", "peak@0", "cmod@70"
  FigureKind kind = FigureKind::YoungsModulus;
  double beta = 0;            // deg, for the CCNBD figures
  double low = 0, high = 0;   // SI; low == high for a value
  double weight = 1;
  // 0 inside [low, high]; outside, the distance to the nearer end over the
  // magnitude of the middle of the range (of the value, for a value).
  double residual(double figure) const;
  bool met(double figure) const;  // inside the range; within 1 % for a value
};

// "E=19GPa..25GPa", "nu=0.22..0.26", "peak@0=5kN", "cmod@70=-9um" (each bound
// in the unit of its kind; a bare lower bound takes the upper bound's unit).
// Throws UsageError naming `flag` and what is wrong.
FitTarget parseFitTarget(const std::string& flag, const std::string& text);
// The paper's Table 1 (E 19-25 GPa, nu 0.22-0.26, UCS 97-205 MPa, BTS 8-15 MPa)
// and its experiments (the CCNBD peak "approximately 5 kN" at beta = 0, read as
// 4.5-5.5 kN; the CMOD at 2 kN of Table 3: +5 um at beta = 0, -9 um at 70),
// each of weight 1.
std::vector<FitTarget> defaultRockTargets();
// A targets file: {"targets": [{"key": "E", "min": "19GPa", "max": "25GPa",
// "weight": 1}, {"key": "cmod@70", "value": "-9um"}]}; numbers or unit texts.
// Throws UsageError naming the file and what is wrong.
std::vector<FitTarget> readFitTargets(const std::string& path);

// sum w r^2 over the targets; figures[k] belongs to targets[k].
double targetMisfit(const std::vector<FitTarget>& targets, const std::vector<double>& figures);

// A micro-parameter the search moves, within [lower, upper] (all > 0, SI or degrees).
struct FitParameter {
  std::string key;  // the material key: "bn", "tensile-strength", ...
  double start = 0, lower = 0, upper = 0;
};

struct FitOptions {
  std::string algorithm = "bobyqa";  // bobyqa, neldermead, sbplx, cobyla (NLopt's LN_ methods)
  int maxEvaluations = 40;
  double relativeTolerance = 0.01;  // stop when every parameter moves by less than this fraction
  double initialStep = 0.15;        // first step, in the log of each parameter
};

struct FitResult {
  std::vector<double> best;  // the parameters of the least misfit met
  double misfit = 0;
  int evaluations = 0;
  std::string stopReason;  // NLopt's, in words
  bool failed = false;     // NLopt returned an error code (bad arguments, round-off, out of memory)
};

// The algorithms --algorithm accepts.
const std::vector<std::string>& fitAlgorithms();

// Minimises objective(parameters) from the start, in the logs, by NLopt.
// An exception the objective throws (an interrupted run) stops the search and
// is thrown on from here. Throws std::invalid_argument for bad bounds or an
// unknown algorithm.
FitResult minimiseMisfit(const std::vector<FitParameter>& parameters,
                         const std::function<double(const std::vector<double>&)>& objective, const FitOptions& options);

}  // namespace dsem::cli
