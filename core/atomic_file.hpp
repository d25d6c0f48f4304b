#pragma once
// Files appear under their final name only when complete: each is written under a temporary name in
// the same folder and renamed (rename(2) is atomic within a file system), so a killed run never
// leaves a half file where a finished one is expected.
#include <filesystem>
#include <string>

namespace wallforce {

/// Temporary sibling of `final_path`, unique to this process.
std::filesystem::path temporary_path_for(const std::filesystem::path& final_path);

/// Rename `temporary` onto `final_path`, creating the parent folder; throws InputError on failure.
void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& final_path);

/// Write a whole text file atomically.
void write_text_file_atomically(const std::filesystem::path& final_path, const std::string& text);

}  // namespace wallforce
