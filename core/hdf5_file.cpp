#include "core/hdf5_file.hpp"

#include <fmt/format.h>

#include <hdf5.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace wallforce {
namespace {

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

}  // namespace

Hdf5Writer::Hdf5Writer(std::filesystem::path final_path) : final_path_(std::move(final_path)) {
  silence_hdf5_errors();
  if (final_path_.has_parent_path()) std::filesystem::create_directories(final_path_.parent_path());
  temporary_path_ = temporary_path_for(final_path_);
  file_ = H5Fcreate(temporary_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw InputError("cannot create HDF5 file '" + final_path_.string() + "'");
}

Hdf5Writer::~Hdf5Writer() {
  if (file_ >= 0) H5Fclose(file_);
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temporary_path_, ec);
  }
}

long long Hdf5Writer::open_or_create_group(const std::string& path) {
  if (path.empty() || path == "/") return H5Gopen2(file_, "/", H5P_DEFAULT);
  if (H5Lexists(file_, path.c_str(), H5P_DEFAULT) > 0) return H5Gopen2(file_, path.c_str(), H5P_DEFAULT);
  Handle lcpl{H5Pcreate(H5P_LINK_CREATE), H5Pclose};
  H5Pset_create_intermediate_group(lcpl.id, 1);
  const hid_t g = H5Gcreate2(file_, path.c_str(), lcpl.id, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) throw InputError("cannot create group '" + path + "' in '" + final_path_.string() + "'");
  return g;
}

void Hdf5Writer::ensure_object(const std::string& path) {
  if (path.empty() || path == "/" || H5Lexists(file_, path.c_str(), H5P_DEFAULT) > 0) return;
  H5Gclose(open_or_create_group(path));
}

void Hdf5Writer::write_numeric(const std::string& path, const std::vector<unsigned long long>& shape,
                               std::span<const double> values, const std::string& unit,
                               const std::string& doc) {
  std::size_t count = 1;
  for (auto n : shape) count *= n;
  if (values.size() != count) throw InputError("dataset '" + path + "': size does not match its shape");
  Handle group{static_cast<hid_t>(open_or_create_group(parent_of(path))), H5Gclose};
  const std::vector<hsize_t> dims(shape.begin(), shape.end());
  Handle space{H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose};
  Handle set{H5Dcreate2(group.id, leaf_of(path).c_str(), H5T_NATIVE_DOUBLE, space.id, H5P_DEFAULT,
                        H5P_DEFAULT, H5P_DEFAULT),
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
  write_numeric(path, {rows, cols}, values, unit, doc);
}

void Hdf5Writer::write_dataset(const std::string& path, std::span<const double> values,
                               const std::string& unit, const std::string& doc) {
  write_numeric(path, {values.size()}, values, unit, doc);
}

void Hdf5Writer::write_strings(const std::string& path, const std::vector<std::string>& values) {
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
  ensure_object(object_path);
  write_attribute(file_, object_path, name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, &value, final_path_.string());
}

void Hdf5Writer::set_attribute(const std::string& object_path, const std::string& name, long long value) {
  ensure_object(object_path);
  write_attribute(file_, object_path, name, H5T_NATIVE_LLONG, H5T_STD_I64LE, &value, final_path_.string());
}

void Hdf5Writer::set_attribute(const std::string& object_path, const std::string& name,
                               const std::string& value) {
  ensure_object(object_path);
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, H5T_VARIABLE);
  H5Tset_cset(type.id, H5T_CSET_UTF8);
  const char* pointer = value.c_str();
  write_attribute(file_, object_path, name, type.id, type.id, &pointer, final_path_.string());
}

void Hdf5Writer::commit() {
  if (committed_) return;
  if (H5Fflush(file_, H5F_SCOPE_GLOBAL) < 0 || H5Fclose(file_) < 0)
    throw InputError("cannot finish HDF5 file '" + final_path_.string() + "'");
  file_ = -1;
  commit_file(temporary_path_, final_path_);
  committed_ = true;
}

Hdf5Reader::Hdf5Reader(const std::filesystem::path& path) : path_(path) {
  silence_hdf5_errors();
  if (!std::filesystem::exists(path_)) throw InputError("file '" + path_.string() + "' does not exist");
  if (H5Fis_hdf5(path_.c_str()) <= 0) throw InputError("file '" + path_.string() + "' is not an HDF5 file");
  file_ = H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) throw InputError("cannot open HDF5 file '" + path_.string() + "'");
}

Hdf5Reader::~Hdf5Reader() {
  if (file_ >= 0) H5Fclose(file_);
}

bool Hdf5Reader::exists(const std::string& path) const {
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
  if (!exists(path)) throw InputError("file '" + path_.string() + "' has no dataset '" + path + "'");
  Handle set{H5Dopen2(file_, path.c_str(), H5P_DEFAULT), H5Dclose};
  Handle space{H5Dget_space(set.id), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  std::vector<hsize_t> dims(rank > 0 ? rank : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space.id, dims.data(), nullptr);
  return {dims.begin(), dims.end()};
}

std::vector<double> Hdf5Reader::read_dataset(const std::string& path) const {
  std::size_t count = 1;
  for (std::size_t n : dataset_shape(path)) count *= n;
  std::vector<double> values(count);
  Handle set{H5Dopen2(file_, path.c_str(), H5P_DEFAULT), H5Dclose};
  Handle type{H5Dget_type(set.id), H5Tclose};
  if (H5Tget_class(type.id) != H5T_FLOAT && H5Tget_class(type.id) != H5T_INTEGER)
    throw InputError("dataset '" + path + "' in '" + path_.string() + "' is not numeric");
  if (count > 0 && H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    throw InputError("cannot read dataset '" + path + "' from '" + path_.string() + "'");
  return values;
}

std::vector<std::string> Hdf5Reader::read_strings(const std::string& path) const {
  const std::vector<std::size_t> shape = dataset_shape(path);
  const std::size_t count = shape.empty() ? 1 : shape[0];
  Handle set{H5Dopen2(file_, path.c_str(), H5P_DEFAULT), H5Dclose};
  Handle file_type{H5Dget_type(set.id), H5Tclose};
  if (H5Tget_class(file_type.id) != H5T_STRING || H5Tis_variable_str(file_type.id) <= 0)
    throw InputError("dataset '" + path + "' in '" + path_.string() + "' is not a list of strings");
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, H5T_VARIABLE);
  H5Tset_cset(type.id, H5Tget_cset(file_type.id));
  std::vector<char*> pointers(count, nullptr);
  if (count > 0 && H5Dread(set.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()) < 0)
    throw InputError("dataset '" + path + "' in '" + path_.string() + "' is not a list of strings");
  std::vector<std::string> values;
  for (char* p : pointers) values.emplace_back(p ? p : "");
  Handle space{H5Dget_space(set.id), H5Sclose};
  if (count > 0) H5Dvlen_reclaim(type.id, space.id, H5P_DEFAULT, pointers.data());
  return values;
}

long long Hdf5Reader::open_attribute(const std::string& object_path, const std::string& name) const {
  if (!exists(object_path)) return -1;
  Handle object{open_object(file_, object_path), H5Oclose};
  if (H5Aexists(object.id, name.c_str()) <= 0) return -1;
  return H5Aopen(object.id, name.c_str(), H5P_DEFAULT);
}

std::optional<double> Hdf5Reader::read_double_attribute(const std::string& object_path,
                                                        const std::string& name) const {
  Handle attribute{open_attribute(object_path, name), H5Aclose};
  if (attribute.id < 0) return std::nullopt;
  Handle type{H5Aget_type(attribute.id), H5Tclose};
  if (H5Tget_class(type.id) != H5T_FLOAT && H5Tget_class(type.id) != H5T_INTEGER) return std::nullopt;
  double value = 0.0;
  if (H5Aread(attribute.id, H5T_NATIVE_DOUBLE, &value) < 0) return std::nullopt;
  return value;
}

std::optional<std::string> Hdf5Reader::read_string_attribute(const std::string& object_path,
                                                             const std::string& name) const {
  Handle attribute{open_attribute(object_path, name), H5Aclose};
  if (attribute.id < 0) return std::nullopt;
  Handle file_type{H5Aget_type(attribute.id), H5Tclose};
  if (H5Tget_class(file_type.id) != H5T_STRING) return std::nullopt;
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
  std::string value(size, '\0');
  if (H5Aread(attribute.id, file_type.id, value.data()) < 0) return std::nullopt;
  value.resize(value.find('\0') == std::string::npos ? size : value.find('\0'));
  return value;
}

}  // namespace wallforce
