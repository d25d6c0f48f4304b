#include "core/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <system_error>

#include "core/error.hpp"

namespace wallforce {

std::filesystem::path temporary_path_for(const std::filesystem::path& final_path) {
  std::filesystem::path tmp = final_path;
  tmp += ".tmp." + std::to_string(::getpid());
  return tmp;
}

void commit_file(const std::filesystem::path& temporary, const std::filesystem::path& final_path) {
  std::error_code ec;
  std::filesystem::rename(temporary, final_path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw InputError("cannot write '" + final_path.string() + "': rename failed");
  }
}

void write_text_file_atomically(const std::filesystem::path& final_path, const std::string& text) {
  if (final_path.has_parent_path()) std::filesystem::create_directories(final_path.parent_path());
  const std::filesystem::path tmp = temporary_path_for(final_path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot write '" + final_path.string() + "': cannot open for writing");
    out << text;
    out.flush();
    if (!out) throw InputError("cannot write '" + final_path.string() + "': write failed");
  }
  commit_file(tmp, final_path);
}

}  // namespace wallforce
