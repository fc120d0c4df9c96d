// Number formatting for messages a user reads.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace hexbench {

/// Thrown when parameters do not describe a valid object. what() is `heading` followed by
/// every problem, one per line; problems() gives them one by one.
class InvalidParameters : public std::invalid_argument {
 public:
  InvalidParameters(const std::string& heading, std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// `value` with up to `significant` significant digits, shortest form ("0.55", "3.15e+08",
/// "nan", "inf").
std::string formatNumber(double value, int significant = 6);

/// `value_si` divided by `to_si` and followed by the unit symbol ("550 mm").
std::string formatQuantity(double value_si, double to_si, const char* symbol, int significant = 6);

/// Offset of the first byte that is not part of a well-formed UTF-8 sequence (RFC 3629: no
/// overlong forms, no surrogates, nothing above U+10FFFF), or npos.
std::size_t firstInvalidUtf8(const std::string& text);

/// `text` with every byte that is not part of well-formed UTF-8 written as the four characters
/// "\xNN", so that any file name can go into a JSON record.
std::string utf8Escaped(const std::string& text);

/// `text` as it may go to a terminal: control characters (C0 but, with `keep_line_breaks`, line
/// feed and tab; DEL; the C1 controls U+0080..U+009F) and bytes that are not UTF-8 are written
/// as visible escapes ("\\e", "\\r", "\\n", "\\x9B"), and (with `double_backslashes`, for a name)
/// a backslash as two, so that no name from a
/// file can move the cursor, change colours, retitle the window or fake a line of a message.
std::string terminalEscaped(const std::string& text, bool keep_line_breaks = false, bool double_backslashes = true);

}  // namespace hexbench
