// Tests: tests/sim/app/hostile_names_test.cc (the filter acts on the program's own output) and
//  tests/common/text_test.cc (terminalEscaped).
#include "common/terminal.h"

#include <iostream>
#include <mutex>
#include <streambuf>
#include <string>

#include "common/text.h"

namespace hexbench {
namespace {

// A stream buffer that escapes what it forwards. Text is held until a line ends or the stream
// is flushed (std::cerr flushes after every output operation).
class EscapingBuffer : public std::streambuf {
 public:
  explicit EscapingBuffer(std::streambuf* target) : target_(target) {}
  std::streambuf* target() const { return target_; }

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ += traits_type::to_char_type(c);
    if (pending_.back() == '\n' && forward(false) != 0) return traits_type::eof();
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.append(s, std::size_t(n));
    if (pending_.find('\n') != std::string::npos && forward(false) != 0) return 0;
    return n;
  }
  int sync() override {
    // A flush forwards everything: an incomplete UTF-8 sequence at its end is shown escaped (the
    // program writes whole characters, and the last flush at exit must not lose bytes).
    std::lock_guard<std::mutex> lock(mutex_);
    if (forward(true) != 0) return -1;
    return target_->pubsync();
  }

 private:
  // Forwards the pending text but (unless `all`) an incomplete UTF-8 sequence at its end (at
  // most 3 bytes), which a line's end may split.
  int forward(bool all) {
    std::size_t keep = 0;
    for (std::size_t back = 1; !all && back <= 3 && back <= pending_.size(); ++back) {
      const auto byte = static_cast<unsigned char>(pending_[pending_.size() - back]);
      if ((byte & 0xC0) == 0x80) continue;  // a continuation byte: look further back
      const std::size_t length = byte >= 0xF0 ? 4 : byte >= 0xE0 ? 3 : byte >= 0xC0 ? 2 : 1;
      if (length > back) keep = back;
      break;
    }
    const std::string text = terminalEscaped(pending_.substr(0, pending_.size() - keep), true, false);
    pending_.erase(0, pending_.size() - keep);
    const std::streamsize written = target_->sputn(text.data(), std::streamsize(text.size()));
    return written == std::streamsize(text.size()) ? 0 : -1;
  }

  std::streambuf* target_;
  std::string pending_;
  std::mutex mutex_;
};

std::streambuf*& rawStderrBuffer() {
  static std::streambuf* buffer = std::cerr.rdbuf();
  return buffer;
}

}  // namespace

void filterTerminalOutput() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  rawStderrBuffer() = std::cerr.rdbuf();
  // Never destroyed: the standard streams are flushed after static objects are gone.
  static EscapingBuffer* const out = new EscapingBuffer(std::cout.rdbuf());
  static EscapingBuffer* const err = new EscapingBuffer(std::cerr.rdbuf());
  std::cout.rdbuf(out);
  std::cerr.rdbuf(err);
}

std::ostream& unfilteredStderr() {
  static std::ostream stream(rawStderrBuffer());
  stream.rdbuf(rawStderrBuffer());
  return stream;
}

}  // namespace hexbench
