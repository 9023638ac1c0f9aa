#pragma once
// Replacing a file so that a reader (or a crash) never sees it half-written: write a temporary beside it,
// then rename it over the old one.
#include <string>

namespace fracas {

// Throws RunError naming the file if it cannot be written.
void writeFileAtomically(const std::string& path, const std::string& content);

// Renames `from` over `to` after forcing `from`'s data to disk, so that the new name never points at a file
// whose content was still in the page cache when the machine went down. Throws RunError.
void renameDurably(const std::string& from, const std::string& to);

}  // namespace fracas
