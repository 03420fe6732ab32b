#include "scene/HugePages.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <fstream>

namespace dsem {

namespace {
constexpr const char* kTunable = "glibc.malloc.hugetlb";
}

std::string hugePageTunables(const char* existing) {
  if (existing && std::strstr(existing, kTunable)) return "";
  const std::string add = std::string(kTunable) + "=1";
  return existing && *existing ? std::string(existing) + ":" + add : add;
}

void preferHugePages(char** argv) {
  if (const char* choice = std::getenv("DSEM_HUGE_PAGES"); choice && std::strcmp(choice, "0") == 0) return;
  if (const char* preload = std::getenv("LD_PRELOAD"); preload && std::strstr(preload, "vgpreload")) return;
  {
    std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string line;
    if (!std::getline(mode, line) || line.find("[never]") != std::string::npos) return;
  }
  const char* present = std::getenv("GLIBC_TUNABLES");
  const bool wasSet = present != nullptr;
  const std::string before = wasSet ? present : "";
  const std::string value = hugePageTunables(present);
  if (value.empty() || setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Still here: it could not start again. Go on as it is, the environment as it was.
  if (wasSet)
    setenv("GLIBC_TUNABLES", before.c_str(), 1);
  else
    unsetenv("GLIBC_TUNABLES");
}

bool hugePagesRequested() {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const char* at = tunables ? std::strstr(tunables, kTunable) : nullptr;
  if (!at) return false;
  at += std::strlen(kTunable);
  return at[0] == '=' && at[1] != '\0' && at[1] != '0';
}

long hugePageBytes() {
  std::ifstream rollup("/proc/self/smaps_rollup");
  std::string line;
  while (std::getline(rollup, line))
    if (line.rfind("AnonHugePages:", 0) == 0) return 1024 * std::atol(line.c_str() + 14);
  return -1;
}

}  // namespace dsem
