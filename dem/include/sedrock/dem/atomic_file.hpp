// Write-then-rename: an output file appears under its final name only when complete, so nothing
// already on disk is lost to a failed or interrupted run.
#pragma once
#include <string>

namespace sedrock::dem {

/// @brief Write `content` to `path` via `path + ".tmp"` and an atomic rename. Throws on I/O error.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace sedrock::dem
