#include "io/FolderLock.hpp"

#include <sys/file.h>
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace dsem {

namespace {

long pidIn(int fd) {
  char text[32] = {};
  const ssize_t n = pread(fd, text, sizeof text - 1, 0);
  return n > 0 ? std::strtol(text, nullptr, 10) : 0;
}

}  // namespace

FolderBusy::FolderBusy(const std::string& d, long pid)
    : std::runtime_error("the output folder '" + d + "' is in use by another dsem run" +
                         (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()) +
                         ": wait for it to finish, or give another output folder"),
      dir(d),
      holderPid(pid) {}

FolderLock::FolderLock(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot make the output folder '" + dir + "': " + ec.message());
  const std::string path = (std::filesystem::path(dir) / ".lock").string();
  fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open '" + path + "': " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const long holder = pidIn(fd_);
    close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK) throw FolderBusy(dir, holder);
    throw std::runtime_error("cannot lock '" + path + "': " + std::strerror(err));
  }
  const std::string pid = std::to_string(getpid()) + "\n";
  // The pid is a courtesy for the message: a failure to write it changes nothing.
  [[maybe_unused]] const bool named =
      ftruncate(fd_, 0) == 0 && pwrite(fd_, pid.data(), pid.size(), 0) == static_cast<ssize_t>(pid.size());
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) close(fd_);  // closing the last descriptor releases the flock
}

}  // namespace dsem
