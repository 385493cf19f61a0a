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
// Reading (checkpoint_read.cpp) and the checksums and header both sides agree on
// (checkpoint_integrity.cpp) live beside this file.
#include "granhydro/io/checkpoint.hpp"

#include <cstdint>
#include <cstring>

#include "checkpoint_integrity.hpp"
#include "granhydro/io/durable_file.hpp"
#include "granhydro/io/hdf5_parallel.hpp"
#include "granhydro/io/hdf5_util.hpp"

namespace granhydro {
using namespace checkpoint_file;  // this file only: the format's names, unqualified

namespace {

std::string write_context(const std::string& path) { return "checkpoint " + path; }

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

}  // namespace granhydro
