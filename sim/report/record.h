// The JSON record of a scenario run (record.json), written with nlohmann-json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/report/results.h"

namespace hexbench::sim {

/// The JSON value type of records (keys stay in the order they were set).
using Json = nlohmann::ordered_json;

/// Tables of more rows than this are not embedded in a record: it names their CSV, with its
/// SHA-256 and row count.
inline constexpr std::size_t kRecordRowLimit = 5000;

/// The tables as the record holds them: name, title, columns (status last), rows (numbers, or
/// null where a cell is empty or not finite), notes. A table over kRecordRowLimit rows has, in
/// place of its rows, `csv` (its file in the result folder), `sha256` (of that file's bytes) and
/// `row_count`.
Json tablesJson(const std::vector<ResultTable>& tables);

/// The record as text: every string and key made valid UTF-8 (common/text.h, utf8Escaped),
/// indented, a final newline.
std::string recordText(const Json& record);

}  // namespace hexbench::sim
