// Tests: tests/sim/report/results_test.cc (the atomic write) and tests/sim/app/cli_test.cc (reading
//  regular files only).
#include "common/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hexbench {

std::optional<std::string> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::optional<std::string> readRegularFile(const std::string& path, std::uintmax_t max_size, const std::string& what,
                                           std::string& problem) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (status.type() == fs::file_type::not_found) {
    std::error_code link_error;
    problem = fs::is_symlink(fs::symlink_status(path, link_error)) ? "is a symbolic link to nothing (broken link)"
                                                                   : "no such file";
    return std::nullopt;
  }
  if (error || !fs::exists(status)) {  // a symlink loop, a folder that may not be searched, …
    problem = "cannot open the file for reading: " + (error ? error.message() : std::string("unknown file type"));
    return std::nullopt;
  }
  if (!fs::is_regular_file(status)) {
    problem = fs::is_directory(status) ? "is a folder, not a file" : "is not a regular file (a FIFO, socket or device)";
    return std::nullopt;
  }
  const std::uintmax_t size = fs::file_size(path, error);
  if (!error && size > max_size) {
    problem = "is " + std::to_string(size) + " bytes, larger than the " + std::to_string(max_size >> 20) + " MiB " +
              what + " may have";
    return std::nullopt;
  }
  errno = 0;
  std::optional<std::string> text = readFile(path);
  if (!text) problem = std::string("cannot open the file for reading") + (errno != 0 ? ": " + std::string(std::strerror(errno)) : "");
  return text;
}

namespace {

std::string temporaryPrefix(const std::string& file_name) { return "." + file_name + ".tmp"; }

}  // namespace

bool isAtomicWriteTemporary(const std::string& name, const std::string& file_name) {
  const std::string prefix = temporaryPrefix(file_name);
  return name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
         name.find_first_not_of("0123456789", prefix.size()) == std::string::npos;
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  writeFileAtomically(path, [&](const TextSink& sink) { sink(content); });
}

void writeFileAtomically(const std::string& path, const std::function<void(const TextSink&)>& produce) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path temporary = target.parent_path() / (temporaryPrefix(target.filename().string()) + std::to_string(getpid()));
  const auto fail = [&](const std::string& what) {
    const std::string reason = std::strerror(errno);
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error("cannot " + what + " " + temporary.string() + ": " + reason);
  };
  const int fd = open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("create");
  // Every byte written (a full disk stops short), then flushed to disk, then closed: each checked.
  // A failed write throws; the one close of the descriptor is below, on every way out.
  const auto writeAll = [&](std::string_view bytes) {
    for (std::size_t done = 0; done < bytes.size();) {
      const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        if (n == 0) errno = ENOSPC;
        throw std::system_error(errno, std::generic_category());
      }
      done += static_cast<std::size_t>(n);
    }
  };
  // Small pieces gathered to a megabyte before each write; a large one written as it is.
  std::string buffer;
  try {
    produce([&](std::string_view piece) {
      if (piece.size() >= (1u << 20)) {
        writeAll(buffer);
        buffer.clear();
        writeAll(piece);
        return;
      }
      buffer.append(piece.data(), piece.size());
      if (buffer.size() >= (1u << 20)) {
        writeAll(buffer);
        buffer.clear();
      }
    });
    writeAll(buffer);
  } catch (const std::system_error& e) {
    close(fd);
    errno = e.code().value();
    fail("write");
  } catch (...) {
    close(fd);
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  if (fsync(fd) != 0) {
    close(fd);
    fail("flush");
  }
  if (close(fd) != 0) fail("close");
  if (std::rename(temporary.c_str(), target.c_str()) != 0) fail("move into place");
}

}  // namespace hexbench
