#pragma once
// The lock every run and every pool command takes on its output folder
// (io/FolderLock): a second run on a folder in use is refused at once, as bad
// input (exit 2), before it changes anything there.
#include "io/FolderLock.hpp"

#include <memory>
#include <string>

namespace dsem::cli {

// Throws UsageError naming the folder and the holder's pid when it is in use.
std::unique_ptr<FolderLock> lockOutputFolder(const std::string& dir);

}  // namespace dsem::cli
