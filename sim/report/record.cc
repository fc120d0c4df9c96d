#include "sim/report/record.h"

#include <cmath>
#include <cstdio>

namespace hexbench::sim {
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

Json escapedCopy(const Json& value) {
  if (value.is_string()) return utf8Escaped(value.get<std::string>());
  if (value.is_array()) {
    Json out = Json::array();
    for (const Json& item : value) out.push_back(escapedCopy(item));
    return out;
  }
  if (value.is_object()) {
    Json out = Json::object();
    for (auto it = value.begin(); it != value.end(); ++it) out[utf8Escaped(it.key())] = escapedCopy(it.value());
    return out;
  }
  return value;
}

}  // namespace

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

Json tablesJson(const std::vector<ResultTable>& tables) {
  Json list = Json::array();
  for (const ResultTable& t : tables) {
    Json columns = Json::array();
    for (const Column& c : t.columns) columns.push_back(c.name);
    columns.push_back("status");
    Json rows = Json::array();
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      Json row = Json::array();
      for (const Cell& cell : t.rows[r]) {
        if (cell.is_text) row.push_back(cell.text);
        else if (std::isfinite(cell.number)) row.push_back(cell.number);
        else row.push_back(nullptr);
      }
      row.push_back(t.status[r]);
      rows.push_back(row);
    }
    list.push_back({{"name", t.name}, {"title", t.title}, {"columns", columns}, {"rows", rows}, {"notes", t.notes}});
  }
  return list;
}

std::string recordText(const Json& record) { return escapedCopy(record).dump(1) + "\n"; }

}  // namespace hexbench::sim
