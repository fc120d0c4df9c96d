// Tests: tests/sim/report/results_test.cc and tests/sim/app/runner_test.cc (records rebuild their
//  runs).
#include "sim/report/record.h"

#include <cmath>

#include "common/sha256.h"
#include "common/text.h"

namespace hexbench::sim {
namespace {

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

Json tablesJson(const std::vector<ResultTable>& tables) {
  Json list = Json::array();
  for (const ResultTable& t : tables) {
    Json columns = Json::array();
    for (const Column& c : t.columns) columns.push_back(c.name);
    columns.push_back("status");
    if (t.rowCount() > kRecordRowLimit || !t.csv_rows.empty()) {
      Sha256 hash;
      writeCsv(t, [&](std::string_view piece) { hash.update(piece); });
      list.push_back({{"name", t.name}, {"title", t.title}, {"columns", columns}, {"csv", t.name + ".csv"},
                      {"sha256", hash.hexDigest()}, {"row_count", t.rowCount()}, {"notes", t.notes}});
      continue;
    }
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
