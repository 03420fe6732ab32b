// Cost per particle-step as the specimen grows: the CCNBD disc of `dsem ccnbd`
// (its default material) at the same cell size (the diameter grows as the
// square root of the cell count, the notch's length with it; its width, the
// sweep radius and the thickness stay), loaded into its elastic range, timed
// over the same number of explicit steps at each size. Each size runs in its
// own child process so that its resident memory is its own.
//
//   bench_size_scaling [--threads N] [--cells N,N,...] [--steps N] [--rounds N] [--prefetch-from N]
//
// Each size's cost is relative to the first size's measured just before and
// just after it (the mean of the two, each the median of three short runs by
// time; lines "ref", whose ratios are against the round's first reference),
// since this machine's speed drifts while a large size runs.
// --rounds R runs the whole list R times over and ends with the median over
// the rounds of each size's ratio. --prefetch-from N sets the contact law's
// ContactLaw::prefetchFromPairs (0: prefetch at every size; for A/B runs).
//
// Loading: an affine compression of the whole disc and its platens along the
// loading axis, eps_yy = -3e-4 (about the mean platen strain of the default
// disc at 1.5 kN, 23 um over 75 mm), so every bonded face starts in contact
// and strained as in a loaded run, without the thousands of steps an explicit
// run takes to get there at every size. It prints, per size: particle-steps/s,
// the cost per particle-step relative to the first size, resident memory per
// particle, and the Collider's share of the step (rebuilds included), with the
// cost relative to the first size without the Collider beside it.
#include "apps/Commands.hpp"
#include "bench/BenchDisc.hpp"
#include "bench/TimedStep.hpp"
#include "engines/Collider.hpp"
#include "engines/ContactLaw.hpp"
#include "scene/HugePages.hpp"
#include "scene/Scene.hpp"
#include "specimens/CcnbdScene.hpp"

#include <omp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

long residentKiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  return 0;
}

struct SizeResult {
  long cells = 0, particles = 0, steps = 0, rebuilds = 0, pairs = 0, touching = 0;
  double seconds = 0, colliderSeconds = 0, bytesPerParticle = 0;
};

long prefetchFromPairs = -1;  // --prefetch-from; -1: the contact law's default

SizeResult measure(long cells, long steps) {
  const long before = residentKiB();
  dsem::Scene scene;
  dsem::CcnbdSceneOptions options = dsem::bench::benchDiscOptions(3164);
  const double scale = std::sqrt(static_cast<double>(cells) / 3164.0);
  options.specimen.geometry.diameter *= scale;
  options.specimen.geometry.notchHalfLength *= scale;
  options.specimen.mesh.targetCells = static_cast<int>(cells);
  const dsem::CcnbdScene built = dsem::buildCcnbdScene(scene, options);
  constexpr double strain = -3e-4;
  for (auto& b : scene.bodies) b.position.y() *= 1.0 + strain;
  if (auto* law = scene.findEngine<dsem::ContactLaw>(); law && prefetchFromPairs >= 0)
    law->prefetchFromPairs = prefetchFromPairs;
  scene.prepare();
  scene.run(5);  // the first steps settle the scratch buffers
  auto* collider = scene.findEngine<dsem::Collider>();
  const long rebuilds0 = collider ? collider->rebuildCount() : 0;
  SizeResult r;
  r.cells = cells;
  r.particles = static_cast<long>(built.specimen.particleBodies.size());
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  std::vector<double> perEngine(scene.engines.size(), 0.0);
  for (; r.steps < steps; ++r.steps) dsem::bench::timedStep(scene, perEngine);
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  for (std::size_t k = 0; k < scene.engines.size(); ++k) {
    std::fprintf(stderr, "  %ld cells: %-18s %8.1f us/step\n", cells, scene.engines[k]->name().c_str(),
                 1e6 * perEngine[k] / static_cast<double>(steps));
    if (scene.engines[k]->name() == "Collider") r.colliderSeconds += perEngine[k];
  }
  r.rebuilds = collider ? collider->rebuildCount() - rebuilds0 : 0;
  r.pairs = static_cast<long>(scene.contacts.pairs.size());
  if (const auto* law = scene.findEngine<dsem::ContactLaw>()) {
    r.touching = law->activePairs();
    std::fprintf(stderr, "  %ld cells: the contact law %s\n", cells,
                 law->prefetched() ? "prefetched (ContactLaw::prefetchFromPairs)" : "did not prefetch");
  }
  r.bytesPerParticle = 1024.0 * static_cast<double>(residentKiB() - before) / static_cast<double>(r.particles);
  if (const long huge = dsem::hugePageBytes(); huge >= 0)
    std::fprintf(stderr, "  %ld cells: %.0f of %.0f MB resident in huge pages (scene/HugePages.hpp)\n", cells,
                 huge / 1048576.0, residentKiB() / 1024.0);
  return r;
}

// Runs measure() in a child process, so that each size's resident memory is its own.
bool measureInChild(long cells, long steps, SizeResult& r) {
  int pipeEnds[2];
  if (pipe(pipeEnds) != 0) {
    std::perror("bench_size_scaling: pipe");
    return false;
  }
  const pid_t child = fork();
  if (child < 0) {
    std::perror("bench_size_scaling: fork");
    return false;
  }
  if (child == 0) {
    close(pipeEnds[0]);
    SizeResult mine;
    try {
      mine = measure(cells, steps);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_size_scaling: %ld cells: %s\n", cells, e.what());
      _exit(1);
    }
    if (write(pipeEnds[1], &mine, sizeof mine) != static_cast<ssize_t>(sizeof mine)) _exit(1);
    _exit(0);
  }
  close(pipeEnds[1]);
  const bool got = read(pipeEnds[0], &r, sizeof r) == static_cast<ssize_t>(sizeof r);
  close(pipeEnds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (!got || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    if (WIFSIGNALED(status))
      std::fprintf(stderr, "bench_size_scaling: the run at %ld cells was killed by signal %d (out of memory?)\n", cells,
                   WTERMSIG(status));
    else
      std::fprintf(stderr, "bench_size_scaling: the run at %ld cells failed\n", cells);
    return false;
  }
  return true;
}

std::vector<long> parseList(const char* text) {
  std::vector<long> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(dsem::cli::parseInteger("--cells", item));
  return out;
}

}  // namespace

DSEM_HUGE_PAGES_AT_START;  // scene/HugePages.hpp: starts again with huge pages requested

int main(int argc, char** argv) {
  std::vector<long> sizes{3000, 10000, 30000, 100000, 300000};
  long steps = 100, threads = 0, rounds = 1;
  try {
    for (int i = 1; i < argc; ++i) {
      const bool hasValue = i + 1 < argc;
      if (!std::strcmp(argv[i], "--threads") && hasValue)
        threads = dsem::cli::parseInteger("--threads", argv[++i]);
      else if (!std::strcmp(argv[i], "--cells") && hasValue)
        sizes = parseList(argv[++i]);
      else if (!std::strcmp(argv[i], "--steps") && hasValue)
        steps = dsem::cli::parseInteger("--steps", argv[++i]);
      else if (!std::strcmp(argv[i], "--rounds") && hasValue)
        rounds = dsem::cli::parseInteger("--rounds", argv[++i]);
      else if (!std::strcmp(argv[i], "--prefetch-from") && hasValue) {
        prefetchFromPairs = dsem::cli::parseInteger("--prefetch-from", argv[++i]);
        if (prefetchFromPairs < 0) throw dsem::cli::UsageError("--prefetch-from must be >= 0");
      } else
        throw dsem::cli::UsageError(std::string("unknown or incomplete option ") + argv[i]);
    }
    if (steps < 1 || threads < 0 || rounds < 1 || sizes.empty())
      throw dsem::cli::UsageError("--steps and --rounds must be >= 1, --threads >= 0 and --cells not empty");
  } catch (const std::exception& e) {
    std::fprintf(
        stderr,
        "bench_size_scaling: %s\nusage: bench_size_scaling [--threads N] [--cells N,N,...] [--steps N] [--rounds N] "
        "[--prefetch-from N]\n",
        e.what());
    return 2;
  }
  if (threads > 0) omp_set_num_threads(static_cast<int>(threads));
  std::printf("bench_size_scaling: %d thread(s), the CCNBD disc at the default cell size, eps_yy = -3e-4, %ld round(s)",
              omp_get_max_threads(), rounds);
  if (prefetchFromPairs >= 0) std::printf(", prefetching from %ld listed pairs", prefetchFromPairs);
  std::printf("\n");
  std::printf("%5s %9s %9s %8s %10s %9s %14s %10s %12s %12s %9s %9s\n", "round", "cells", "particles", "steps", "pairs",
              "touching", "particle-st/s", "cost/first", "(no coll.)", "bytes/part.", "collider", "rebuilds");
  // Per size, per round: the cost per particle-step relative to the first
  // size's, with and without the Collider.
  std::vector<std::vector<double>> costs(sizes.size()), costsWithoutCollider(sizes.size());
  struct Cost {
    double all = 0, withoutCollider = 0;
  };
  auto costOf = [](const SizeResult& r) {
    const double particleSteps = static_cast<double>(r.particles) * static_cast<double>(r.steps);
    // Without the Collider: its rebuilds come as the bodies move, at a rate
    // this artificial loading need not share with a loaded run.
    return Cost{r.seconds / particleSteps, (r.seconds - r.colliderSeconds) / particleSteps};
  };
  auto print = [](const char* label, const SizeResult& r, const Cost& c, const Cost& first) {
    std::printf("%5s %9ld %9ld %8ld %10ld %9ld %14.4g %10.3f %12.3f %12.0f %8.1f%% %9ld\n", label, r.cells, r.particles,
                r.steps, r.pairs, r.touching, 1.0 / c.all, c.all / first.all, c.withoutCollider / first.withoutCollider,
                r.bytesPerParticle, 100 * r.colliderSeconds / r.seconds, r.rebuilds);
    std::fflush(stdout);
  };
  // The machine's speed drifts from minute to minute, and a large size runs
  // for a minute: each size is compared with the first size run just before
  // and just after it (the mean of the two), and each of those is the median
  // of three short runs.
  // A "ref" line's ratios are against the round's first reference: the drift.
  Cost roundFirst;
  auto reference = [&](Cost& c, bool first) {
    std::vector<SizeResult> runs(3);
    for (SizeResult& r : runs)
      if (!measureInChild(sizes[0], steps, r)) return false;
    std::sort(runs.begin(), runs.end(), [](const SizeResult& a, const SizeResult& b) { return a.seconds < b.seconds; });
    c = costOf(runs[1]);  // the median run of the three, by its time
    if (first) roundFirst = c;
    print("ref", runs[1], c, roundFirst);
    return true;
  };
  for (long round = 1; round <= rounds; ++round) {
    char label[24];
    std::snprintf(label, sizeof label, "%ld", round);
    Cost before;
    if (!reference(before, true)) return 1;
    costs[0].push_back(1.0);
    costsWithoutCollider[0].push_back(1.0);
    for (std::size_t s = 1; s < sizes.size(); ++s) {
      SizeResult r;
      if (!measureInChild(sizes[s], steps, r)) return 1;
      Cost after;
      if (!reference(after, false)) return 1;
      const Cost mean{0.5 * (before.all + after.all), 0.5 * (before.withoutCollider + after.withoutCollider)};
      const Cost c = costOf(r);
      costs[s].push_back(c.all / mean.all);
      costsWithoutCollider[s].push_back(c.withoutCollider / mean.withoutCollider);
      print(label, r, c, mean);
      before = after;
    }
  }
  if (rounds > 1) {
    // The machine's speed drifts from minute to minute: each round's ratios
    // come from sizes run minutes apart, and the median over rounds is the
    // figure least moved by one slow minute.
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      const std::size_t n = v.size();
      return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    };
    std::printf("median over %ld rounds: cost per particle-step / the first size's around it (without the Collider)\n",
                rounds);
    for (std::size_t s = 0; s < sizes.size(); ++s)
      std::printf("%15ld cells %10.3f %12.3f   (with the Collider, rounds: %.3f to %.3f)\n", sizes[s], median(costs[s]),
                  median(costsWithoutCollider[s]), *std::min_element(costs[s].begin(), costs[s].end()),
                  *std::max_element(costs[s].begin(), costs[s].end()));
  }
  return 0;
}
