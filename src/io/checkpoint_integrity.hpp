#pragma once
// What the checkpoint writer (checkpoint.cpp) and reader (checkpoint_read.cpp) agree on, so that a
// damaged file shows before its values are trusted: the format's name and version, the state
// checksum stored in the file, and the text header in the HDF5 user block over the file's bytes.
// Internal to io/.
#include <cstddef>
#include <cstdint>
#include <string>

#include "granhydro/io/checkpoint.hpp"
#include "granhydro/io/hdf5_util.hpp"

namespace granhydro::checkpoint_file {

constexpr const char* kCheckpointFormat = "granhydro-checkpoint";
// 2: the state checksum takes the conserved values as a sum over cells (conserved_digest), so
// that ranks holding blocks of the state compute it together; 1 (read only): one FNV-1a stream.
constexpr std::int64_t kCheckpointFormatVersion = 2;

constexpr std::size_t kHeaderBytes = 512;  // the HDF5 user block: a power of two >= 512

// The conserved values of the block (ox, oy, nx, ny) of the whole array (nvar, nz, ny, nx) as a
// sum over its values; the blocks' digests add up to the whole array's.
std::uint64_t conserved_digest(const double* u, int nvar, const GridShape& whole, int ox, int oy, int nx, int ny);
// The checksum of every member of the state, its conserved values given by `digest` (of the whole
// array), or by s.conserved when that holds the whole array.
std::uint64_t state_checksum(const CheckpointState& s, std::uint64_t digest);
std::uint64_t state_checksum(const CheckpointState& s);
// Format 1's checksum, for the files written before format 2.
std::uint64_t state_checksum_format1(const CheckpointState& s);

// The text header written into the user block: of a file image in memory, or of a finished file
// on disk (then fsync'ed).
void seal_image(h5::FileImage& image, const std::string& context);
void seal_file(const std::string& file, const std::string& context);
// Throws IoError (placed at `context`) unless the file at `path` has the size and the hash its
// header promises.
void verify_envelope(const std::string& path, const std::string& context);

}  // namespace granhydro::checkpoint_file
