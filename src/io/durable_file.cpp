// The write-temporary, fsync, rename, fsync-folder protocol (io/durable_file.hpp).
#include "granhydro/io/durable_file.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <utility>

namespace granhydro::fileutil {

namespace {
[[noreturn]] void fail_errno(const std::string& context, const std::string& what, int err) {
  throw IoError(context + ": " + what + " failed: " + std::strerror(err));
}

std::string parent_directory(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// fsync and close fd, then report the first failure (closing in any case).
void sync_and_close(int fd, bool sync, const std::string& file, const std::string& context) {
  if (sync && ::fsync(fd) != 0) {
    const int err = errno;
    (void)::close(fd);
    fail_errno(context, "fsync of " + file, err);
  }
  // close(2) can report a deferred write error (NFS); a failed close still releases the fd.
  if (::close(fd) != 0) fail_errno(context, "close of " + file, errno);
}
}  // namespace

void rename_into_place(const std::string& tmp, const std::string& path, const std::string& context) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail_errno(context, "rename of " + tmp + " to " + path, errno);
}

void write_file(const std::string& file, const char* data, std::size_t size, bool sync, const std::string& context) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail_errno(context, "open of " + file, errno);
  std::size_t done = 0;
  while (done < size) {
    // write(2) may write less than asked (signals, large requests); loop until all is written.
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      (void)::close(fd);
      fail_errno(context,
                 "write of " + file + " (" + std::to_string(done) + " of " + std::to_string(size) + " bytes written)",
                 err);
    }
    done += static_cast<std::size_t>(n);
  }
  sync_and_close(fd, sync, file, context);
}

void fsync_parent_directory(const std::string& path, const std::string& context) {
  const std::string dir = parent_directory(path);
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail_errno(context, "open of directory " + dir + " for fsync", errno);
  // Some file systems cannot sync a directory (EINVAL); there is nothing more to do there.
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int err = errno;
    (void)::close(fd);
    fail_errno(context, "fsync of directory " + dir, err);
  }
  (void)::close(fd);  // read-only: nothing of ours can be lost in this close
}

void remove_quietly(const std::string& file) noexcept { (void)::unlink(file.c_str()); }

void replace_file(const std::string& path, const char* data, std::size_t size, bool sync, const std::string& context) {
  const std::string tmp = path + ".tmp";
  try {
    write_file(tmp, data, size, sync, context);
    // fsync before the rename: the new name must not become durable before the data it names.
    rename_into_place(tmp, path, context);
  } catch (...) {
    remove_quietly(tmp);
    throw;
  }
  if (sync) fsync_parent_directory(path, context);
}

}  // namespace granhydro::fileutil
