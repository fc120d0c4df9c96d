// Whole-file reading and atomic writing, shared by the YAML reader and the result writers.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace hexbench {

/// The whole content of a file, or nothing when it cannot be opened.
std::optional<std::string> readFile(const std::string& path);

/// The content of a regular file of at most `max_size` bytes; nothing, with `problem` saying why
/// in words for a user ("no such file", "is a symbolic link to nothing", "is a folder, not a
/// file", "is not a regular file (a FIFO, socket or device)", "is N bytes, larger than the M MiB
/// <what> may have", the system's reason), for anything else. A FIFO or device is never opened
/// (one would block, the other never end).
std::optional<std::string> readRegularFile(const std::string& path, std::uintmax_t max_size, const std::string& what,
                                           std::string& problem);

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so that
/// a reader never sees a half-written file; every byte is written and flushed to disk (fsync)
/// before the rename. Throws std::runtime_error on any failure (a full disk among them), leaving
/// `path` as it was.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Whether `name` is the temporary file writeFileAtomically writes for the file `file_name` beside
/// it (".<file_name>.tmp<pid>"): what a killed writer leaves.
bool isAtomicWriteTemporary(const std::string& name, const std::string& file_name);

/// Something that takes a file's content piece by piece.
using TextSink = std::function<void(std::string_view)>;
/// The same with the content given in pieces: `produce` calls its sink with each, so that a table
/// of a million rows is never one string in memory. An exception from `produce` leaves `path` as
/// it was.
void writeFileAtomically(const std::string& path, const std::function<void(const TextSink&)>& produce);

}  // namespace hexbench
