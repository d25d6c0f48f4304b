#pragma once
// Plain text files (LAMMPS decks) written whole: under a temporary name, renamed when complete.
#include <filesystem>
#include <string>

namespace wallforce {

/// Writes `text` to path + ".partial", then renames it to `path`; RunFailure if it cannot be written.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace wallforce
