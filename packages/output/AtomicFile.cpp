#include "fracas/output/AtomicFile.hpp"

#include "fracas/Errors.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace fracas {

void writeFileAtomically(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << content;
    out.close();
    if (!out) throw RunError("cannot write " + temporary);
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) throw RunError("cannot rename " + temporary + " to " + path + ": " + error.message());
}

void renameDurably(const std::string& from, const std::string& to) {
  const int fd = ::open(from.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string reason = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw RunError("cannot flush " + from + " to disk: " + reason);
  }
  ::close(fd);
  std::error_code error;
  std::filesystem::rename(from, to, error);
  if (error) throw RunError("cannot rename " + from + " to " + to + ": " + error.message());
}

}  // namespace fracas
