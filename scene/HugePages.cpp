#include "scene/HugePages.hpp"

#include <fcntl.h>
#include <sys/auxv.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

namespace dsem {

namespace {

constexpr const char* kTunable = "glibc.malloc.hugetlb";
constexpr const char* kStarted = "DSEM_HUGE_PAGES_STARTED";

// The bracketed word of /sys/kernel/mm/transparent_hugepage/enabled into
// `mode` (size bytes), with read(2) only: preferHugePages runs before the C++
// runtime is up. False when it cannot tell.
bool readMode(char* mode, std::size_t size) {
  const int fd = open("/sys/kernel/mm/transparent_hugepage/enabled", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  char text[128];
  const ssize_t n = read(fd, text, sizeof text - 1);
  close(fd);
  if (n <= 0) return false;
  text[n] = '\0';
  const char* open = std::strchr(text, '[');
  const char* shut = open ? std::strchr(open, ']') : nullptr;
  if (!shut || static_cast<std::size_t>(shut - open - 1) >= size) return false;
  std::memcpy(mode, open + 1, shut - open - 1);
  mode[shut - open - 1] = '\0';
  return true;
}

bool tunableOn(const char* tunables) {
  const char* at = tunables ? std::strstr(tunables, kTunable) : nullptr;
  if (!at) return false;
  at += std::strlen(kTunable);
  return at[0] == '=' && at[1] != '\0' && at[1] != '0';
}

}  // namespace

bool hugePageTunables(const char* existing, char* out, std::size_t size) {
  if (existing && std::strstr(existing, kTunable)) return false;
  const int n = existing && *existing ? std::snprintf(out, size, "%s:%s=1", existing, kTunable)
                                      : std::snprintf(out, size, "%s=1", kTunable);
  return n > 0 && static_cast<std::size_t>(n) < size;
}

std::string hugePageTunables(const char* existing) {
  char value[4096];
  return hugePageTunables(existing, value, sizeof value) ? std::string(value) : std::string();
}

void preferHugePages(char** argv) {
  if (!argv || !argv[0]) return;
  if (std::getenv(kStarted)) return;  // the second start: never a third
  if (const char* choice = std::getenv("DSEM_HUGE_PAGES"); choice && std::strcmp(choice, "0") == 0) return;
  if (getauxval(AT_SECURE)) return;  // the loader would drop the tunable
  if (const char* preload = std::getenv("LD_PRELOAD"); preload && std::strstr(preload, "vgpreload")) return;
  char exe[4096];
  const ssize_t length = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (length <= 0) return;
  exe[length] = '\0';
  const char* base = std::strrchr(exe, '/');
  if (std::strncmp(base ? base + 1 : exe, "ld-", 3) == 0) return;  // run through the loader by name
  char mode[16];
  if (!readMode(mode, sizeof mode) || std::strcmp(mode, "madvise") != 0) return;
  const char* present = std::getenv("GLIBC_TUNABLES");
  char value[4096], before[4096];
  if (!hugePageTunables(present, value, sizeof value)) return;
  const bool wasSet = present != nullptr;
  if (wasSet && std::snprintf(before, sizeof before, "%s", present) >= static_cast<int>(sizeof before)) return;
  if (setenv(kStarted, "1", 1) != 0 || setenv("GLIBC_TUNABLES", value, 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Still here: it could not start again. Go on as it is, the environment as it was.
  unsetenv(kStarted);
  if (wasSet)
    setenv("GLIBC_TUNABLES", before, 1);
  else
    unsetenv("GLIBC_TUNABLES");
}

std::string hugePageMode() {
  char mode[16];
  return readMode(mode, sizeof mode) ? std::string(mode) : std::string();
}

std::string hugePageState() {
  const std::string mode = hugePageMode();
  if (mode == "always") return "always";
  if (mode != "madvise") return "unavailable";
  return tunableOn(std::getenv("GLIBC_TUNABLES")) ? "requested" : "not requested";
}

long hugePageBytes() {
  std::ifstream rollup("/proc/self/smaps_rollup");
  std::string line;
  while (std::getline(rollup, line))
    if (line.rfind("AnonHugePages:", 0) == 0) return 1024 * std::atol(line.c_str() + 14);
  return -1;
}

}  // namespace dsem
