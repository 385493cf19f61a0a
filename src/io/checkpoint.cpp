// Crash-safe checkpoints. Layout (see docs/output.md):
//   /            attributes format ("granhydro-checkpoint"), format_version, nvar, nx, ny, nz
//                (int64), dx, dy, dz, time, dt (float64), step (int64), config, version (strings),
//                checksum (uint64, FNV-1a 64, see checksum())
//   /conserved   float64 (nvar, nz, ny, nx)
//   /scalars     group; one float64 attribute per entry of CheckpointState::scalars
//   bytes 0..511 a text header in the HDF5 user block (ignored by HDF5 and h5py):
//                "granhydro checkpoint\nheader_version 1\nfile_bytes N\nfnv1a64_words H\n", NUL padded;
//                N is the file's size, H a hash of bytes 512..N-1 (see FileHash)
// Protocol: build the file in memory, write it to path.tmp, fsync, close, rename over path, fsync
// the directory. A kill or power cut at any moment leaves the old or the new complete checkpoint.
// Reading checks the header's size and hash before HDF5 parses anything: HDF5 1.10 can crash or
// hang on damaged metadata, so a damaged file must never reach it.
#include "granhydro/io/checkpoint.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>

#include "granhydro/io/durable_file.hpp"
#include "granhydro/io/hdf5_util.hpp"

namespace granhydro {

namespace {

constexpr const char* kCheckpointFormat = "granhydro-checkpoint";
constexpr std::int64_t kCheckpointFormatVersion = 1;

// FNV-1a, 64 bit. Values are fed as little-endian bytes whatever the host, so the checksum is a
// property of the numbers (HDF5 converts byte order on read), not of the machine that wrote them.
class Fnv1a {
 public:
  void byte(unsigned char b) {
    h_ ^= b;
    h_ *= 1099511628211ULL;
  }
  void u64(std::uint64_t v) {
    for (int k = 0; k < 8; ++k) byte(static_cast<unsigned char>(v >> (8 * k)));
  }
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u64(bits);
  }
  void str(const std::string& s) {
    u64(s.size());
    for (char c : s) byte(static_cast<unsigned char>(c));
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 14695981039346656037ULL;
};

// Covers every member of the state, in a fixed order, so any corrupted or missing value shows.
std::uint64_t checksum(const CheckpointState& s) {
  Fnv1a h;
  h.i64(s.nvar);
  h.i64(s.grid.nx);
  h.i64(s.grid.ny);
  h.i64(s.grid.nz);
  h.f64(s.grid.dx);
  h.f64(s.grid.dy);
  h.f64(s.grid.dz);
  h.f64(s.time);
  h.f64(s.dt);
  h.i64(s.step);
  h.u64(s.conserved.size());
  for (double v : s.conserved) h.f64(v);
  h.u64(s.scalars.size());
  for (const auto& [name, value] : s.scalars) {  // std::map: name order, as read back
    h.str(name);
    h.f64(value);
  }
  h.str(s.config);
  h.str(s.version);
  return h.value();
}

// The whole-file hash of the header: FNV-1a 64 over 8-byte little-endian words (the last one
// zero-padded), then the byte count as one more word. Word-wise, so that hashing costs little next
// to reading the file; a change of any single word always changes the result.
class FileHash {
 public:
  // Feed the file in order; every call but the last must pass a multiple of 8 bytes.
  void update(const char* p, std::size_t n) {
    bytes_ += n;
    for (; n >= 8; p += 8, n -= 8) mix(load_le(p, 8));
    if (n > 0) mix(load_le(p, n));
  }
  std::uint64_t value() const {
    FileHash h = *this;
    h.mix(bytes_);
    return h.h_;
  }

 private:
  static std::uint64_t load_le(const char* p, std::size_t n) {
    std::uint64_t w = 0;
    for (std::size_t k = 0; k < n; ++k) w |= std::uint64_t{static_cast<unsigned char>(p[k])} << (8 * k);
    return w;
  }
  void mix(std::uint64_t w) {
    h_ ^= w;
    h_ *= 1099511628211ULL;
  }
  std::uint64_t h_ = 14695981039346656037ULL;
  std::uint64_t bytes_ = 0;
};

constexpr std::size_t kHeaderBytes = 512;  // the HDF5 user block: a power of two >= 512
constexpr int kHeaderVersion = 1;
// Plain text, so that `head -c 120 checkpoint.h5` tells what the file is.
constexpr const char* kHeaderFormatWrite =
    "granhydro checkpoint\nheader_version %d\nfile_bytes %llu\nfnv1a64_words %016llx\n";
constexpr const char* kHeaderFormatRead =
    "granhydro checkpoint\nheader_version %d\nfile_bytes %llu\nfnv1a64_words %llx\n";

std::uint64_t hash_bytes(const char* p, std::size_t n) {
  FileHash h;
  h.update(p, n);
  return h.value();
}

// Writes the text header into the (zeroed) user block of a finished file image.
void seal_image(h5::FileImage& image, const std::string& context) {
  if (image.size < kHeaderBytes) h5::fail(context, "HDF5 image is shorter than its user block");
  const std::uint64_t hash = hash_bytes(image.bytes.get() + kHeaderBytes, image.size - kHeaderBytes);
  char header[kHeaderBytes] = {};
  std::snprintf(header, sizeof header, kHeaderFormatWrite, kHeaderVersion, static_cast<unsigned long long>(image.size),
                static_cast<unsigned long long>(hash));
  std::memcpy(image.bytes.get(), header, kHeaderBytes);
}

// Reads exactly n bytes (fewer only at end of file); returns the count, throws on read errors.
std::size_t read_fully(int fd, char* buf, std::size_t n, const std::string& context) {
  std::size_t got = 0;
  while (got < n) {
    const ssize_t r = ::read(fd, buf + got, n - got);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) h5::fail(context, std::string("read failed: ") + std::strerror(errno));
    if (r == 0) break;
    got += static_cast<std::size_t>(r);
  }
  return got;
}

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) (void)::close(fd);
  }
};

// The header's promises: the file has exactly file_bytes bytes and its hash matches.
void verify_envelope(const std::string& path, const std::string& context) {
  const Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (f.fd < 0) h5::fail(context, std::string("open failed: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) h5::fail(context, std::string("fstat failed: ") + std::strerror(errno));
  char header[kHeaderBytes + 1] = {};
  if (read_fully(f.fd, header, kHeaderBytes, context) != kHeaderBytes) {
    h5::fail(context, "file is shorter than its " + std::to_string(kHeaderBytes) + "-byte header");
  }
  int version = 0;
  unsigned long long file_bytes = 0, hash = 0;
  if (std::sscanf(header, kHeaderFormatRead, &version, &file_bytes, &hash) != 3) {
    h5::fail(context, "no granhydro checkpoint header");
  }
  if (version != kHeaderVersion) h5::fail(context, "unknown header_version " + std::to_string(version));
  if (static_cast<unsigned long long>(st.st_size) != file_bytes) {
    h5::fail(context,
             "file has " + std::to_string(st.st_size) + " bytes, its header says " + std::to_string(file_bytes));
  }
  FileHash h;
  const std::size_t chunk = std::size_t{1} << 20;  // a multiple of 8, as FileHash::update needs
  std::unique_ptr<char[]> buf(new char[chunk]);
  for (std::size_t n; (n = read_fully(f.fd, buf.get(), chunk, context)) > 0;) {
    h.update(buf.get(), n);
  }
  if (h.value() != hash) h5::fail(context, "file checksum mismatch");
}

std::string write_context(const std::string& path) { return "checkpoint " + path; }
std::string corrupt_context(const std::string& path) { return "checkpoint " + path + " is corrupt or incomplete"; }

std::size_t expected_size(const CheckpointState& s) {
  return static_cast<std::size_t>(s.nvar) * static_cast<std::size_t>(s.grid.nz) * static_cast<std::size_t>(s.grid.ny) *
         static_cast<std::size_t>(s.grid.nx);
}

void validate_for_write(const CheckpointState& s, const std::string& context) {
  if (s.nvar < 1 || s.grid.nx < 1 || s.grid.ny < 1 || s.grid.nz < 1) {
    throw IoError(context + ": nvar, nx, ny, nz must all be at least 1");
  }
  if (s.conserved.size() != expected_size(s)) {
    throw IoError(context + ": conserved has " + std::to_string(s.conserved.size()) +
                  " values, expected nvar*nz*ny*nx = " + std::to_string(expected_size(s)));
  }
  for (const auto& kv : s.scalars) {
    if (kv.first.empty()) throw IoError(context + ": a scalar has an empty name");
  }
  // HDF5 strings end at the first NUL; refuse what could not come back bit for bit.
  if (s.config.find('\0') != std::string::npos || s.version.find('\0') != std::string::npos) {
    throw IoError(context + ": config and version must not contain NUL characters");
  }
}

void write_members(hid_t root, const CheckpointState& s, const std::string& context) {
  h5::write_attr(root, "format", std::string(kCheckpointFormat), context);
  h5::write_attr(root, "format_version", kCheckpointFormatVersion, context);
  h5::write_attr(root, "nvar", static_cast<std::int64_t>(s.nvar), context);
  h5::write_attr(root, "nx", static_cast<std::int64_t>(s.grid.nx), context);
  h5::write_attr(root, "ny", static_cast<std::int64_t>(s.grid.ny), context);
  h5::write_attr(root, "nz", static_cast<std::int64_t>(s.grid.nz), context);
  h5::write_attr(root, "dx", s.grid.dx, context);
  h5::write_attr(root, "dy", s.grid.dy, context);
  h5::write_attr(root, "dz", s.grid.dz, context);
  h5::write_attr(root, "time", s.time, context);
  h5::write_attr(root, "dt", s.dt, context);
  h5::write_attr(root, "step", static_cast<std::int64_t>(s.step), context);
  h5::write_attr(root, "config", s.config, context);
  h5::write_attr(root, "version", s.version, context);
  h5::write_dataset(root, "conserved",
                    {static_cast<hsize_t>(s.nvar), static_cast<hsize_t>(s.grid.nz), static_cast<hsize_t>(s.grid.ny),
                     static_cast<hsize_t>(s.grid.nx)},
                    s.conserved.data(), context);
  h5::Handle group = h5::create_group(root, "scalars", context);
  for (const auto& [name, value] : s.scalars) h5::write_attr(group.get(), name, value, context);
  h5::check(group.close(), context, "H5Gclose of group scalars");
  // Over the state as given, so that reading verifies the values after all decoding.
  h5::write_attr(root, "checksum", checksum(s), context);
}

// The whole file, built in memory (see h5::create_memory_file for why).
h5::FileImage checkpoint_image(const std::string& name, const CheckpointState& s, const std::string& context) {
  std::size_t bytes = 64 * 1024 + s.conserved.size() * sizeof(double) + s.config.size() + s.version.size();
  for (const auto& kv : s.scalars) bytes += 128 + kv.first.size();
  h5::Handle f = h5::create_memory_file(name, bytes, context, kHeaderBytes);
  write_members(f.get(), s, context);
  h5::FileImage image = h5::close_to_image(f, context, kHeaderBytes);
  seal_image(image, context);
  return image;
}

// ---- reading -----------------------------------------------------------------------------------

int read_count(hid_t root, const char* name, const std::string& context) {
  const std::int64_t v = h5::read_attr_int64(root, name, context);
  if (v < 1 || v > INT_MAX) h5::fail(context, std::string(name) + " = " + std::to_string(v) + " is out of range");
  return static_cast<int>(v);
}

void read_root_attributes(hid_t root, CheckpointState& s, const std::string& context) {
  const std::string format = h5::read_attr_string(root, "format", context);
  if (format != kCheckpointFormat) h5::fail(context, "format is '" + format + "', not a granhydro checkpoint");
  const std::int64_t version = h5::read_attr_int64(root, "format_version", context);
  if (version != kCheckpointFormatVersion) {
    h5::fail(context, "unknown format_version " + std::to_string(version) + " (this build reads " +
                          std::to_string(kCheckpointFormatVersion) + ")");
  }
  s.nvar = read_count(root, "nvar", context);
  s.grid.nx = read_count(root, "nx", context);
  s.grid.ny = read_count(root, "ny", context);
  s.grid.nz = read_count(root, "nz", context);
  s.grid.dx = h5::read_attr_double(root, "dx", context);
  s.grid.dy = h5::read_attr_double(root, "dy", context);
  s.grid.dz = h5::read_attr_double(root, "dz", context);
  s.time = h5::read_attr_double(root, "time", context);
  s.dt = h5::read_attr_double(root, "dt", context);
  s.step = static_cast<long>(h5::read_attr_int64(root, "step", context));
  s.config = h5::read_attr_string(root, "config", context);
  s.version = h5::read_attr_string(root, "version", context);
}

std::string shape_text(const std::vector<hsize_t>& dims) {
  std::string t = "(";
  for (std::size_t k = 0; k < dims.size(); ++k) t += (k ? ", " : "") + std::to_string(dims[k]);
  return t + ")";
}

void read_conserved(hid_t root, CheckpointState& s, const std::string& context) {
  const std::vector<hsize_t> want = {static_cast<hsize_t>(s.nvar), static_cast<hsize_t>(s.grid.nz),
                                     static_cast<hsize_t>(s.grid.ny), static_cast<hsize_t>(s.grid.nx)};
  const std::vector<hsize_t> have = h5::dataset_dims(root, "conserved", context);
  if (have != want) {
    h5::fail(context,
             "conserved has shape " + shape_text(have) + ", expected (nvar, nz, ny, nx) = " + shape_text(want));
  }
  // Sizes come from a possibly damaged file: check their product and the bytes actually stored
  // before allocating or reading anything.
  hsize_t count = 1;
  for (hsize_t d : want) {
    if (count > std::numeric_limits<hsize_t>::max() / sizeof(double) / d) h5::fail(context, "conserved is too large");
    count *= d;
  }
  const hsize_t stored = h5::dataset_storage_bytes(root, "conserved", context);
  if (stored != count * sizeof(double)) {
    h5::fail(context, "conserved stores " + std::to_string(stored) + " bytes, expected " +
                          std::to_string(count * sizeof(double)));
  }
  s.conserved = h5::read_dataset(root, "conserved", context);
}

void read_scalars(hid_t root, CheckpointState& s, const std::string& context) {
  h5::Handle group = h5::open_group(root, "scalars", context);
  for (const std::string& name : h5::attr_names(group.get(), context)) {
    s.scalars[name] = h5::read_attr_double(group.get(), name, context);
  }
}

CheckpointState read_checkpoint_file(const std::string& path, const std::string& context) {
  CheckpointState s;
  h5::Handle f = h5::open_file_readonly(path, context);
  read_root_attributes(f.get(), s, context);
  read_conserved(f.get(), s, context);
  read_scalars(f.get(), s, context);
  const std::uint64_t stored = h5::read_attr_uint64(f.get(), "checksum", context);
  if (stored != checksum(s)) h5::fail(context, "state checksum mismatch");
  return s;
}

}  // namespace

void write_checkpoint(const std::string& path, const CheckpointState& s) {
  const std::string context = write_context(path);
  validate_for_write(s, context);
  const h5::ErrorSilencer silence;
  const h5::FileImage image = checkpoint_image(path + ".tmp", s, context);
  // synced: the file and its name survive a power cut once this returns
  fileutil::replace_file(path, image.bytes.get(), image.size, /*sync=*/true, context);
}

CheckpointState read_checkpoint(const std::string& path) {
  if (::access(path.c_str(), R_OK) != 0) {
    throw IoError("checkpoint " + path + " cannot be read: " + std::strerror(errno));
  }
  verify_envelope(path, corrupt_context(path));
  const h5::ErrorSilencer silence;
  return read_checkpoint_file(path, corrupt_context(path));
}

}  // namespace granhydro
