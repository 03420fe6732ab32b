#include "io/RunOutput.hpp"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>

namespace dsem {
namespace {

std::runtime_error ioError(const std::string& what, const std::string& path, int err) {
  return std::runtime_error(what + " '" + path + "': " + systemErrorText(err));
}

std::string num(double v) { return roundTripText(v); }

void requireFinite(double v, const char* column, const std::string& where) {
  if (!std::isfinite(v))
    throw std::runtime_error(where + ": column '" + column + "' is " + num(v) +
                             " (non-finite values are never written)");
}

// Rename tmp over path; std::filesystem::rename replaces an existing file
// atomically on POSIX, so readers see the old file or the new, never a mix.
void commit(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

}  // namespace

std::string roundTripText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string systemErrorText(int err) { return std::string(std::strerror(err)) + " (errno " + std::to_string(err) + ")"; }

// Whole-file writes: the content is built (and validated) in memory first, so
// nothing touches the disk unless the data is good.
void writeFileAtomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw ioError("cannot open", tmp, errno);
  const bool wrote = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const int writeErr = errno;
  if (std::fclose(f) != 0 || !wrote) {
    const int err = wrote ? errno : writeErr;
    std::remove(tmp.c_str());  // a truncated whole-file write is of no use to anyone
    throw ioError("cannot write", tmp, err);
  }
  commit(tmp, path);
}

HistoryWriter::HistoryWriter(const std::string& dir, int flushEvery, std::vector<std::string> extraColumns,
                             const std::string& gaugeColumn)
    : path_((std::filesystem::path(dir) / "history.csv").string()),
      tmpPath_(path_ + ".tmp"),
      flushEvery_(flushEvery),
      extraColumns_(std::move(extraColumns)) {
  if (flushEvery < 1) throw std::runtime_error("HistoryWriter: flushEvery must be >= 1");
  std::string header = kHistoryHeader;
  if (gaugeColumn != "cmod_m") header.replace(header.find("cmod_m"), 6, gaugeColumn);
  for (const std::string& c : extraColumns_) header += "," + c;
  file_ = std::fopen(tmpPath_.c_str(), "w");
  if (!file_) throw ioError("cannot open", tmpPath_, errno);
  if (std::fprintf(file_, "%s\n", header.c_str()) < 0) {
    const int err = errno;
    std::fclose(file_);
    file_ = nullptr;
    throw ioError("cannot write", tmpPath_, err);
  }
}

HistoryWriter::~HistoryWriter() {
  // No rename here: reaching the destructor without close() means the run
  // failed, and the old history.csv must survive. Keep the .tmp readable.
  if (file_) std::fclose(file_);
}

void HistoryWriter::append(const HistoryRow& r, const std::vector<double>& extra) {
  if (closed_) throw std::runtime_error("HistoryWriter: append after close of '" + path_ + "'");
  const std::string where = "history row at step " + std::to_string(r.step);
  if (extra.size() != extraColumns_.size())
    throw std::runtime_error(where + ": " + std::to_string(extra.size()) + " extra values for " +
                             std::to_string(extraColumns_.size()) + " extra columns");
  for (std::size_t k = 0; k < extra.size(); ++k) requireFinite(extra[k], extraColumns_[k].c_str(), where);
  // Check every column before writing any, so a refused row leaves no partial line.
  requireFinite(r.time_s, "time_s", where);
  requireFinite(r.platen_disp_m, "platen_disp_m", where);
  requireFinite(r.load_N, "load_N", where);
  requireFinite(r.load_top_N, "load_top_N", where);
  requireFinite(r.load_bottom_N, "load_bottom_N", where);
  requireFinite(r.cmod_m, "cmod_m", where);
  requireFinite(r.kinetic_J, "kinetic_J", where);
  requireFinite(r.unbalanced_force_N, "unbalanced_force_N", where);
  bool wrote = std::fprintf(file_, "%ld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%ld,%ld,%.17g,%.17g", r.step, r.time_s,
                           r.platen_disp_m, r.load_N, r.load_top_N, r.load_bottom_N, r.cmod_m, r.broken_mode1,
                           r.broken_mode2, r.kinetic_J, r.unbalanced_force_N) >= 0;
  for (double v : extra) wrote = wrote && std::fprintf(file_, ",%.17g", v) >= 0;
  if (!wrote || std::fputc('\n', file_) == EOF) throw ioError("cannot write", tmpPath_, errno);
  if (++rows_ % flushEvery_ == 0) flush();
}

void HistoryWriter::flush() {
  if (std::fflush(file_) != 0) throw ioError("cannot write", tmpPath_, errno);
}

void HistoryWriter::close() {
  if (closed_) return;
  closed_ = true;
  std::FILE* f = file_;
  file_ = nullptr;
  // fclose flushes; its failure (e.g. disk full) means the .tmp is incomplete,
  // so it must not replace a good history.csv (abandon() then keeps its
  // complete rows where there is none).
  if (std::fclose(f) != 0) throw ioError("cannot write", tmpPath_, errno);
  commit(tmpPath_, path_);
  committed_ = true;
}

void HistoryWriter::abandon() noexcept {
  // After a close() whose last flush failed, the .tmp is still there to salvage.
  if (committed_) return;
  closed_ = true;
  if (file_) std::fclose(file_);  // what it could not write is lost either way
  file_ = nullptr;
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path_, ec)) {
    // Cut the .tmp after its last complete line (truncating frees space, so
    // this works on a full disk) and keep it as the history.
    std::FILE* f = std::fopen(tmpPath_.c_str(), "rb");
    long keep = -1;
    if (f) {
      long pos = 0;
      for (int c; (c = std::fgetc(f)) != EOF; ++pos)
        if (c == '\n') keep = pos + 1;
      std::fclose(f);
    }
    if (keep > 0) {
      fs::resize_file(tmpPath_, static_cast<std::uintmax_t>(keep), ec);
      if (!ec) fs::rename(tmpPath_, path_, ec);
    }
  }
  fs::remove(tmpPath_, ec);
}

void writeCracksCsv(const std::string& path, const std::vector<BondBreak>& breaks, bool mechanisms) {
  std::string out = std::string(kCracksHeader) + (mechanisms ? ",mechanism\n" : "\n");
  for (const BondBreak& b : breaks) {
    const std::string where = "crack at step " + std::to_string(b.step);
    requireFinite(b.time, "time_s", where);
    requireFinite(b.position.x(), "x_m", where);
    requireFinite(b.position.y(), "y_m", where);
    requireFinite(b.position.z(), "z_m", where);
    requireFinite(b.strainNormal, "eps_n", where);
    requireFinite(b.strainTangential, "eps_t", where);
    out += std::to_string(b.step) + "," + num(b.time) + "," + num(b.position.x()) + "," + num(b.position.y()) + "," +
           num(b.position.z()) + "," + num(b.strainNormal) + "," + num(b.strainTangential) + "," +
           (b.mode == BreakMode::ModeI ? "I" : "II") +
           (mechanisms ? std::string(",") + mechanismName(b.mechanism) : std::string()) + "\n";
  }
  writeFileAtomically(path, out);
}

namespace {

// The text nlohmann-json writes: two-space indent, the shortest form that reads
// back as the same double, control characters escaped (\b \f \n \r \t, the
// rest as \u00XX), UTF-8 passed through as it is (ensure_ascii off; a byte
// sequence that is not UTF-8 becomes U+FFFD rather than an invalid file).
std::string dumped(const nlohmann::ordered_json& j, int indent) {
  return j.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

}  // namespace

std::string jsonEscape(const std::string& s) {
  const std::string quoted = dumped(nlohmann::ordered_json(s), -1);
  return quoted.substr(1, quoted.size() - 2);
}

void writeSummaryJson(const std::string& path, const std::vector<std::pair<std::string, JsonValue>>& fields) {
  // ordered_json keeps the keys in the order given.
  nlohmann::ordered_json object = nlohmann::ordered_json::object();
  for (const auto& [key, value] : fields) {
    // Duplicate keys are legal-ish JSON but readers disagree on which wins.
    if (object.contains(key)) throw std::runtime_error("summary.json: key '" + key + "' given twice");
    if (const double* d = std::get_if<double>(&value)) {
      if (!std::isfinite(*d))
        throw std::runtime_error("summary.json: key '" + key + "' is " + num(*d) +
                                 " (non-finite values are never written)");
      // A whole number below 2^53 is written without ".0", as %.17g wrote it
      // ("target_load_N": 0): the same double reads back either way.
      if (*d == std::trunc(*d) && std::abs(*d) < 9007199254740992.0 && !(*d == 0 && std::signbit(*d)))
        object[key] = static_cast<std::int64_t>(*d);
      else
        object[key] = *d;
    } else if (const long* l = std::get_if<long>(&value)) {
      object[key] = *l;
    } else if (const std::string* s = std::get_if<std::string>(&value)) {
      object[key] = *s;
    } else if (const bool* b = std::get_if<bool>(&value)) {
      object[key] = *b;
    } else {
      object[key] = nullptr;
    }
  }
  writeFileAtomically(path, dumped(object, 2) + "\n");
}

}  // namespace dsem
