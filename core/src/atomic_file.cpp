#include "uavnav/core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "uavnav/core/config_error.h"

namespace uavnav::core {
namespace {

std::string Reason(int error) { return std::strerror(error); }

// Makes a completed rename durable: fsync of the folder that holds `path` (best effort: some
// file systems refuse to open a folder for it).
void SyncFolderOf(const std::string& path) {
  std::string folder = std::filesystem::path(path).parent_path().string();
  if (folder.empty()) folder = ".";
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

void RenameOver(const std::string& temporary, const std::string& path) {
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    throw ConfigError(path, "", "cannot rename " + temporary + " over it: " + Reason(error));
  }
  SyncFolderOf(path);
}

}  // namespace

std::string TemporaryPathFor(const std::string& path) { return path + ".tmp"; }

void WriteFileAtomically(const std::string& path, std::string_view contents) {
  const std::string temporary = TemporaryPathFor(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw ConfigError(path, "", "cannot open " + temporary + " for writing: " + Reason(errno));
  }
  const char* data = contents.data();
  size_t left = contents.size();
  int error = 0;
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      error = errno;
      break;
    }
    data += written;
    left -= static_cast<size_t>(written);
  }
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    std::remove(temporary.c_str());
    throw ConfigError(path, "", "writing " + temporary + " failed: " + Reason(error));
  }
  RenameOver(temporary, path);
}

void CommitTemporaryFile(const std::string& temporary, const std::string& path) {
  const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    throw ConfigError(path, "", "cannot open " + temporary + " for writing: " + Reason(error));
  }
  int error = ::fsync(fd) != 0 ? errno : 0;
  ::close(fd);
  if (error != 0) {
    std::remove(temporary.c_str());
    throw ConfigError(path, "", "writing " + temporary + " failed: " + Reason(error));
  }
  RenameOver(temporary, path);
}

void RequireFolderFor(const std::string& path, const std::string& source, const std::string& key) {
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  if (!std::filesystem::is_directory(folder)) {
    throw ConfigError(source, key, "no folder '" + folder.string() + "' to write into");
  }
}

}  // namespace uavnav::core
