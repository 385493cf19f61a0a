// What makes a damaged checkpoint show (checkpoint_integrity.hpp): the state checksum over
// every member of the state, and the text header over the whole file's bytes.
#include "checkpoint_integrity.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <utility>

namespace granhydro::checkpoint_file {
namespace {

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

// splitmix64's finaliser: a bijection of 64-bit words in which every input bit moves about half
// of the output bits.
std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// The state's members around its conserved values, in a fixed order.
void hash_shape_and_clock(Fnv1a& h, const CheckpointState& s) {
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
}
void hash_scalars_and_text(Fnv1a& h, const CheckpointState& s) {
  h.u64(s.scalars.size());
  for (const auto& [name, value] : s.scalars) {  // std::map: name order, as read back
    h.str(name);
    h.f64(value);
  }
  h.str(s.config);
  h.str(s.version);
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

// The text header for a file of `size` bytes whose bytes after the header hash to `hash`.
void format_header(char (&header)[kHeaderBytes], std::uint64_t size, std::uint64_t hash) {
  std::memset(header, 0, kHeaderBytes);
  std::snprintf(header, kHeaderBytes, kHeaderFormatWrite, kHeaderVersion, static_cast<unsigned long long>(size),
                static_cast<unsigned long long>(hash));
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

// FileHash of the rest of the file from fd's position on.
std::uint64_t hash_rest(int fd, const std::string& context) {
  FileHash h;
  const std::size_t chunk = std::size_t{1} << 20;  // a multiple of 8, as FileHash::update needs
  std::unique_ptr<char[]> buf(new char[chunk]);
  for (std::size_t n; (n = read_fully(fd, buf.get(), chunk, context)) > 0;) h.update(buf.get(), n);
  return h.value();
}

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) (void)::close(fd);
  }
};

}  // namespace

// The conserved values of a block of the whole array (nvar, nz, ny, nx) as a sum (mod 2^64) over
// its values of a mix of each value's bits with its index in the whole array: any changed,
// swapped or moved value changes the sum, and the blocks' sums add up to the whole array's,
// exactly and in any order, so the checksum does not depend on how many ranks wrote the file.
std::uint64_t conserved_digest(const double* u, int nvar, const GridShape& whole, int ox, int oy, int nx, int ny) {
  std::uint64_t sum = 0;
  std::size_t at = 0;
  for (int v = 0; v < nvar; ++v)
    for (int k = 0; k < whole.nz; ++k)
      for (int j = 0; j < ny; ++j) {
        const std::uint64_t row = ((std::uint64_t(v) * whole.nz + k) * whole.ny + (oy + j)) * whole.nx + ox;
        for (int i = 0; i < nx; ++i) {
          std::uint64_t bits;
          std::memcpy(&bits, &u[at++], sizeof bits);
          sum += mix64(bits ^ mix64(row + i));
        }
      }
  return sum;
}

// Covers every member of the state, so any corrupted or missing value shows; `digest` is
// conserved_digest of the whole array (which s.conserved need not hold: a rank has its block).
std::uint64_t state_checksum(const CheckpointState& s, std::uint64_t digest) {
  Fnv1a h;
  hash_shape_and_clock(h, s);
  h.u64(static_cast<std::uint64_t>(s.nvar) * s.grid.nz * s.grid.ny * s.grid.nx);
  h.u64(digest);
  hash_scalars_and_text(h, s);
  return h.value();
}

std::uint64_t state_checksum(const CheckpointState& s) {
  return state_checksum(s, conserved_digest(s.conserved.data(), s.nvar, s.grid, 0, 0, s.grid.nx, s.grid.ny));
}

// Format 1's: the same members with the conserved values streamed in array order.
std::uint64_t state_checksum_format1(const CheckpointState& s) {
  Fnv1a h;
  hash_shape_and_clock(h, s);
  h.u64(s.conserved.size());
  for (double v : s.conserved) h.f64(v);
  hash_scalars_and_text(h, s);
  return h.value();
}

// Writes the text header into the (zeroed) user block of a finished file image.
void seal_image(h5::FileImage& image, const std::string& context) {
  if (image.size < kHeaderBytes) h5::fail(context, "HDF5 image is shorter than its user block");
  char header[kHeaderBytes];
  format_header(header, image.size, hash_bytes(image.bytes.get() + kHeaderBytes, image.size - kHeaderBytes));
  std::memcpy(image.bytes.get(), header, kHeaderBytes);
}

// The header written into the user block of a finished file on disk (MPI-IO wrote it), reading
// the file once to hash it; then fsync.
void seal_file(const std::string& file, const std::string& context) {
  Fd f{::open(file.c_str(), O_RDWR | O_CLOEXEC)};
  if (f.fd < 0) h5::fail(context, "open of " + file + " failed: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) h5::fail(context, std::string("fstat failed: ") + std::strerror(errno));
  if (static_cast<std::size_t>(st.st_size) < kHeaderBytes) h5::fail(context, file + " is shorter than its user block");
  if (::lseek(f.fd, static_cast<off_t>(kHeaderBytes), SEEK_SET) < 0)
    h5::fail(context, std::string("lseek failed: ") + std::strerror(errno));
  char header[kHeaderBytes];
  format_header(header, static_cast<std::uint64_t>(st.st_size), hash_rest(f.fd, context));
  if (::pwrite(f.fd, header, kHeaderBytes, 0) != static_cast<ssize_t>(kHeaderBytes))
    h5::fail(context, "writing the header of " + file + " failed: " + std::strerror(errno));
  if (::fsync(f.fd) != 0) h5::fail(context, "fsync of " + file + " failed: " + std::strerror(errno));
  const int fd = std::exchange(f.fd, -1);
  if (::close(fd) != 0) h5::fail(context, "close of " + file + " failed: " + std::strerror(errno));
}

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
  if (hash_rest(f.fd, context) != hash) h5::fail(context, "file checksum mismatch");
}

}  // namespace granhydro::checkpoint_file
