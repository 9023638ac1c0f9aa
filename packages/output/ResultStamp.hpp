#pragma once
// The stamp that marks a directory as Fracas' own: every work directory gets one when it is created, and it
// travels with it when the directory becomes the results (or is set aside as failed). Fracas replaces or
// removes a directory only if it carries the stamp, so a mistyped output path can never delete user files.
#include <filesystem>
#include <string>

namespace fracas {

inline constexpr const char* resultStampName = ".fracas-result";

// True if `directory` is a real directory (not a symbolic link) holding the stamp.
bool isFracasResult(const std::filesystem::path& directory);
// Writes the stamp into `directory`. Throws InputError if it cannot.
void stampAsFracasResult(const std::filesystem::path& directory);

// Throws InputError unless `path` is absent or a stamped directory; `role` says what Fracas would do with it
// ("replace the results in", "remove the stale work directory", ...).
void requireAbsentOrFracasResult(const std::filesystem::path& path, const std::string& role);

}  // namespace fracas
