// The key figures a kind gives its report and the run index (ResultSet::figures): each checked
// requirement's worst case over the rows it was checked on, and the figures no requirement bounds.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/config/requirements.h"
#include "sim/kinds/table3_moves.h"
#include "sim/report/results.h"

namespace hexbench::sim {

/// Each requirement checked over many rows (moves, samples, axes), with its worst measured value:
/// the largest against a maximum, the smallest against a minimum.
class RequirementTally {
 public:
  /// `context` ends every figure's name ("rigid commands"); `rows` counts them ("moves").
  explicit RequirementTally(std::string context = "", std::string rows = "rows")
      : context_(std::move(context)), rows_(std::move(rows)) {}
  /// One check of `requirement` on a row named `where`, `measured` in its report unit; `load`
  /// names the load case when the requirement itself is for both. A NaN (a solve that did not
  /// converge) is counted as missing; a requirement with no value at all is "not shown".
  void add(const Requirement& requirement, double measured, const std::string& where,
           std::optional<LoadCase> load = std::nullopt);
  void add(const MoveVerdict& verdict, const std::string& where, LoadCase load);
  bool empty() const { return entries_.empty(); }
  /// One figure per requirement (and load case), in the order first checked.
  void appendTo(std::vector<KeyFigure>& figures) const;

 private:
  struct Entry {
    const Requirement* requirement;
    std::optional<LoadCase> load;
    double worst;
    std::string where;
    int checked = 0, failed = 0, missing = 0;
  };
  std::string context_, rows_;
  std::vector<Entry> entries_;
};

/// A figure checked once: against `requirement`, or (null) marked kNoRequirement. `measured` is in
/// `unit`, which is the requirement's report unit.
KeyFigure checkedFigure(const std::string& what, double measured, const char* unit, const Requirement* requirement,
                        int significant = 4);
/// A figure no requirement bounds.
KeyFigure informativeFigure(const std::string& what, const std::string& value);
/// The lateral stiffness along x and y (N/µm, NaN: not converged) against its requirement, each
/// with the references the file declares in its detail; `where` names the point and load.
void addLateralFigures(std::vector<KeyFigure>& figures, const Requirements& requirements, double x_N_per_um,
                       double y_N_per_um, const std::string& where);
/// "platform alone" or "with the payload".
const char* loadText(LoadCase load);

}  // namespace hexbench::sim
