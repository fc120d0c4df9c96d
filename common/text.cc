#include "common/text.h"

#include <cstdio>

namespace hexbench {
namespace {

// Length of the valid UTF-8 sequence starting at text[i], or 0 (RFC 3629: no overlongs, no
// surrogates, nothing above U+10FFFF).
std::size_t validSequence(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) length = 2;
  else if (c == 0xE0) length = 3, low = 0xA0;
  else if (c >= 0xE1 && c <= 0xEC) length = 3;
  else if (c == 0xED) length = 3, high = 0x9F;
  else if (c >= 0xEE && c <= 0xEF) length = 3;
  else if (c == 0xF0) length = 4, low = 0x90;
  else if (c >= 0xF1 && c <= 0xF3) length = 4;
  else if (c == 0xF4) length = 4, high = 0x8F;
  else return 0;
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    const unsigned char b = byte(i + k);
    const unsigned char lo = k == 1 ? low : 0x80, hi = k == 1 ? high : 0xBF;
    if (b < lo || b > hi) return 0;
  }
  return length;
}

std::string joinLines(const std::string& heading, const std::vector<std::string>& lines) {
  std::string text = heading + ":";
  for (const std::string& line : lines) text += "\n  " + line;
  return text;
}

}  // namespace

InvalidParameters::InvalidParameters(const std::string& heading, std::vector<std::string> problems)
    : std::invalid_argument(joinLines(heading, problems)), problems_(std::move(problems)) {}

std::string formatNumber(double value, int significant) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, value);
  return buffer;
}

std::string formatQuantity(double value_si, double to_si, const char* symbol, int significant) {
  return formatNumber(value_si / to_si, significant) + " " + symbol;
}

std::size_t firstInvalidUtf8(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = validSequence(text, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string::npos;
}

std::string utf8Escaped(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = validSequence(text, i);
    if (n > 0) {
      out.append(text, i, n);
      i += n;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned>(static_cast<unsigned char>(text[i])));
      out += hex;
      ++i;
    }
  }
  return out;
}

std::string terminalEscaped(const std::string& text, bool keep_line_breaks, bool double_backslashes) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = validSequence(text, i);
    const auto byte = static_cast<unsigned char>(text[i]);
    // C0 controls, DEL, and the C1 controls U+0080..U+009F (0xC2 0x80..0x9F in UTF-8), which a
    // terminal may take as the start of an escape sequence (CSI is U+009B).
    const bool c1 = n == 2 && byte == 0xC2 && static_cast<unsigned char>(text[i + 1]) < 0xA0;
    const bool control = n == 1 && (byte < 0x20 || byte == 0x7F) && !(keep_line_breaks && (byte == '\n' || byte == '\t'));
    // A backslash in a name is doubled, so that "\n" written in it is not taken for a line break
    // shown (a message, and the filter on the terminal, pass text already escaped as it is).
    if (n == 1 && byte == '\\' && double_backslashes) {
      out += "\\\\";
      ++i;
      continue;
    }
    if (n > 0 && !c1 && !control) {
      out.append(text, i, n);
      i += n;
      continue;
    }
    const std::size_t count = c1 ? 2 : 1;
    for (std::size_t k = 0; k < count; ++k) {
      const auto b = static_cast<unsigned char>(text[i + k]);
      const char* named = b == '\n' ? "\\n" : b == '\t' ? "\\t" : b == '\r' ? "\\r" : b == 0x1B ? "\\e" : nullptr;
      if (named != nullptr && count == 1) {
        out += named;
      } else {
        char hex[8];
        std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned>(b));
        out += hex;
      }
    }
    i += count;
  }
  return out;
}

}  // namespace hexbench
