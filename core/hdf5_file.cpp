#include "core/hdf5_file.hpp"

#include <fmt/format.h>

#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <mutex>
#include <thread>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace wallforce {
namespace {

// Every HDF5 call of the process goes through this module and holds this lock, so a reader can fork
// (check_in_child below) knowing that no other thread is inside the library.
std::recursive_mutex& hdf5_mutex() {
  static std::recursive_mutex m;
  return m;
}

// HDF5 prints its own error stack by default; our errors carry the file and object names instead.
// The thread-safe library (Debian's) keeps that setting per thread, hence once per thread.
void silence_hdf5_errors() {
  thread_local const bool done = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

std::string parent_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

std::string leaf_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

struct Handle {  // closes any HDF5 identifier with the matching close call
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

hid_t open_object(hid_t file, const std::string& path) {
  return path.empty() || path == "/" ? H5Oopen(file, "/", H5P_DEFAULT) : H5Oopen(file, path.c_str(), H5P_DEFAULT);
}

// A file may come from someone else: every size is taken from the object being read, every identifier
// is checked, and HDF5 is given a memory selection of exactly the buffer's size, so a damaged header
// can make a read fail but never write past a buffer.
constexpr hsize_t kMaxElements = hsize_t{1} << 31;  // 16 GiB of doubles: beyond any file this tool writes

// Elements of a dataspace, or -1 when it is not a simple dataspace a reader can trust.
long long element_count(hid_t space) {
  if (space < 0 || H5Sis_simple(space) <= 0) return -1;
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0 || static_cast<hsize_t>(n) > kMaxElements) return -1;
  return static_cast<long long>(n);
}

// Opens a dataset for reading into the given handles; returns the element count the read must hold.
long long open_dataset_for_read(hid_t file, const std::string& path, const std::string& where, Handle& set,
                                Handle& type, Handle& space) {
  set.id = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (set.id < 0) throw InputError("cannot open " + where + " (damaged file?)");
  type.id = H5Dget_type(set.id);
  space.id = H5Dget_space(set.id);
  const long long count = element_count(space.id);
  if (type.id < 0 || count < 0) throw InputError(where + " has a damaged type or an oversized shape");
  return count;
}

// The HDF5 library itself (1.10) crashes or loops forever on some damaged files (a corrupted global heap
// behind a variable-length string: H5HG_read), before any check of ours can run. So a file is first read
// whole in a child process, the way this reader reads it: every numeric dataset and attribute as doubles,
// every string as a string. Only when the child finishes cleanly within the deadline does this process
// read the same bytes; otherwise the reader says why the file was refused. The module lock is held, so
// no other thread is inside the library when the process forks.
using ReadObject = std::function<void(hid_t, bool)>;  // an opened dataset or attribute; true: attribute

herr_t visit_attribute(hid_t object, const char* name, const H5A_info_t*, void* read) {
  const hid_t a = H5Aopen(object, name, H5P_DEFAULT);
  if (a >= 0) {
    (*static_cast<ReadObject*>(read))(a, true);
    H5Aclose(a);
  }
  return 0;
}

herr_t visit_object(hid_t root, const char* name, const H5O_info_t* info, void* read) {
  const hid_t object = H5Oopen(root, name, H5P_DEFAULT);
  if (object < 0) return 0;
  H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, visit_attribute, read);
  if (info->type == H5O_TYPE_DATASET) (*static_cast<ReadObject*>(read))(object, false);
  H5Oclose(object);
  return 0;
}

int read_everything_in_child(const char* path) {
  if (H5Fis_hdf5(path) <= 0) return 0;  // not HDF5 at all: the parent says so itself
  const hid_t file = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return 0;  // the parent reports that it cannot be opened
  bool ok = true;
  const auto read_all = [&ok](hid_t object, bool attribute) {
    const hid_t type = attribute ? H5Aget_type(object) : H5Dget_type(object);
    const hid_t space = attribute ? H5Aget_space(object) : H5Dget_space(object);
    const long long n = element_count(space);
    const H5T_class_t cls = type >= 0 ? H5Tget_class(type) : H5T_NO_CLASS;
    if (n > 0 && (cls == H5T_FLOAT || cls == H5T_INTEGER)) {
      std::vector<double> buffer(static_cast<std::size_t>(n));
      const herr_t r = attribute ? H5Aread(object, H5T_NATIVE_DOUBLE, buffer.data())
                                 : H5Dread(object, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data());
      ok = ok && r >= 0;
    } else if (n > 0 && cls == H5T_STRING && H5Tis_variable_str(type) > 0) {
      const hid_t memory = H5Tcopy(H5T_C_S1);
      H5Tset_size(memory, H5T_VARIABLE);
      H5Tset_cset(memory, H5Tget_cset(type));
      std::vector<char*> pointers(static_cast<std::size_t>(n), nullptr);
      const herr_t r = attribute ? H5Aread(object, memory, pointers.data())
                                 : H5Dread(object, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data());
      ok = ok && r >= 0;
    } else if (n > 0 && cls == H5T_STRING) {
      const std::size_t size = H5Tget_size(type);
      if (size > 0 && size <= (std::size_t{1} << 24) && static_cast<std::size_t>(n) <= (std::size_t{1} << 30) / size) {
        std::vector<char> buffer(size * static_cast<std::size_t>(n));
        const herr_t r = attribute ? H5Aread(object, type, buffer.data())
                                   : H5Dread(object, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data());
        ok = ok && r >= 0;
      }
    }
    if (space >= 0) H5Sclose(space);
    if (type >= 0) H5Tclose(type);
  };
  ReadObject read = read_all;
  // A walk that cannot visit every object leaves something the parent might read unchecked: refused.
  if (H5Ovisit2(file, H5_INDEX_NAME, H5_ITER_NATIVE, visit_object, &read, H5O_INFO_BASIC) < 0) ok = false;
  H5Fclose(file);
  return ok ? 0 : 1;
}

// A sanitizer's runtime can hold its allocator's locks across fork in a threaded process (a calibration's
// workers), so its child would wait forever: sanitized builds read in process, and test the reader's own
// bounds instead (tests/core/test_hdf5_file.cpp); the library's crashes are caught in release builds.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kReadFirstInChild = false;
#else
constexpr bool kReadFirstInChild = true;
#endif

// "" when the file can be read safely, else what happened to the child that read it.
std::string damage_found_in_child(const std::filesystem::path& path) {
  if (!kReadFirstInChild) return "";
  double limit_s = 60.0;  // no file of this tool takes a second to read; WALLFORCE_READ_DEADLINE_S for tests
  if (const char* env = std::getenv("WALLFORCE_READ_DEADLINE_S")) {
    const double s = std::strtod(env, nullptr);
    if (s > 0.0 && s < 1e6) limit_s = s;
  }
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) return "";  // cannot fork: read it here, as before
  if (child == 0) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    ::_exit(read_everything_in_child(path.c_str()));
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  int status = 0;
  for (auto wait = std::chrono::microseconds(100);; wait = std::min(2 * wait, std::chrono::microseconds(20000))) {
    const pid_t done = ::waitpid(child, &status, WNOHANG);
    if (done == child) break;
    if (done < 0) return "";
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      return fmt::format("reading it did not finish within {:g} s (the HDF5 library loops on it)", limit_s);
    }
    std::this_thread::sleep_for(wait);
  }
  if (WIFSIGNALED(status))
    return fmt::format("reading it crashed the HDF5 library (signal {})", WTERMSIG(status));
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0) return "some of its data cannot be read";
  return "";
}

}  // namespace

Hdf5Writer::Hdf5Writer(std::filesystem::path final_path, OutputSet* set)
    : final_path_(std::move(final_path)), set_(set) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  silence_hdf5_errors();
  // Fail early where the folder cannot be made (an --out that is a file), before anything is computed.
  if (final_path_.has_parent_path()) std::filesystem::create_directories(final_path_.parent_path());
  Handle fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  // In memory, 1 MiB at a time, with no backing store: HDF5 never writes to disk itself.
  if (fapl.id < 0 || H5Pset_fapl_core(fapl.id, 1 << 20, 0) < 0)
    throw InputError("cannot create HDF5 file '" + final_path_.string() + "' (core driver)");
  file_ = H5Fcreate(temporary_path_for(final_path_).c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id);
  if (file_ < 0) throw InputError("cannot create HDF5 file '" + final_path_.string() + "'");
}

Hdf5Writer::~Hdf5Writer() {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (file_ >= 0) H5Fclose(file_);  // in memory: nothing to flush, nothing left on disk
}

long long Hdf5Writer::open_or_create_group(const std::string& path) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (path.empty() || path == "/") return H5Gopen2(file_, "/", H5P_DEFAULT);
  if (H5Lexists(file_, path.c_str(), H5P_DEFAULT) > 0) return H5Gopen2(file_, path.c_str(), H5P_DEFAULT);
  Handle lcpl{H5Pcreate(H5P_LINK_CREATE), H5Pclose};
  H5Pset_create_intermediate_group(lcpl.id, 1);
  const hid_t g = H5Gcreate2(file_, path.c_str(), lcpl.id, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw InputError("cannot create group '" + path + "' in '" + final_path_.string() + "'");
  return g;
}

void Hdf5Writer::ensure_object(const std::string& path) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (path.empty() || path == "/" || H5Lexists(file_, path.c_str(), H5P_DEFAULT) > 0) return;
  H5Gclose(open_or_create_group(path));
}

void Hdf5Writer::write_numeric(const std::string& path, const std::vector<unsigned long long>& shape,
                               std::span<const double> values, const std::string& unit,
                               const std::string& doc) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  std::size_t count = 1;
  for (auto n : shape) count *= n;
  if (values.size() != count) throw InputError("dataset '" + path + "': size does not match its shape");
  Handle group{static_cast<hid_t>(open_or_create_group(parent_of(path))), H5Gclose};
  const std::vector<hsize_t> dims(shape.begin(), shape.end());
  Handle space{H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose};
  // Large datasets (fields, series, checkpointed sums) are stored shuffled and deflated (zlib level 1: fast,
  // and the wall runs' fields shrink several-fold), in one chunk; small ones stay contiguous.
  Handle dcpl{H5Pcreate(H5P_DATASET_CREATE), H5Pclose};
  constexpr std::size_t kCompressFrom = 4096, kChunkMax = std::size_t{1} << 26;  // values
  if (count >= kCompressFrom && count <= kChunkMax && H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0 &&
      H5Zfilter_avail(H5Z_FILTER_SHUFFLE) > 0) {
    H5Pset_chunk(dcpl.id, static_cast<int>(dims.size()), dims.data());
    H5Pset_shuffle(dcpl.id);
    H5Pset_deflate(dcpl.id, 1);
  }
  Handle set{H5Dcreate2(group.id, leaf_of(path).c_str(), H5T_NATIVE_DOUBLE, space.id, H5P_DEFAULT,
                        dcpl.id, H5P_DEFAULT),
             H5Dclose};
  if (set.id < 0 || (count > 0 && H5Dwrite(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                           values.data()) < 0))
    throw InputError("cannot write dataset '" + path + "' to '" + final_path_.string() + "'");
  set_attribute(path, "unit", unit);
  if (!doc.empty()) set_attribute(path, "doc", doc);
}

void Hdf5Writer::write_matrix(const std::string& path, std::size_t rows, std::size_t cols,
                              std::span<const double> values, const std::string& unit,
                              const std::string& doc) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  write_numeric(path, {rows, cols}, values, unit, doc);
}

void Hdf5Writer::write_dataset(const std::string& path, std::span<const double> values,
                               const std::string& unit, const std::string& doc) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  write_numeric(path, {values.size()}, values, unit, doc);
}

void Hdf5Writer::write_strings(const std::string& path, const std::vector<std::string>& values) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  Handle group{static_cast<hid_t>(open_or_create_group(parent_of(path))), H5Gclose};
  std::vector<const char*> pointers;
  for (const auto& v : values) pointers.push_back(v.c_str());
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, H5T_VARIABLE);
  const hsize_t dims[1] = {values.size()};
  Handle space{H5Screate_simple(1, dims, nullptr), H5Sclose};
  Handle set{H5Dcreate2(group.id, leaf_of(path).c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT,
                        H5P_DEFAULT),
             H5Dclose};
  if (set.id < 0 || (!values.empty() && H5Dwrite(set.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()) < 0))
    throw InputError("cannot write dataset '" + path + "' to '" + final_path_.string() + "'");
}

namespace {
void write_attribute(hid_t file, const std::string& object_path, const std::string& name, hid_t mem_type,
                     hid_t file_type, const void* value, const std::string& file_name) {
  Handle object{open_object(file, object_path), H5Oclose};
  if (object.id < 0) throw InputError("no object '" + object_path + "' in '" + file_name + "'");
  if (H5Aexists(object.id, name.c_str()) > 0) H5Adelete(object.id, name.c_str());
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle attribute{H5Acreate2(object.id, name.c_str(), file_type, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (attribute.id < 0 || H5Awrite(attribute.id, mem_type, value) < 0)
    throw InputError("cannot write attribute '" + name + "' of '" + object_path + "' in '" + file_name + "'");
}
}  // namespace

void Hdf5Writer::set_attribute(const std::string& object_path, const std::string& name, double value) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  ensure_object(object_path);
  write_attribute(file_, object_path, name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, &value, final_path_.string());
}

void Hdf5Writer::set_attribute(const std::string& object_path, const std::string& name, long long value) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  ensure_object(object_path);
  write_attribute(file_, object_path, name, H5T_NATIVE_LLONG, H5T_STD_I64LE, &value, final_path_.string());
}

void Hdf5Writer::set_attribute(const std::string& object_path, const std::string& name,
                               const std::string& value) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  ensure_object(object_path);
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, H5T_VARIABLE);
  H5Tset_cset(type.id, H5T_CSET_UTF8);
  const char* pointer = value.c_str();
  write_attribute(file_, object_path, name, type.id, type.id, &pointer, final_path_.string());
}

void Hdf5Writer::commit() {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (committed_) return;
  const ssize_t size = H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0 ? -1 : H5Fget_file_image(file_, nullptr, 0);
  std::string image(size > 0 ? static_cast<std::size_t>(size) : 0, '\0');
  if (size <= 0 || H5Fget_file_image(file_, image.data(), image.size()) != size)
    throw InputError("cannot finish HDF5 file '" + final_path_.string() + "'");
  H5Fclose(file_);
  file_ = -1;
  write_file_atomically(final_path_, image, set_);
  committed_ = true;
}

Hdf5Reader::Hdf5Reader(const std::filesystem::path& path) : path_(path) {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  silence_hdf5_errors();
  if (!std::filesystem::exists(path_)) throw InputError("file '" + path_.string() + "' does not exist");
  if (std::filesystem::is_directory(path_)) throw InputError("'" + path_.string() + "' is a folder, not an HDF5 file");
  if (const std::string damage = damage_found_in_child(path_); !damage.empty())
    throw InputError("file '" + path_.string() + "' is damaged: " + damage);
  if (H5Fis_hdf5(path_.c_str()) <= 0) throw InputError("file '" + path_.string() + "' is not an HDF5 file");
  file_ = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) throw InputError("cannot open HDF5 file '" + path_.string() + "'");
}

Hdf5Reader::~Hdf5Reader() {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (file_ >= 0) H5Fclose(file_);
}

bool Hdf5Reader::exists(const std::string& path) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (path.empty() || path == "/") return true;
  // H5Lexists needs each intermediate link to exist, so walk the path.
  std::size_t start = path[0] == '/' ? 1 : 0;
  while (true) {
    const auto slash = path.find('/', start);
    const std::string prefix = path.substr(0, slash);
    if (H5Lexists(file_, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) return true;
    start = slash + 1;
  }
}

void Hdf5Reader::require_schema(const std::string& schema, double version, const std::string& kind) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  const auto found = read_string_attribute("/", "schema");
  if (!found || *found != schema)
    throw InputError("file '" + path_.string() + "' is not a " + kind + " (root attribute schema = '" +
                     found.value_or("") + "', expected '" + schema + "')");
  const auto found_version = read_double_attribute("/", "schema_version");
  if (!found_version || *found_version != version)
    throw InputError(kind + " '" + path_.string() + "': schema_version " +
                     (found_version ? fmt::format("{:g}", *found_version) : std::string("missing")) +
                     fmt::format(", this build reads {:g}", version));
}

std::vector<std::size_t> Hdf5Reader::dataset_shape(const std::string& path) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (!exists(path)) throw InputError("file '" + path_.string() + "' has no dataset '" + path + "'");
  Handle set{H5Dopen2(file_, path.c_str(), H5P_DEFAULT), H5Dclose};
  Handle space{set.id >= 0 ? H5Dget_space(set.id) : -1, H5Sclose};
  const int rank = element_count(space.id) >= 0 ? H5Sget_simple_extent_ndims(space.id) : -1;
  if (rank < 0 || rank > 32) throw InputError("file '" + path_.string() + "': dataset '" + path + "' is damaged");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0 && H5Sget_simple_extent_dims(space.id, dims.data(), nullptr) < 0)
    throw InputError("file '" + path_.string() + "': dataset '" + path + "' is damaged");
  return {dims.begin(), dims.end()};
}

std::vector<double> Hdf5Reader::read_dataset(const std::string& path) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (!exists(path)) throw InputError("file '" + path_.string() + "' has no dataset '" + path + "'");
  const std::string where = "dataset '" + path + "' in '" + path_.string() + "'";
  Handle set{-1, H5Dclose}, type{-1, H5Tclose}, space{-1, H5Sclose};
  const long long count = open_dataset_for_read(file_, path, where, set, type, space);
  if (H5Tget_class(type.id) != H5T_FLOAT && H5Tget_class(type.id) != H5T_INTEGER)
    throw InputError(where + " is not numeric");
  std::vector<double> values(static_cast<std::size_t>(count));
  if (count == 0) return values;
  const hsize_t n = static_cast<hsize_t>(count);
  Handle memory{H5Screate_simple(1, &n, nullptr), H5Sclose};
  if (memory.id < 0 || H5Dread(set.id, H5T_NATIVE_DOUBLE, memory.id, space.id, H5P_DEFAULT, values.data()) < 0)
    throw InputError("cannot read " + where + " (damaged file?)");
  return values;
}

std::vector<std::string> Hdf5Reader::read_strings(const std::string& path) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (!exists(path)) throw InputError("file '" + path_.string() + "' has no dataset '" + path + "'");
  const std::string where = "dataset '" + path + "' in '" + path_.string() + "'";
  Handle set{-1, H5Dclose}, file_type{-1, H5Tclose}, space{-1, H5Sclose};
  const long long count = open_dataset_for_read(file_, path, where, set, file_type, space);
  if (H5Tget_class(file_type.id) != H5T_STRING || H5Tis_variable_str(file_type.id) <= 0)
    throw InputError(where + " is not a list of strings");
  std::vector<std::string> values;
  if (count == 0) return values;
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, H5T_VARIABLE);
  H5Tset_cset(type.id, H5Tget_cset(file_type.id));
  std::vector<char*> pointers(static_cast<std::size_t>(count), nullptr);
  const hsize_t n = static_cast<hsize_t>(count);
  Handle memory{H5Screate_simple(1, &n, nullptr), H5Sclose};
  if (memory.id < 0 || H5Dread(set.id, type.id, memory.id, space.id, H5P_DEFAULT, pointers.data()) < 0)
    throw InputError(where + " is not a list of strings");
  for (char* p : pointers) values.emplace_back(p ? p : "");
  H5Dvlen_reclaim(type.id, memory.id, H5P_DEFAULT, pointers.data());
  return values;
}

long long Hdf5Reader::open_attribute(const std::string& object_path, const std::string& name) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  if (!exists(object_path)) return -1;
  Handle object{open_object(file_, object_path), H5Oclose};
  if (H5Aexists(object.id, name.c_str()) <= 0) return -1;
  return H5Aopen(object.id, name.c_str(), H5P_DEFAULT);
}

std::optional<double> Hdf5Reader::read_double_attribute(const std::string& object_path,
                                                        const std::string& name) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  Handle attribute{open_attribute(object_path, name), H5Aclose};
  if (attribute.id < 0) return std::nullopt;
  Handle type{H5Aget_type(attribute.id), H5Tclose};
  if (H5Tget_class(type.id) != H5T_FLOAT && H5Tget_class(type.id) != H5T_INTEGER) return std::nullopt;
  Handle space{H5Aget_space(attribute.id), H5Sclose};
  if (element_count(space.id) != 1) return std::nullopt;  // one value, or it would overrun `value`
  double value = 0.0;
  if (H5Aread(attribute.id, H5T_NATIVE_DOUBLE, &value) < 0) return std::nullopt;
  return value;
}

std::optional<std::string> Hdf5Reader::read_string_attribute(const std::string& object_path,
                                                             const std::string& name) const {
  const std::lock_guard<std::recursive_mutex> lock(hdf5_mutex());
  Handle attribute{open_attribute(object_path, name), H5Aclose};
  if (attribute.id < 0) return std::nullopt;
  Handle file_type{H5Aget_type(attribute.id), H5Tclose};
  if (H5Tget_class(file_type.id) != H5T_STRING) return std::nullopt;
  Handle space{H5Aget_space(attribute.id), H5Sclose};
  if (element_count(space.id) != 1) return std::nullopt;  // one string, or it would overrun the buffer
  if (H5Tis_variable_str(file_type.id) > 0) {
    Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(type.id, H5T_VARIABLE);
    H5Tset_cset(type.id, H5Tget_cset(file_type.id));  // HDF5 does not convert between character sets
    char* pointer = nullptr;
    if (H5Aread(attribute.id, type.id, &pointer) < 0) return std::nullopt;
    std::string value = pointer ? pointer : "";
    H5free_memory(pointer);
    return value;
  }
  const std::size_t size = H5Tget_size(file_type.id);
  if (size == 0 || size > (std::size_t{1} << 24)) return std::nullopt;  // 16 MiB: no attribute of ours is larger
  std::string value(size, '\0');
  if (H5Aread(attribute.id, file_type.id, value.data()) < 0) return std::nullopt;
  value.resize(value.find('\0') == std::string::npos ? size : value.find('\0'));
  return value;
}

}  // namespace wallforce
