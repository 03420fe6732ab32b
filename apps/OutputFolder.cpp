#include "apps/OutputFolder.hpp"

#include "apps/Commands.hpp"

namespace dsem::cli {

std::unique_ptr<FolderLock> lockOutputFolder(const std::string& dir) {
  try {
    return std::make_unique<FolderLock>(dir);
  } catch (const FolderBusy& e) {
    throw UsageError(e.what());
  }
}

}  // namespace dsem::cli
