#include "apps/Commands.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace dsem::cli {

long parseInteger(const std::string& flag, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    throw UsageError(flag + ": '" + text + "' is not an integer");
  return v;
}

}  // namespace dsem::cli
