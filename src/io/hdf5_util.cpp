#include "granhydro/io/hdf5_util.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <utility>

namespace granhydro::h5 {

// ---- Handle ------------------------------------------------------------------------------------

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    if (valid()) closer_(id_);
    id_ = std::exchange(o.id_, H5I_INVALID_HID);
    closer_ = o.closer_;
  }
  return *this;
}

Handle::~Handle() {
  // A destructor runs when the result no longer matters (success paths close explicitly and check),
  // so the status is deliberately ignored here.
  if (valid()) (void)closer_(id_);
}

herr_t Handle::close() {
  if (!valid()) return 0;
  const herr_t status = closer_(id_);
  // Even a failed close leaves the id unusable; never close it a second time.
  id_ = H5I_INVALID_HID;
  return status;
}

// ---- errors ------------------------------------------------------------------------------------

ErrorSilencer::ErrorSilencer() {
  saved_ = H5Eget_auto2(H5E_DEFAULT, &func_, &data_) >= 0;
  (void)H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

ErrorSilencer::~ErrorSilencer() {
  if (saved_) (void)H5Eset_auto2(H5E_DEFAULT, func_, data_);
}

namespace {
herr_t innermost_error(unsigned n, const H5E_error2_t* err, void* out) {
  // Walking upward, entry 0 is the function that detected the error: the most specific message
  // ("file write failed ... errno = 28, error message = 'No space left on device'").
  if (n == 0 && err != nullptr && err->desc != nullptr) {
    *static_cast<std::string*>(out) = std::string(err->func_name ? err->func_name : "?") + ": " + err->desc;
  }
  return 0;
}
}  // namespace

std::string last_error_message() {
  std::string msg;
  (void)H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost_error, &msg);
  (void)H5Eclear2(H5E_DEFAULT);
  constexpr std::size_t kMax = 300;  // HDF5's write-failure text lists buffers and offsets
  if (msg.size() > kMax) msg = msg.substr(0, kMax) + "...";
  return msg;
}

namespace {
thread_local FailureHook g_failure_hook = nullptr;
thread_local int g_failure_comm = -1;
}  // namespace

void set_failure_hook(FailureHook hook, int comm) {
  g_failure_hook = hook;
  g_failure_comm = comm;
}

void fail(const std::string& context, const std::string& what) {
  const std::string message = context + ": " + what;
  if (g_failure_hook != nullptr) g_failure_hook(message, g_failure_comm);
  throw IoError(message);
}

void check(herr_t status, const std::string& context, const std::string& what) {
  if (status >= 0) return;
  const std::string detail = last_error_message();
  fail(context, what + " failed" + (detail.empty() ? "" : " (" + detail + ")"));
}

Handle checked(hid_t id, Handle::Closer closer, const std::string& context, const std::string& what) {
  if (id < 0) check(-1, context, what);
  return Handle(id, closer);
}

// ---- files and groups --------------------------------------------------------------------------

Handle create_memory_file(const std::string& name, std::size_t expected_bytes, const std::string& context,
                          hsize_t userblock) {
  Handle fcpl = checked(H5Pcreate(H5P_FILE_CREATE), H5Pclose, context, "H5Pcreate(file creation)");
  if (userblock > 0) check(H5Pset_userblock(fcpl.get(), userblock), context, "H5Pset_userblock");
  Handle fapl = checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, context, "H5Pcreate(file access)");
  constexpr std::size_t kMinIncrement = 1 << 16;
  const std::size_t increment = expected_bytes < kMinIncrement ? kMinIncrement : expected_bytes;
  check(H5Pset_fapl_core(fapl.get(), increment, /*backing_store=*/0), context, "H5Pset_fapl_core");
  // SEMI: H5Fclose fails if an object is still open instead of silently keeping the file open,
  // so a leaked handle cannot leave part of the file out of the image.
  check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_SEMI), context, "H5Pset_fclose_degree");
  return checked(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose, context,
                 "H5Fcreate (in memory) of " + name);
}

FileImage close_to_image(Handle& file, const std::string& context, std::size_t userblock) {
  check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), context, "H5Fflush");
  const ssize_t size = H5Fget_file_image(file.get(), nullptr, 0);
  check(size < 0 ? -1 : 0, context, "H5Fget_file_image (size)");
  FileImage image;
  image.size = userblock + static_cast<std::size_t>(size);
  image.bytes.reset(new char[image.size]);  // not value-initialised: all but the user block is overwritten
  std::memset(image.bytes.get(), 0, userblock);
  const ssize_t got = H5Fget_file_image(file.get(), image.bytes.get() + userblock, static_cast<std::size_t>(size));
  check(got < 0 ? -1 : 0, context, "H5Fget_file_image");
  if (got != size) fail(context, "H5Fget_file_image returned a short image");
  check(file.close(), context, "H5Fclose");
  return image;
}

Handle open_file_readonly(const std::string& file, const std::string& context) {
  return checked(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, context, "H5Fopen of " + file);
}

Handle create_group(hid_t loc, const std::string& name, const std::string& context) {
  return checked(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, context,
                 "H5Gcreate of group " + name);
}

Handle open_group(hid_t loc, const std::string& name, const std::string& context) {
  if (!link_exists(loc, name)) fail(context, "group " + name + " is missing");
  return checked(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), H5Gclose, context, "H5Gopen of group " + name);
}

bool link_exists(hid_t loc, const std::string& name) { return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0; }

bool attr_exists(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }

// ---- attributes --------------------------------------------------------------------------------

namespace {

void write_scalar_attr(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type, const void* value,
                       const std::string& context) {
  const std::string what = "attribute " + name;
  Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, context, "H5Screate for " + what);
  Handle attr = checked(H5Acreate2(obj, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                        context, "H5Acreate of " + what);
  check(H5Awrite(attr.get(), mem_type, value), context, "H5Awrite of " + what);
  check(attr.close(), context, "H5Aclose of " + what);
}

Handle vlen_string_type(const std::string& context) {
  Handle type = checked(H5Tcopy(H5T_C_S1), H5Tclose, context, "H5Tcopy(string)");
  check(H5Tset_size(type.get(), H5T_VARIABLE), context, "H5Tset_size(variable)");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), context, "H5Tset_cset(UTF-8)");
  return type;
}

// Opens attribute `name`, checks it holds exactly one element of type class `cls`.
Handle open_scalar_attr(hid_t obj, const std::string& name, H5T_class_t cls, const std::string& context,
                        Handle* type_out = nullptr) {
  const std::string what = "attribute " + name;
  if (!attr_exists(obj, name)) fail(context, what + " is missing");
  Handle attr = checked(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, context, "H5Aopen of " + what);
  Handle space = checked(H5Aget_space(attr.get()), H5Sclose, context, "H5Aget_space of " + what);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) fail(context, what + " is not a scalar");
  Handle type = checked(H5Aget_type(attr.get()), H5Tclose, context, "H5Aget_type of " + what);
  if (H5Tget_class(type.get()) != cls) fail(context, what + " has the wrong type");
  if (type_out != nullptr) *type_out = std::move(type);
  return attr;
}

template <class T>
T read_numeric_attr(hid_t obj, const std::string& name, H5T_class_t cls, hid_t mem_type, const std::string& context) {
  Handle attr = open_scalar_attr(obj, name, cls, context);
  T value{};
  check(H5Aread(attr.get(), mem_type, &value), context, "H5Aread of attribute " + name);
  return value;
}

}  // namespace

void write_attr(hid_t obj, const std::string& name, double v, const std::string& context) {
  write_scalar_attr(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v, context);
}
void write_attr(hid_t obj, const std::string& name, std::int64_t v, const std::string& context) {
  write_scalar_attr(obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &v, context);
}
void write_attr(hid_t obj, const std::string& name, int v, const std::string& context) {
  write_scalar_attr(obj, name, H5T_STD_I32LE, H5T_NATIVE_INT, &v, context);
}
void write_attr(hid_t obj, const std::string& name, std::uint64_t v, const std::string& context) {
  write_scalar_attr(obj, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &v, context);
}
void write_attr(hid_t obj, const std::string& name, const std::string& v, const std::string& context) {
  Handle type = vlen_string_type(context);
  const char* p = v.c_str();
  write_scalar_attr(obj, name, type.get(), type.get(), &p, context);
}

double read_attr_double(hid_t obj, const std::string& name, const std::string& context) {
  return read_numeric_attr<double>(obj, name, H5T_FLOAT, H5T_NATIVE_DOUBLE, context);
}
std::int64_t read_attr_int64(hid_t obj, const std::string& name, const std::string& context) {
  return read_numeric_attr<std::int64_t>(obj, name, H5T_INTEGER, H5T_NATIVE_INT64, context);
}
std::uint64_t read_attr_uint64(hid_t obj, const std::string& name, const std::string& context) {
  return read_numeric_attr<std::uint64_t>(obj, name, H5T_INTEGER, H5T_NATIVE_UINT64, context);
}

std::string read_attr_string(hid_t obj, const std::string& name, const std::string& context) {
  Handle type;
  Handle attr = open_scalar_attr(obj, name, H5T_STRING, context, &type);
  const std::string what = "H5Aread of attribute " + name;
  const htri_t is_vlen = H5Tis_variable_str(type.get());
  check(is_vlen, context, "H5Tis_variable_str of attribute " + name);
  if (is_vlen > 0) {
    Handle mem = vlen_string_type(context);
    char* p = nullptr;
    check(H5Aread(attr.get(), mem.get(), &p), context, what);
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  // Fixed length (written by other tools): read the raw bytes, stop at the first NUL padding.
  const size_t size = H5Tget_size(type.get());
  if (size == 0) fail(context, "attribute " + name + " has an invalid string size");
  std::string s(size, '\0');
  check(H5Aread(attr.get(), type.get(), s.data()), context, what);
  s.resize(s.find('\0') == std::string::npos ? size : s.find('\0'));
  return s;
}

namespace {
herr_t collect_attr_name(hid_t, const char* name, const H5A_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> attr_names(hid_t obj, const std::string& context) {
  std::vector<std::string> names;
  hsize_t idx = 0;
  check(H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_attr_name, &names), context, "H5Aiterate");
  return names;
}

// ---- datasets ----------------------------------------------------------------------------------

void write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const double* data,
                   const std::string& context) {
  const std::string what = "dataset " + name;
  Handle space = checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose, context,
                         "H5Screate_simple for " + what);
  Handle dset =
      checked(H5Dcreate2(loc, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
              H5Dclose, context, "H5Dcreate of " + what);
  check(H5Dwrite(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), context, "H5Dwrite of " + what);
  check(dset.close(), context, "H5Dclose of " + what);
}

namespace {
Handle open_dataset(hid_t loc, const std::string& name, const std::string& context) {
  if (!link_exists(loc, name)) fail(context, "dataset " + name + " is missing");
  return checked(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose, context, "H5Dopen of dataset " + name);
}

std::vector<hsize_t> dims_of(hid_t dset, const std::string& name, const std::string& context) {
  Handle space = checked(H5Dget_space(dset), H5Sclose, context, "H5Dget_space of dataset " + name);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0 || rank > H5S_MAX_RANK) fail(context, "dataset " + name + " has an invalid rank");
  std::vector<hsize_t> dims(static_cast<size_t>(rank));
  check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), context,
        "H5Sget_simple_extent_dims of dataset " + name);
  return dims;
}
}  // namespace

std::vector<hsize_t> dataset_dims(hid_t loc, const std::string& name, const std::string& context) {
  Handle dset = open_dataset(loc, name, context);
  return dims_of(dset.get(), name, context);
}

hsize_t dataset_storage_bytes(hid_t loc, const std::string& name, const std::string& context) {
  Handle dset = open_dataset(loc, name, context);
  return H5Dget_storage_size(dset.get());
}

std::vector<double> read_dataset(hid_t loc, const std::string& name, const std::string& context,
                                 std::vector<hsize_t>* dims) {
  const std::string what = "dataset " + name;
  Handle dset = open_dataset(loc, name, context);
  Handle type = checked(H5Dget_type(dset.get()), H5Tclose, context, "H5Dget_type of " + what);
  if (H5Tget_class(type.get()) != H5T_FLOAT) fail(context, what + " is not floating point");
  const std::vector<hsize_t> shape = dims_of(dset.get(), name, context);
  hsize_t count = 1;
  for (hsize_t d : shape) {
    if (d != 0 && count > std::numeric_limits<hsize_t>::max() / sizeof(double) / d) {
      fail(context, what + " has an impossible shape");
    }
    count *= d;
  }
  std::vector<double> data(static_cast<size_t>(count));
  if (count > 0) {
    check(H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), context,
          "H5Dread of " + what);
  }
  if (dims != nullptr) *dims = shape;
  return data;
}

std::vector<double> read_dataset_block(hid_t loc, const std::string& name, const std::vector<hsize_t>& offset,
                                       const std::vector<hsize_t>& count, const std::string& context) {
  const std::string what = "dataset " + name;
  Handle dset = open_dataset(loc, name, context);
  Handle type = checked(H5Dget_type(dset.get()), H5Tclose, context, "H5Dget_type of " + what);
  if (H5Tget_class(type.get()) != H5T_FLOAT) fail(context, what + " is not floating point");
  const std::vector<hsize_t> shape = dims_of(dset.get(), name, context);
  if (offset.size() != shape.size() || count.size() != shape.size()) fail(context, what + ": block of the wrong rank");
  hsize_t n = 1;
  for (std::size_t d = 0; d < shape.size(); ++d) {
    if (offset[d] > shape[d] || count[d] > shape[d] - offset[d]) fail(context, what + ": block outside the dataset");
    n *= count[d];
  }
  std::vector<double> data(static_cast<size_t>(n));
  if (n == 0) return data;
  Handle file_space = checked(H5Dget_space(dset.get()), H5Sclose, context, "H5Dget_space of " + what);
  check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, offset.data(), nullptr, count.data(), nullptr), context,
        "H5Sselect_hyperslab for " + what);
  Handle mem_space = checked(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose, context,
                             "H5Screate_simple for " + what);
  check(H5Dread(dset.get(), H5T_NATIVE_DOUBLE, mem_space.get(), file_space.get(), H5P_DEFAULT, data.data()), context,
        "H5Dread of a block of " + what);
  return data;
}

}  // namespace granhydro::h5
