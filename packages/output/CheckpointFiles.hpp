#pragma once
// How checkpoint files are named and found: checkpoint_NNNNNNNNN.h5, NNNNNNNNN the zero-padded step. A file
// still being written carries a temporary name and is never listed.
#include <filesystem>
#include <string>
#include <vector>

namespace fracas {

struct CheckpointFile {
  long step;
  std::filesystem::path path;
};

std::string checkpointFileName(long step);
// The finished checkpoints in `directory`, oldest step first; none if the directory does not exist.
std::vector<CheckpointFile> listCheckpoints(const std::filesystem::path& directory);

}  // namespace fracas
