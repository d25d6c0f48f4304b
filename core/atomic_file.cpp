#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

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

OutputSet::~OutputSet() {
  std::error_code ec;
  for (const auto& [temporary, final_path] : staged_) std::filesystem::remove(temporary, ec);
}

void OutputSet::stage(std::filesystem::path temporary, std::filesystem::path final_path) {
  staged_.emplace_back(std::move(temporary), std::move(final_path));
}

void OutputSet::publish() {
  // rename(2) allocates nothing, so once every file is complete this cannot fail for want of space.
  // On a failure the destructor removes the temporaries still there (those renamed are gone already).
  for (const auto& [temporary, final_path] : staged_) commit_file(temporary, final_path);
  staged_.clear();
}

void write_file_atomically(const std::filesystem::path& final_path, std::string_view bytes, OutputSet* set) {
  if (final_path.has_parent_path()) std::filesystem::create_directories(final_path.parent_path());
  const std::filesystem::path tmp = temporary_path_for(final_path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw InputError("cannot write '" + final_path.string() + "': " + std::system_category().message(errno));
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  int error = 0;
  while (left > 0 && error == 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) error = n < 0 ? errno : ENOSPC;
    else p += n, left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw InputError("cannot write '" + final_path.string() + "': " + std::system_category().message(error) +
                     " (nothing was replaced)");
  }
  if (set) set->stage(tmp, final_path);
  else commit_file(tmp, final_path);
}

}  // namespace wallforce
