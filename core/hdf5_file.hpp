#pragma once
// The one HDF5 module of wallforce: every file the tool writes or reads goes through these two classes
// (schema in docs/hdf5_schema.md). Datasets are double precision with a `unit` attribute; groups are
// created on demand. A writer builds the file in memory (HDF5's core driver) and commit() writes the
// image under a temporary name and renames it onto the final one (or stages it in an OutputSet), so an
// interrupted run never leaves a partial file under that name, and a full disk is an error of ours,
// checked and reported, never HDF5's: a failed H5Fclose on a full disk used to crash the library at
// exit (issue 18, item 5).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace wallforce {

class OutputSet;  // core/atomic_file.hpp

class Hdf5Writer {
 public:
  /// With `set`, commit() stages the finished file there, to appear with the set's other files.
  explicit Hdf5Writer(std::filesystem::path final_path, OutputSet* set = nullptr);
  ~Hdf5Writer();
  Hdf5Writer(const Hdf5Writer&) = delete;
  Hdf5Writer& operator=(const Hdf5Writer&) = delete;

  /// One-dimensional dataset at `path` (e.g. "sweep/Fn"), with its unit and a one-line meaning.
  void write_dataset(const std::string& path, std::span<const double> values, const std::string& unit,
                     const std::string& doc = "");
  /// Row-major two-dimensional dataset.
  void write_matrix(const std::string& path, std::size_t rows, std::size_t cols,
                    std::span<const double> values, const std::string& unit, const std::string& doc = "");
  void write_strings(const std::string& path, const std::vector<std::string>& values);

  void set_attribute(const std::string& object_path, const std::string& name, double value);
  void set_attribute(const std::string& object_path, const std::string& name, long long value);
  void set_attribute(const std::string& object_path, const std::string& name, const std::string& value);
  void set_attribute(const std::string& object_path, const std::string& name, const char* value) {
    set_attribute(object_path, name, std::string(value));
  }

  /// Close the file and move it onto its final name.
  void commit();

 private:
  long long open_or_create_group(const std::string& path);
  void write_numeric(const std::string& path, const std::vector<unsigned long long>& shape,
                     std::span<const double> values, const std::string& unit, const std::string& doc);
  void ensure_object(const std::string& path);  // a group is made where nothing stands yet
  std::filesystem::path final_path_;
  OutputSet* set_ = nullptr;
  long long file_ = -1;
  bool committed_ = false;
};

class Hdf5Reader {
 public:
  explicit Hdf5Reader(const std::filesystem::path& path);
  ~Hdf5Reader();
  Hdf5Reader(const Hdf5Reader&) = delete;
  Hdf5Reader& operator=(const Hdf5Reader&) = delete;

  bool exists(const std::string& path) const;
  /// Whole dataset, flattened row-major; throws InputError naming the file and dataset when absent.
  std::vector<double> read_dataset(const std::string& path) const;
  std::vector<std::size_t> dataset_shape(const std::string& path) const;
  std::vector<std::string> read_strings(const std::string& path) const;
  std::optional<double> read_double_attribute(const std::string& object_path, const std::string& name) const;
  std::optional<std::string> read_string_attribute(const std::string& object_path,
                                                   const std::string& name) const;
  const std::filesystem::path& path() const { return path_; }
  /// Throws InputError unless the root attributes say `schema` version `version`; `kind` names the
  /// file in the message ("wallforce closure file").
  void require_schema(const std::string& schema, double version, const std::string& kind) const;

 private:
  long long open_attribute(const std::string& object_path, const std::string& name) const;  // -1 if absent
  std::filesystem::path path_;
  long long file_ = -1;
};

}  // namespace wallforce
