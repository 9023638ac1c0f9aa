#include "fracas/output/CheckpointFiles.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace fracas {
namespace {
constexpr const char* prefix = "checkpoint_";
constexpr const char* suffix = ".h5";
constexpr size_t stepDigits = 9;
}  // namespace

std::string checkpointFileName(long step) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%0*ld", static_cast<int>(stepDigits), step);
  return prefix + std::string(digits) + suffix;
}

std::vector<CheckpointFile> listCheckpoints(const std::filesystem::path& directory) {
  namespace fs = std::filesystem;
  std::vector<CheckpointFile> found;
  std::error_code error;
  if (!fs::is_directory(directory, error)) return found;
  const std::string head = prefix, tail = suffix;
  for (const auto& entry : fs::directory_iterator(directory)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= head.size() + tail.size() || name.compare(0, head.size(), head) != 0 ||
        name.compare(name.size() - tail.size(), tail.size(), tail) != 0 || !entry.is_regular_file())
      continue;
    const std::string digits = name.substr(head.size(), name.size() - head.size() - tail.size());
    if (digits.size() > 18 || !std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); })) continue;
    found.push_back({std::stol(digits), entry.path()});
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.step < b.step; });
  return found;
}

}  // namespace fracas
