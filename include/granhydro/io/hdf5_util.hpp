#pragma once
// Thin, checked helpers over the HDF5 C API shared by snapshots and checkpoints.
//
// Every HDF5 call that can fail goes through check()/checked(): a negative return becomes an
// IoError naming the file, the operation and HDF5's innermost error message, so that a full disk
// or a corrupt file surfaces as an exception instead of a silently short file. Handles are owned
// by h5::Handle (RAII), so an exception closes everything that was opened on the way.
#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "granhydro/io/io_error.hpp"

namespace granhydro::h5 {

// Owns one hid_t and the H5?close function that releases it.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle();

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Close now and report the result: H5Fclose is where buffered data reaches the disk, so its
  // failure (disk full) must not be swallowed by a destructor.
  herr_t close();

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Turns off HDF5's automatic printing of its error stack for the lifetime of the object (we turn
// the stack into IoError messages ourselves) and restores the previous handler afterwards.
class ErrorSilencer {
 public:
  ErrorSilencer();
  ~ErrorSilencer();
  ErrorSilencer(const ErrorSilencer&) = delete;
  ErrorSilencer& operator=(const ErrorSilencer&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
  bool saved_ = false;
};

// The innermost message of HDF5's current error stack (empty if none); clears the stack.
std::string last_error_message();

// Throw IoError("<context>: <what> failed (<HDF5 message>)") if status < 0.
void check(herr_t status, const std::string& context, const std::string& what);
// Same for calls returning an id; wraps a valid id into a Handle.
Handle checked(hid_t id, Handle::Closer closer, const std::string& context, const std::string& what);
[[noreturn]] void fail(const std::string& context, const std::string& what);

// While a hook is set (on this thread), fail() and check() hand their message to it instead of
// throwing, and it must not return: for a file written by several ranks together, where
// unwinding would close handles (collective calls) on this rank alone and leave the others
// waiting forever (io/hdf5_parallel.hpp's AbortRanksOnError ends them all instead).
using FailureHook = void (*)(const std::string& message, int comm);
void set_failure_hook(FailureHook hook, int comm);

// Files written by granhydro are built in memory (HDF5's core driver, no backing store) and
// written out by fileutil::write_file. HDF5 1.10's H5Fclose, if its final flush fails (full
// disk), frees the file but keeps its id, and the library then crashes at exit; a memory file's
// close does no I/O, so every disk error is a plain write(2) error that we report and survive.
// expected_bytes sizes the buffer so that it grows at most rarely. userblock > 0 (a power of two
// >= 512) reserves that many bytes at the start of the file that HDF5 ignores.
Handle create_memory_file(const std::string& name, std::size_t expected_bytes, const std::string& context,
                          hsize_t userblock = 0);
// The complete file: flushes, copies the image out, closes the memory file. H5Fget_file_image
// leaves out the user block, so `userblock` zeroed bytes are put in front for it.
struct FileImage {
  std::unique_ptr<char[]> bytes;
  std::size_t size = 0;
};
FileImage close_to_image(Handle& file, const std::string& context, std::size_t userblock = 0);
Handle open_file_readonly(const std::string& file, const std::string& context);

Handle create_group(hid_t loc, const std::string& name, const std::string& context);
Handle open_group(hid_t loc, const std::string& name, const std::string& context);
bool link_exists(hid_t loc, const std::string& name);
bool attr_exists(hid_t obj, const std::string& name);

// Scalar attributes. Strings are variable-length UTF-8 (no 64 KiB attribute limit, and h5py reads
// them as str).
void write_attr(hid_t obj, const std::string& name, double v, const std::string& context);
void write_attr(hid_t obj, const std::string& name, std::int64_t v, const std::string& context);
void write_attr(hid_t obj, const std::string& name, int v, const std::string& context);
void write_attr(hid_t obj, const std::string& name, std::uint64_t v, const std::string& context);
void write_attr(hid_t obj, const std::string& name, const std::string& v, const std::string& context);

// Readers insist on a scalar (one-element) attribute of the right type class, so a foreign or
// damaged file cannot make H5Aread write past the end of the destination.
double read_attr_double(hid_t obj, const std::string& name, const std::string& context);
std::int64_t read_attr_int64(hid_t obj, const std::string& name, const std::string& context);
std::uint64_t read_attr_uint64(hid_t obj, const std::string& name, const std::string& context);
std::string read_attr_string(hid_t obj, const std::string& name, const std::string& context);
// Names of all attributes of obj, in name order.
std::vector<std::string> attr_names(hid_t obj, const std::string& context);

// float64 datasets (contiguous, little-endian IEEE in the file).
void write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const double* data,
                   const std::string& context);
std::vector<hsize_t> dataset_dims(hid_t loc, const std::string& name, const std::string& context);
// Bytes allocated in the file for the dataset's data (0 if never written).
hsize_t dataset_storage_bytes(hid_t loc, const std::string& name, const std::string& context);
// One block of a dataset: count values from offset in each dimension (C order), an independent
// read (no MPI), so each rank of a decomposed run can read its own part of a file.
std::vector<double> read_dataset_block(hid_t loc, const std::string& name, const std::vector<hsize_t>& offset,
                                       const std::vector<hsize_t>& count, const std::string& context);

// Reads the whole dataset; dims (if given) receives its shape.
std::vector<double> read_dataset(hid_t loc, const std::string& name, const std::string& context,
                                 std::vector<hsize_t>* dims = nullptr);

}  // namespace granhydro::h5
