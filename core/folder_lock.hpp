#pragma once
// One run per output folder: two wallforce runs writing into one folder at once both exited 0 and left
// a mix of the two (issue 18). A FolderLock holds flock(2) on <folder>/.wallforce.lock for its lifetime;
// the kernel releases it when the process ends, however it ends, so a crash leaves no stale lock.
#include <filesystem>

namespace wallforce {

class FolderLock {
 public:
  /// Creates the folder if needed; InputError naming the folder when another process holds it.
  explicit FolderLock(const std::filesystem::path& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace wallforce
