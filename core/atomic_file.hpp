#pragma once
// Files appear under their final name only when complete: each is written under a temporary name in
// the same folder and renamed (rename(2) is atomic within a file system), so a killed run never
// leaves a half file where a finished one is expected. The files one command writes into a folder can
// be published together (OutputSet): all are written in full first, then all renamed, so a full disk
// or a failed write leaves the folder's earlier set whole rather than half new, half old.
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace wallforce {

/// Temporary sibling of `final_path`, unique to this process.
std::filesystem::path temporary_path_for(const std::filesystem::path& final_path);

/// Rename `temporary` onto `final_path`, creating the parent folder; throws InputError on failure.
void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& final_path);

/// Complete files waiting under their temporary names, renamed together by publish(); those not published
/// (an exception on the way) are removed when the set is destroyed.
class OutputSet {
 public:
  OutputSet() = default;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();
  void stage(std::filesystem::path temporary, std::filesystem::path final_path);
  /// Renames every staged file onto its final name; InputError naming the first that fails.
  void publish();

 private:
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_;
};

/// Writes `bytes` under the temporary name, checking every write and the close (a full disk throws
/// InputError naming the file, and the temporary is removed); then renames it, or stages it in `set`.
void write_file_atomically(const std::filesystem::path& final_path, std::string_view bytes, OutputSet* set = nullptr);

/// Write a whole text file atomically.
inline void write_text_file_atomically(const std::filesystem::path& final_path, const std::string& text,
                                       OutputSet* set = nullptr) {
  write_file_atomically(final_path, text, set);
}

}  // namespace wallforce
