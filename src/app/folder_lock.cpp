#include "folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace granhydro {

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor of the open file drops the flock
}

std::string FolderLock::take(const std::string& dir) {
  const std::string path = dir + "/" + file_name();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return "cannot open " + path + ": " + std::strerror(errno);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char buf[32] = {0};
    const ssize_t n = ::pread(fd, buf, sizeof(buf) - 1, 0);
    ::close(fd);
    if (err != EWOULDBLOCK) return "cannot lock " + path + ": " + std::strerror(err);
    std::string pid = n > 0 ? std::string(buf, std::size_t(n)) : std::string();
    pid = pid.substr(0, pid.find_first_of("\n "));
    return "output folder " + dir + " is in use by a running granhydro (pid " + (pid.empty() ? "unknown" : pid) +
           "): wait for it to end or stop it; --overwrite does not replace a live run";
  }
  // Ours now: the pid for whoever is refused next.
  const std::string pid = std::to_string(long(::getpid())) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != ssize_t(pid.size())) {
    const std::string why = "cannot write " + path + ": " + std::strerror(errno);
    ::close(fd);
    return why;
  }
  fd_ = fd;
  return "";
}

}  // namespace granhydro
