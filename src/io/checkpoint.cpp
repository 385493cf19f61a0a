// Crash-safe checkpoints. Layout (see docs/output.md):
//   /            attributes format ("granhydro-checkpoint"), format_version, nvar, nx, ny, nz
//                (int64), dx, dy, dz, time, dt (float64), step (int64), config, version (strings),
//                checksum (uint64, FNV-1a 64 over the state, see state_checksum())
//   /conserved   float64 (nvar, nz, ny, nx)
//   /scalars     group; one float64 attribute per entry of CheckpointState::scalars
//   bytes 0..511 a text header in the HDF5 user block (ignored by HDF5 and h5py):
//                "granhydro checkpoint\nheader_version 1\nfile_bytes N\nfnv1a64_words H\n", NUL padded;
//                N is the file's size, H a hash of bytes 512..N-1 (see FileHash)
// Protocol: build the file in memory, write it to path.tmp, fsync, close, rename over path, fsync
// the directory. A kill or power cut at any moment leaves the old or the new complete checkpoint.
// A decomposed run with a parallel HDF5 (write_checkpoint_block) writes path.tmp through MPI-IO,
// each rank its block of /conserved, and rank 0 then seals the header in place, fsyncs and renames.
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
#include <utility>

#include "granhydro/io/durable_file.hpp"
#include "granhydro/io/hdf5_parallel.hpp"
#include "granhydro/io/hdf5_util.hpp"

namespace granhydro {

namespace {

constexpr const char* kCheckpointFormat = "granhydro-checkpoint";
// 2: the state checksum takes the conserved values as a sum over cells (conserved_digest), so
// that ranks holding blocks of the state compute it together; 1 (read only): one FNV-1a stream.
constexpr std::int64_t kCheckpointFormatVersion = 2;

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

// The text header for a file of `size` bytes whose bytes after the header hash to `hash`.
void format_header(char (&header)[kHeaderBytes], std::uint64_t size, std::uint64_t hash) {
  std::memset(header, 0, kHeaderBytes);
  std::snprintf(header, kHeaderBytes, kHeaderFormatWrite, kHeaderVersion, static_cast<unsigned long long>(size),
                static_cast<unsigned long long>(hash));
}

// Writes the text header into the (zeroed) user block of a finished file image.
void seal_image(h5::FileImage& image, const std::string& context) {
  if (image.size < kHeaderBytes) h5::fail(context, "HDF5 image is shorter than its user block");
  char header[kHeaderBytes];
  format_header(header, image.size, hash_bytes(image.bytes.get() + kHeaderBytes, image.size - kHeaderBytes));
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

std::string write_context(const std::string& path) { return "checkpoint " + path; }
std::string corrupt_context(const std::string& path) { return "checkpoint " + path + " is corrupt or incomplete"; }

std::size_t expected_size(const CheckpointState& s) {
  return static_cast<std::size_t>(s.nvar) * static_cast<std::size_t>(s.grid.nz) * static_cast<std::size_t>(s.grid.ny) *
         static_cast<std::size_t>(s.grid.nx);
}

// `values`: how many conserved values this writer holds (all of them, or its block's).
void validate_for_write(const CheckpointState& s, std::size_t values, const std::string& what,
                        const std::string& context) {
  if (s.nvar < 1 || s.grid.nx < 1 || s.grid.ny < 1 || s.grid.nz < 1) {
    throw IoError(context + ": nvar, nx, ny, nz must all be at least 1");
  }
  if (s.conserved.size() != values) {
    throw IoError(context + ": conserved has " + std::to_string(s.conserved.size()) + " values, expected " + what +
                  " = " + std::to_string(values));
  }
  for (const auto& kv : s.scalars) {
    if (kv.first.empty()) throw IoError(context + ": a scalar has an empty name");
  }
  // HDF5 strings end at the first NUL; refuse what could not come back bit for bit.
  if (s.config.find('\0') != std::string::npos || s.version.find('\0') != std::string::npos) {
    throw IoError(context + ": config and version must not contain NUL characters");
  }
}

// Everything but /conserved, which write_conserved(root, dims) writes (whole or by blocks), and
// the state checksum, computed by the caller (over the whole array, from every block).
template <class WriteConserved>
void write_members(hid_t root, const CheckpointState& s, std::uint64_t checksum, WriteConserved write_conserved,
                   const std::string& context) {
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
  write_conserved(root, std::vector<hsize_t>{static_cast<hsize_t>(s.nvar), static_cast<hsize_t>(s.grid.nz),
                                             static_cast<hsize_t>(s.grid.ny), static_cast<hsize_t>(s.grid.nx)});
  h5::Handle group = h5::create_group(root, "scalars", context);
  for (const auto& [name, value] : s.scalars) h5::write_attr(group.get(), name, value, context);
  h5::check(group.close(), context, "H5Gclose of group scalars");
  // Over the state as given, so that reading verifies the values after all decoding.
  h5::write_attr(root, "checksum", checksum, context);
}

// The whole file, built in memory (see h5::create_memory_file for why).
h5::FileImage checkpoint_image(const std::string& name, const CheckpointState& s, const std::string& context) {
  std::size_t bytes = 64 * 1024 + s.conserved.size() * sizeof(double) + s.config.size() + s.version.size();
  for (const auto& kv : s.scalars) bytes += 128 + kv.first.size();
  h5::Handle f = h5::create_memory_file(name, bytes, context, kHeaderBytes);
  const auto whole = [&](hid_t loc, const std::vector<hsize_t>& dims) {
    h5::write_dataset(loc, "conserved", dims, s.conserved.data(), context);
  };
  write_members(f.get(), s, state_checksum(s), whole, context);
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
  if (version != kCheckpointFormatVersion && version != 1) {
    h5::fail(context, "unknown format_version " + std::to_string(version) + " (this build reads 1 to " +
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

// The shape and stored size of /conserved are the ones the attributes promise.
void check_conserved(hid_t root, const CheckpointState& s, const std::string& context) {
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
  check_conserved(f.get(), s, context);
  s.conserved = h5::read_dataset(f.get(), "conserved", context);
  read_scalars(f.get(), s, context);
  const std::uint64_t stored = h5::read_attr_uint64(f.get(), "checksum", context);
  const std::int64_t format = h5::read_attr_int64(f.get(), "format_version", context);
  if (stored != (format == 1 ? state_checksum_format1(s) : state_checksum(s)))
    h5::fail(context, "state checksum mismatch");
  return s;
}

// This rank's block of /conserved into s.conserved, and what verifying the state checksum over
// the whole array needs: the stored checksum and this block's digest (no collective call here, so
// that a rank failing on its own cannot leave the others in one). Format 1 (a streamed checksum)
// is read whole, verified, and cut.
struct BlockRead {
  bool verified = false;  // format 1: checked whole already
  std::uint64_t stored = 0, digest = 0;
};

BlockRead read_block_of_file(const std::string& path, const FileBlock& block, CheckpointState& s,
                             const std::string& context) {
  h5::Handle f = h5::open_file_readonly(path, context);
  BlockRead r;
  r.stored = h5::read_attr_uint64(f.get(), "checksum", context);
  if (h5::read_attr_int64(f.get(), "format_version", context) == 1) {
    s = read_checkpoint_file(path, context);
    std::vector<double> mine;
    mine.reserve(static_cast<std::size_t>(s.nvar) * s.grid.nz * block.ny * block.nx);
    for (int v = 0; v < s.nvar; ++v)
      for (int k = 0; k < s.grid.nz; ++k)
        for (int j = 0; j < block.ny; ++j) {
          const std::size_t row = ((std::size_t(v) * s.grid.nz + k) * s.grid.ny + block.oy + j) * s.grid.nx + block.ox;
          mine.insert(mine.end(), s.conserved.begin() + row, s.conserved.begin() + row + block.nx);
        }
    s.conserved = std::move(mine);
    r.verified = true;
    return r;
  }
  s.conserved =
      h5::read_dataset_block(f.get(), "conserved", {0, 0, hsize_t(block.oy), hsize_t(block.ox)},
                             {hsize_t(s.nvar), hsize_t(s.grid.nz), hsize_t(block.ny), hsize_t(block.nx)}, context);
  r.digest = conserved_digest(s.conserved.data(), s.nvar, s.grid, block.ox, block.oy, block.nx, block.ny);
  return r;
}

// Every rank of comm learns whether any failed (`why` non-empty) and throws if one did, with its
// own message or, where it had none, a pointer to the rank that had: a verdict every rank shares,
// so none is left waiting in a collective call the others never reach.
void agree(const std::string& why, int comm, const std::string& context) {
  if (h5::sum_over_ranks(why.empty() ? 0 : 1, comm) == 0) return;
  throw IoError(why.empty() ? context + ": another rank could not read it" : why);
}

}  // namespace

void write_checkpoint(const std::string& path, const CheckpointState& s) {
  const std::string context = write_context(path);
  validate_for_write(s, expected_size(s), "nvar*nz*ny*nx", context);
  const h5::ErrorSilencer silence;
  const h5::FileImage image = checkpoint_image(path + ".tmp", s, context);
  // synced: the file and its name survive a power cut once this returns
  fileutil::replace_file(path, image.bytes.get(), image.size, /*sync=*/true, context);
}

void write_checkpoint_block(const std::string& path, const FileBlock& block, const CheckpointState& s) {
  const std::string context = write_context(path);
  validate_block(block, context);
  if (block.whole.nx != s.grid.nx || block.whole.ny != s.grid.ny || block.whole.nz != s.grid.nz)
    throw IoError(context + ": the block's whole grid is not the state's");
  const std::size_t values = static_cast<std::size_t>(s.nvar) * s.grid.nz * block.ny * block.nx;
  validate_for_write(s, values, "nvar*nz*(block ny)*(block nx)", context);
  const h5::ErrorSilencer silence;
  const std::uint64_t digest = h5::sum_over_ranks(
      conserved_digest(s.conserved.data(), s.nvar, s.grid, block.ox, block.oy, block.nx, block.ny), block.comm);
  const h5::Block b{{hsize_t(s.nvar), hsize_t(s.grid.nz), hsize_t(s.grid.ny), hsize_t(s.grid.nx)},
                    {0, 0, hsize_t(block.oy), hsize_t(block.ox)},
                    {hsize_t(s.nvar), hsize_t(s.grid.nz), hsize_t(block.ny), hsize_t(block.nx)}};
  const auto by_blocks = [&](hid_t loc, const std::vector<hsize_t>&) {
    h5::write_dataset_block(loc, "conserved", b, s.conserved.data(), context);
  };
  const std::string tmp = path + ".tmp";
  {
    const h5::AbortRanksOnError collective(block.comm);
    h5::Handle f = h5::create_parallel_file(tmp, block.comm, context, kHeaderBytes);
    write_members(f.get(), s, state_checksum(s, digest), by_blocks, context);
    // MPI_File_sync on every rank: their blocks are on the storage, not in their caches, before
    // rank 0 reads the file back to hash it
    h5::check(H5Fflush(f.get(), H5F_SCOPE_GLOBAL), context, "H5Fflush (MPI-IO) of " + tmp);
    h5::check(f.close(), context, "H5Fclose (MPI-IO) of " + tmp);
    h5::barrier(block.comm);
  }
  if (h5::rank_in(block.comm) != 0) return;
  seal_file(tmp, context);
  fileutil::rename_into_place(tmp, path, context);
  fileutil::fsync_parent_directory(path, context);
}

CheckpointState read_checkpoint_meta(const std::string& path, int comm) {
  const std::string context = corrupt_context(path);
  std::string why;
  if (h5::rank_in(comm) == 0) {  // the file's header and hash: read once, by rank 0
    if (::access(path.c_str(), R_OK) != 0) {
      why = "checkpoint " + path + " cannot be read: " + std::strerror(errno);
    } else {
      try {
        verify_envelope(path, context);
      } catch (const IoError& e) {
        why = e.what();
      }
    }
  }
  agree(why, comm, context);
  CheckpointState s;
  try {
    const h5::ErrorSilencer silence;
    h5::Handle f = h5::open_file_readonly(path, context);
    read_root_attributes(f.get(), s, context);
    check_conserved(f.get(), s, context);
    read_scalars(f.get(), s, context);
  } catch (const IoError& e) {
    why = e.what();
  }
  agree(why, comm, context);
  return s;
}

void read_checkpoint_block(const std::string& path, const FileBlock& block, CheckpointState& s) {
  const std::string context = corrupt_context(path);
  validate_block(block, context);
  if (block.whole.nx != s.grid.nx || block.whole.ny != s.grid.ny || block.whole.nz != s.grid.nz)
    throw IoError(context + ": the block's whole grid is not the checkpoint's");
  std::string why;
  BlockRead r;
  try {
    const h5::ErrorSilencer silence;
    r = read_block_of_file(path, block, s, context);
  } catch (const IoError& e) {
    why = e.what();
  }
  agree(why, block.comm, context);
  if (r.verified) return;
  // the same sum, so the same verdict, on every rank
  if (r.stored != state_checksum(s, h5::sum_over_ranks(r.digest, block.comm)))
    throw IoError(context + ": state checksum mismatch");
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
