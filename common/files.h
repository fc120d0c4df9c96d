// Whole-file reading and atomic writing, shared by the YAML reader and the result writers.
#pragma once

#include <optional>
#include <string>

namespace hexbench {

/// The whole content of a file, or nothing when it cannot be opened.
std::optional<std::string> readFile(const std::string& path);

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so that
/// a reader never sees a half-written file; every byte is written and flushed to disk (fsync)
/// before the rename. Throws std::runtime_error on any failure (a full disk among them), leaving
/// `path` as it was.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace hexbench
