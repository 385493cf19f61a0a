#pragma once
// Durable file replacement, the POSIX half of every write granhydro makes (HDF5 snapshots and
// checkpoints are built in memory and written through here): write a temporary, fsync, rename over
// the old name, fsync the folder. Each step checks its return value, so a full disk or a failing
// device surfaces as an IoError naming the file and errno's text.
#include <cstddef>
#include <string>

#include "granhydro/io/io_error.hpp"

namespace granhydro::fileutil {

// rename(2) tmp over path (atomic within one file system); IoError with errno's text on failure.
void rename_into_place(const std::string& tmp, const std::string& path, const std::string& context);
// Create (truncate) file and write size bytes to it, checking every write(2) and close(2), and
// fsync(2) before closing if sync; IoError naming the file and errno's text on failure.
void write_file(const std::string& file, const char* data, std::size_t size, bool sync, const std::string& context);
// fsync(2) the directory holding path, so that a rename into it survives a power cut.
void fsync_parent_directory(const std::string& path, const std::string& context);
// Best-effort unlink(2) of a temporary file on an error path; never throws.
void remove_quietly(const std::string& file) noexcept;

// The whole protocol for one file: write path + ".tmp", fsync it when `sync`, rename it over path,
// and fsync the folder when `sync`. A reader (or a restart after a kill at any moment) sees the
// old file or the new one, never half of one. The temporary is removed on failure.
void replace_file(const std::string& path, const char* data, std::size_t size, bool sync, const std::string& context);
inline void replace_file(const std::string& path, const std::string& text, bool sync, const std::string& context) {
  replace_file(path, text.data(), text.size(), sync, context);
}

}  // namespace granhydro::fileutil
