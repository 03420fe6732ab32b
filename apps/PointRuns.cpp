#include "apps/PointRuns.hpp"

#include "apps/Commands.hpp"
#include "apps/Flags.hpp"
#include "apps/MaterialFiles.hpp"
#include "io/RunOutput.hpp"
#include "scene/Format.hpp"

#include <nlohmann/json.hpp>

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

namespace dsem::cli {

namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t poolStop = 0;
extern "C" void requestPoolStop(int sig) { poolStop = sig; }

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += (s.empty() ? "" : "\n") + a;
  return s + "\n";
}

// What point.args holds: the arguments, one a line, then the identity.
std::string pointRecord(const PointRun& p) {
  return joined(p.args) + (p.identity.empty() ? "" : "# " + p.identity + "\n");
}

std::string fileText(const fs::path& p) {
  std::ifstream f(p);
  if (!f) return "";
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string selfExecutable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find this program's own path (/proc/self/exe)");
  return p.string();
}

// Starts `exe args...` with stdout and stderr into `log`; returns its pid.
pid_t spawn(const std::string& exe, const std::vector<std::string>& args, const fs::path& log, int threads) {
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid > 0) return pid;
  // The child: stop when the pool dies, however it dies.
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(130);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd >= 0) {
    dup2(fd, 1);
    dup2(fd, 2);
    close(fd);
  }
  // A terminal's Ctrl-C reaches the pool only; it stops the children itself.
  setpgid(0, 0);
  const std::string t = std::to_string(threads);
  setenv("OMP_NUM_THREADS", t.c_str(), 1);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(exe.c_str(), argv.data());
  std::perror("execv");
  _exit(127);
}

std::string minutes(double s) { return s < 90 ? formatWith("%.0f s", s) : formatWith("%.1f min", s / 60); }

// The text with every byte that is not part of a well-formed UTF-8 sequence
// replaced by U+FFFD; `replaced` says whether there was one.
std::string wellFormedUtf8(const std::string& text, bool& replaced) {
  std::string out;
  replaced = false;
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    const int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    bool ok = len > 0 && i + len <= n;
    for (int k = 1; ok && k < len; ++k) ok = (s[i + k] >> 6) == 0x2;
    if (ok && len == 2) ok = c >= 0xc2;                                        // no overlong form
    if (ok && len == 3) ok = !(c == 0xe0 && s[i + 1] < 0xa0) && !(c == 0xed && s[i + 1] >= 0xa0);
    if (ok && len == 4) ok = !(c == 0xf0 && s[i + 1] < 0x90) && c <= 0xf4 && !(c == 0xf4 && s[i + 1] >= 0x90);
    if (ok) {
      out.append(text, i, static_cast<std::size_t>(len));
      i += static_cast<std::size_t>(len);
    } else {
      out += "\xEF\xBF\xBD";
      replaced = true;
      ++i;
    }
  }
  return out;
}

}  // namespace

std::map<std::string, std::string> readSummary(const std::string& path) {
  std::map<std::string, std::string> out;
  // A missing, partial or unreadable file reads as no fields at all. A file
  // whose text is not UTF-8 (a path in a message, written by hand) keeps what
  // it holds, with the bad bytes replaced, and says so.
  bool replaced = false;
  const std::string text = wellFormedUtf8(fileText(path), replaced);
  static std::set<std::string> warned;  // once per file, however often it is read
  if (replaced && warned.insert(path).second)
    std::fprintf(stderr, "dsem: warning: '%s' is not valid UTF-8; its bad bytes read as U+FFFD\n", path.c_str());
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object()) return out;
  for (const auto& [key, value] : j.items())
    // Numbers as nlohmann writes them (the shortest text that reads back as
    // the same double), strings without their quotes, true/false/null as such.
    out[key] = value.is_string() ? value.get<std::string>() : value.dump();
  return out;
}

double summaryNumber(const std::map<std::string, std::string>& summary, const std::string& key) {
  const auto it = summary.find(key);
  if (it == summary.end() || it->second.empty()) return NAN;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  return *end == '\0' ? v : NAN;
}

std::vector<double> parseList(const std::string& flag, const std::string& text) {
  std::vector<double> out;
  std::string item;
  std::string all = text;
  for (char& c : all)
    if (c == ',') c = ' ';
  std::istringstream words(all);
  while (words >> item) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (*end != '\0' || !std::isfinite(v)) throw UsageError(flag + ": '" + item + "' is not a number");
    out.push_back(v);
  }
  if (out.empty()) throw UsageError(flag + " needs a list of numbers, such as 0,28,70");
  return out;
}

// %.10g: what an ostream with precision 10 writes.
std::string csvNumber(double v) { return std::isfinite(v) ? formatWith("%.10g", v) : std::string(); }

void addPoolFlags(CLI::App& app, PoolCommandFlags& f, const std::string& materialHelp) {
  textFlag(app, "--out", "DIR", "output folder (default " + f.out + ")", [&f](const std::string& v) { f.out = v; });
  textFlag(app, "--material", "NAME|FILE", materialHelp + " (default " + f.material + ")", [&f](const std::string& v) {
    loadMaterial(v);
    f.material = v;
  });
  integerFlag(app, "--jobs", "N", "runs at a time (default: one per core)", [&f](long n) {
    if (n < 1 || n > 256) throw UsageError("--jobs must be in [1, 256]");
    f.jobs = static_cast<int>(n);
  });
}

std::vector<std::string> splitPassThrough(const std::vector<std::string>& args, PoolCommandFlags& f) {
  const auto dashes = std::find(args.begin(), args.end(), "--");
  if (dashes != args.end()) f.passThrough.assign(dashes + 1, args.end());
  return {args.begin(), dashes};
}

bool pointFinished(const PointRun& p) {
  if (fileText(fs::path(p.dir) / "point.args") != pointRecord(p)) return false;
  const auto s = readSummary((fs::path(p.dir) / "summary.json").string());
  const auto reason = s.find("stop_reason");
  return reason != s.end() && reason->second.rfind("interrupted", 0) != 0;
}

namespace {

// Starts one point's run in its folder: from its exact final state when an
// interrupted run of the same point left one, else from its arguments.
pid_t startPoint(const PointRun& p, const std::string& exe, int threads) {
  fs::create_directories(p.dir);
  const fs::path argsFile = fs::path(p.dir) / "point.args";
  std::vector<std::string> args = p.args;
  const bool sameArgs = fileText(argsFile) == pointRecord(p);
  if (sameArgs && fs::exists(fs::path(p.dir) / "final.bin")) {
    args = {"run", (fs::path(p.dir) / "final.bin").string(), "--out", p.dir, "--quiet", "--no-vtk"};
    for (const auto& a : p.args)
      if (a == "--no-pictures") args.push_back(a);
  } else {
    writeFileAtomically(argsFile.string(), pointRecord(p));
  }
  return spawn(exe, args, fs::path(p.dir) / "run.log", threads);
}

}  // namespace

PointPoolResult runPointPool(const std::vector<PointRun>& points, const PointPoolOptions& o) {
  const int cores = std::max(1u, std::thread::hardware_concurrency());
  const int jobs = o.jobs > 0 ? o.jobs : cores;
  const int threads = o.threadsPerPoint > 0 ? o.threadsPerPoint : std::max(1, cores / jobs);
  const std::string exe = selfExecutable();
  PointPoolResult result;

  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (pointFinished(points[k]))
      ++result.skipped;
    else
      todo.push_back(k);
  }
  if (!o.quiet)
    std::printf("%s: %zu %s, %d finished earlier, %zu to run, %d at a time (%d thread(s) each)\n", o.who.c_str(),
                points.size(), o.what.c_str(), result.skipped, todo.size(), jobs, threads);
  std::fflush(stdout);

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto lastPrint = t0;
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  double wallDone = 0;  // summed wall time of the points finished in this call
  poolStop = 0;
  auto* oldInt = std::signal(SIGINT, requestPoolStop);
  auto* oldTerm = std::signal(SIGTERM, requestPoolStop);
  // For the resume tests: the pool kills itself (SIGKILL, as a crash would)
  // once this many points have finished in this call.
  const char* killAfter = std::getenv("DSEM_TEST_KILL_POOL_AFTER");
  const int killAfterPoints = killAfter ? std::atoi(killAfter) : -1;
  std::map<pid_t, Clock::time_point> started;
  bool stopSent = false;

  auto progress = [&](bool force) {
    if (o.quiet) return;
    const auto now = Clock::now();
    if (!force && std::chrono::duration<double>(now - lastPrint).count() < 30) return;
    lastPrint = now;
    const int done = result.finished + result.failed;
    const std::size_t left = todo.size() - static_cast<std::size_t>(done);
    std::printf("%s: %d/%zu %s done (%d earlier), %zu running, %zu left", o.who.c_str(), done + result.skipped,
                points.size(), o.what.c_str(), result.skipped, running.size(), left);
    if (done > 0 && left > 0) {
      const double perPoint = wallDone / done;
      std::printf(", ETA %s", minutes(perPoint * static_cast<double>(left) / jobs).c_str());
    }
    std::printf(" (%s elapsed)\n", minutes(std::chrono::duration<double>(now - t0).count()).c_str());
    std::fflush(stdout);
  };

  while ((next < todo.size() && !poolStop) || !running.empty()) {
    while (!poolStop && next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const pid_t pid = startPoint(points[todo[next]], exe, threads);
      running[pid] = todo[next];
      started[pid] = Clock::now();
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      const PointRun& p = points[running[pid]];
      const double wall = std::chrono::duration<double>(Clock::now() - started[pid]).count();
      running.erase(pid);
      started.erase(pid);
      const bool ok = pointFinished(p);
      if (ok) {
        ++result.finished;
        wallDone += wall;
      } else if (!poolStop) {
        ++result.failed;
        std::fprintf(stderr, "%s: %s failed (exit %d): see %s/run.log\n", o.who.c_str(), p.label.c_str(),
                     WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), p.dir.c_str());
      }
      if (!o.quiet && ok) std::printf("%s: %s finished in %s\n", o.who.c_str(), p.label.c_str(), minutes(wall).c_str());
      progress(true);
      if (killAfterPoints >= 0 && result.finished >= killAfterPoints) std::raise(SIGKILL);
      continue;
    }
    if (poolStop && !stopSent) {
      // Once: a second signal would kill a point before it saved its state.
      for (const auto& [child, k] : running) kill(child, SIGTERM);
      stopSent = true;
    }
    progress(false);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::signal(SIGINT, oldInt);
  std::signal(SIGTERM, oldTerm);
  result.interrupted = poolStop != 0;
  return result;
}

}  // namespace dsem::cli
