#pragma once
// What a run leaves behind in its output directory: the time history
// (history.csv), the list of bond breaks (cracks.csv) and a flat summary
// (summary.json). Three rules hold for all of them:
//
//  * Numbers are written so they read back bit-identical (%.17g in the CSV
//    files; summary.json is written by nlohmann-json, the shortest form that
//    reads back as the same double, a whole number without ".0"); a value
//    that is not finite is refused with a std::runtime_error naming the column
//    (or key) - a NaN in an output file would hide the failure that made it.
//  * Every file is first written to PATH.tmp and renamed over PATH only once it
//    is complete and its stream closed cleanly, so a good file from an earlier
//    run is never left half-overwritten by a run that fails.
//  * I/O errors throw std::runtime_error with the path and strerror's reason.
//
// history.csv grows during a run, so HistoryWriter appends to history.csv.tmp
// and renames it at close(). If the run dies first (an exception unwinds the
// writer, or the process is killed) the previous history.csv stays intact and
// history.csv.tmp holds the rows written so far, for inspection.
#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "engines/HistoryRecorder.hpp"
#include "scene/Bond.hpp"

namespace dsem {

// The exact header lines, exposed so readers and tests need not repeat them.
inline constexpr const char* kHistoryHeader =
    "step,time_s,platen_disp_m,load_N,load_top_N,load_bottom_N,cmod_m,broken_mode1,"
    "broken_mode2,kinetic_J,unbalanced_force_N";
// The plain Brazilian disc's gauge column, in place of cmod_m.
inline constexpr const char* kLateralGaugeColumn = "lateral_extension_m";
inline constexpr const char* kCracksHeader = "step,time_s,x_m,y_m,z_m,eps_n,eps_t,mode";

// A number as text that reads back as the same double (%.17g, the shortest
// printf precision that round-trips every double): every number a run writes.
std::string roundTripText(double v);

// A system error in words with its number: "No space left on device (errno 28)".
std::string systemErrorText(int err);

class HistoryWriter {
 public:
  // Opens DIR/history.csv.tmp (truncating a stale one) and writes the header.
  // DIR must already exist: creating it is the caller's decision. Rows are
  // flushed to the .tmp every `flushEvery` rows (>= 1) so a crashed run still
  // leaves most of its history behind.
  // `extraColumns` go after the standard ones, for a test that measures more
  // (the UCS test's strain gauges); without them the file is as it always was.
  // `gaugeColumn` names the gauge's column: "cmod_m" (the notch's opening)
  // or, for the plain Brazilian disc, "lateral_extension_m".
  explicit HistoryWriter(const std::string& dir, int flushEvery = 100, std::vector<std::string> extraColumns = {},
                         const std::string& gaugeColumn = "cmod_m");
  // Without close() the .tmp is flushed and kept, and history.csv is left
  // untouched: a writer destroyed by an exception means the run failed.
  ~HistoryWriter();
  HistoryWriter(const HistoryWriter&) = delete;
  HistoryWriter& operator=(const HistoryWriter&) = delete;

  // Throws (writing nothing) if any value is not finite, if `extra` does not
  // hold one value per extra column, or after close().
  void append(const HistoryRow& row, const std::vector<double>& extra = {});
  // Flushes, closes and renames history.csv.tmp over history.csv. Idempotent.
  void close();
  // For a run that failed (a full disk, a stopped solver): the complete rows
  // written so far become history.csv when there is none yet, and the .tmp
  // is removed either way; never throws.
  void abandon() noexcept;

  const std::string& path() const { return path_; }        // DIR/history.csv
  const std::string& tmpPath() const { return tmpPath_; }  // DIR/history.csv.tmp
  long rows() const { return rows_; }

 private:
  void flush();
  std::string path_, tmpPath_;
  std::FILE* file_ = nullptr;
  int flushEvery_;
  std::vector<std::string> extraColumns_;
  long rows_ = 0;
  bool closed_ = false;     // close() or abandon() was called
  bool committed_ = false;  // history.csv holds this writer's rows
};

// Writes all breaks to `path` (atomically); mode is written as I or II.
// With `mechanisms` (the rock law's runs) a last column gives each break's
// mechanism (tension, shear, mixed) beside the paper's mode.
void writeCracksCsv(const std::string& path, const std::vector<BondBreak>& breaks, bool mechanisms = false);

// std::string is listed before bool so that a string literal picks std::string
// (C++20 variant conversion rules); an int literal picks long. nullptr writes
// JSON null: a value that does not exist (a load never reached), never a NaN.
using JsonValue = std::variant<double, long, std::string, bool, std::nullptr_t>;

// A flat JSON object, one "key": value per line, in the given order, written by
// nlohmann-json (ordered_json). Keys and strings are escaped per RFC 8259
// (UTF-8 passes through; a byte sequence that is not UTF-8 becomes U+FFFD).
// Throws on a non-finite double (naming the key) or a repeated key.
void writeSummaryJson(const std::string& path, const std::vector<std::pair<std::string, JsonValue>>& fields);

// Writes `content` to PATH.tmp and renames it over `path` once complete (the
// second rule above), for any whole file. Throws std::runtime_error with the
// path and the system's reason.
void writeFileAtomically(const std::string& path, const std::string& content);

// Exposed for testing and for callers that embed JSON strings elsewhere.
std::string jsonEscape(const std::string& s);

}  // namespace dsem
