// Reading checkpoints (the layout and the writing: checkpoint.cpp). Reading checks the header's
// size and hash before HDF5 parses anything: HDF5 1.10 can crash or hang on damaged metadata, so a
// damaged file must never reach it. Format 1's files (a streamed state checksum) still restart.
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

#include "checkpoint_integrity.hpp"
#include "granhydro/io/checkpoint.hpp"
#include "granhydro/io/hdf5_parallel.hpp"
#include "granhydro/io/hdf5_util.hpp"

namespace granhydro {
using namespace checkpoint_file;  // this file only: the format's names, unqualified

namespace {

std::string corrupt_context(const std::string& path) { return "checkpoint " + path + " is corrupt or incomplete"; }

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
