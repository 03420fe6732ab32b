#pragma once
// Many independent runs of the dsem command, each in its own folder, N at a
// time: the engine room of `dsem calibrate` and `dsem sweep`.
//
// Each point is a child process of this same binary (its stdout and stderr in
// DIR/run.log), so a crash of one point costs that point only. A point is
// finished when its folder holds a summary.json whose stop reason is not an
// interruption, and whose point.args is the argument list asked for now; a rerun
// skips finished points, resumes interrupted ones from their final.bin
// (`dsem run DIR/final.bin`, exact), and starts the rest afresh. A point whose
// arguments changed is run again (runScene moves its old results aside).
//
// Ctrl-C or SIGTERM stops the pool: the running points get SIGTERM, write
// their state and exit; their next run resumes them. Children are also told to
// stop (SIGTERM) when the pool process itself dies, even by SIGKILL
// (PR_SET_PDEATHSIG), so no orphan keeps writing into a folder.
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace dsem::cli {

struct PointRun {
  std::string dir;                // the point's own folder
  std::vector<std::string> args;  // the dsem arguments that make it, command first ("ccnbd", ...)
  std::string label;              // for progress lines
  // What else decides the result but is not in args (the values of a named
  // material): kept in point.args with them, so that a change reruns the point.
  std::string identity;
};

struct PointPoolOptions {
  int jobs = 0;                 // points at a time; 0: one per core
  int threadsPerPoint = 0;      // OpenMP threads of each point; 0: cores / jobs, at least 1
  std::string what = "points";  // progress lines: "calibrate: 3/50 points"...
  std::string who = "dsem";
  bool quiet = false;
};

struct PointPoolResult {
  int finished = 0, failed = 0, skipped = 0;  // skipped: finished by an earlier run
  bool interrupted = false;
};

// Runs every point that is not finished yet. Throws std::runtime_error when
// this binary cannot be found or a folder cannot be made.
PointPoolResult runPointPool(const std::vector<PointRun>& points, const PointPoolOptions& options);

// Whether the point's folder holds its finished result for these arguments.
bool pointFinished(const PointRun& point);

// The fields of a summary.json, read by nlohmann-json: strings without their
// quotes, anything else as JSON text (numbers in the shortest form that reads
// back as the same double, true/false/null); empty when the file is missing or
// is not a JSON object.
std::map<std::string, std::string> readSummary(const std::string& path);
// A number field of such a map; NaN when absent, null or not a number.
double summaryNumber(const std::map<std::string, std::string>& summary, const std::string& key);

// Parses "0,28,30" (or "0 28 30") as numbers, each with the given unit kind
// through parseQuantity; throws UsageError naming the flag.
std::vector<double> parseList(const std::string& flag, const std::string& text);

// The flags dsem calibrate and dsem sweep share.
struct PoolCommandFlags {
  std::string out;
  std::string material;
  int jobs = 0;                          // 0: one run per core
  std::vector<std::string> passThrough;  // what follows `--`: flags for every run
};
// Declares --out, --material (checked as it is read, so a bad name fails
// before any run) and --jobs on a command's app (apps/Flags.hpp); the help
// shows `flags`' values now as the defaults. `materialHelp` says what the
// material is for.
void addPoolFlags(CLI::App& app, PoolCommandFlags& flags, const std::string& materialHelp);
// Splits off what follows the first `--` (the flags for every run) into
// flags.passThrough and returns the arguments before it.
std::vector<std::string> splitPassThrough(const std::vector<std::string>& args, PoolCommandFlags& flags);

// A number for the tables of calibrate and sweep: 10 significant digits, and
// an empty field for NaN (a point that has no such value).
std::string csvNumber(double v);

}  // namespace dsem::cli
