#include "fracas/output/ResultStamp.hpp"

#include "fracas/Errors.hpp"

#include <fstream>

namespace fracas {
namespace fs = std::filesystem;

bool isFracasResult(const fs::path& directory) {
  std::error_code error;
  return !fs::is_symlink(directory, error) && fs::is_directory(directory, error) &&
         fs::is_regular_file(directory / resultStampName, error);
}

void stampAsFracasResult(const fs::path& directory) {
  std::ofstream stamp(directory / resultStampName);
  stamp << "This directory was written by Fracas; a later run of the same scene may replace it.\n";
  if (!stamp.flush()) throw InputError("cannot write " + (directory / resultStampName).string());
}

void requireAbsentOrFracasResult(const fs::path& path, const std::string& role) {
  std::error_code error;
  const auto status = fs::symlink_status(path, error);
  if (!fs::exists(status)) return;
  if (isFracasResult(path)) return;
  std::string what = fs::is_symlink(status) ? "is a symbolic link" : fs::is_directory(status) ? "is a directory" : "is a file";
  throw InputError("the output path " + path.string() + " " + what +
                   " that Fracas did not write (no " + resultStampName + " stamp); Fracas would " + role +
                   " it, so it refuses: move it away or choose another Output->Directory or Name");
}

}  // namespace fracas
