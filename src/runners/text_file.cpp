#include "src/runners/text_file.hpp"

#include <fstream>

#include "core/error.hpp"

namespace wallforce {

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial);
    out << text;
    if (!out) throw RunFailure("cannot write '" + partial.string() + "'");
  }
  std::filesystem::rename(partial, path);
}

}  // namespace wallforce
