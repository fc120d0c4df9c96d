#include "sim/kinds/key_figures.h"

#include <cmath>

#include "common/text.h"

namespace hexbench::sim {
namespace {

std::string withUnit(double value, const char* unit, int significant = 4) {
  return formatNumber(value, significant) + (unit[0] != '\0' ? std::string(" ") + unit : "");
}

}  // namespace

const char* loadText(LoadCase load) { return load == LoadCase::kWithPayload ? "with the payload" : "platform alone"; }

void RequirementTally::add(const Requirement& requirement, double measured, const std::string& where,
                           std::optional<LoadCase> load) {
  if (requirement.load) load.reset();  // its own name says its load case
  Entry* entry = nullptr;
  for (Entry& e : entries_)
    if (e.requirement == &requirement && e.load == load) entry = &e;
  if (entry == nullptr) {
    entries_.push_back({&requirement, load, measured, where});
    entry = &entries_.back();
  }
  if (std::isnan(measured)) {  // a row whose solve did not converge: counted, never a value
    ++entry->missing;
    return;
  }
  if (entry->checked == 0) entry->worst = measured, entry->where = where;
  ++entry->checked;
  entry->failed += requirement.met(measured * requirement.info().to_si) ? 0 : 1;
  const bool worse = requirement.upper() ? measured > entry->worst : measured < entry->worst;
  if (worse) entry->worst = measured, entry->where = where;
}

void RequirementTally::add(const MoveVerdict& verdict, const std::string& where, LoadCase load) {
  for (const RequirementCheck& c : verdict.checks) add(*c.requirement, c.measured, where, load);
}

void RequirementTally::appendTo(std::vector<KeyFigure>& figures) const {
  for (const Entry& e : entries_) {
    KeyFigure f;
    const Requirement& r = *e.requirement;
    f.what = r.whatAndLoad() + (e.load ? std::string(", ") + loadText(*e.load) : "") + (context_.empty() ? "" : ", " + context_);
    f.value = withUnit(e.worst, r.info().unit) + (e.where.empty() ? "" : " (" + e.where + ")");
    f.required = r.bound();
    if (e.checked == 0) {
      f.value = "not computed";
      f.verdict = KeyFigure::Verdict::kNotShown;
      f.detail = "no " + rows_ + " converged";
      figures.push_back(std::move(f));
      continue;
    }
    f.verdict = e.failed > 0 ? KeyFigure::Verdict::kFails : KeyFigure::Verdict::kMeets;
    if (e.checked > 1)
      f.detail = e.failed > 0 ? std::to_string(e.failed) + " of " + std::to_string(e.checked) + " " + rows_ + " fail"
                              : "all " + std::to_string(e.checked) + " " + rows_;
    if (e.missing > 0) f.detail += (f.detail.empty() ? "" : "; ") + std::to_string(e.missing) + " not converged";
    figures.push_back(std::move(f));
  }
}

KeyFigure checkedFigure(const std::string& what, double measured, const char* unit, const Requirement* requirement,
                        int significant) {
  KeyFigure f;
  f.what = what;
  f.value = std::isfinite(measured) ? withUnit(measured, unit, significant) : "not computed";
  if (requirement == nullptr) {
    f.required = kNoRequirement;
    f.verdict = KeyFigure::Verdict::kUndeclared;
  } else {
    f.required = requirement->bound();
    f.verdict = !std::isfinite(measured)                                ? KeyFigure::Verdict::kNotShown
                : requirement->met(measured * requirement->info().to_si) ? KeyFigure::Verdict::kMeets
                                                                          : KeyFigure::Verdict::kFails;
  }
  return f;
}

void addLateralFigures(std::vector<KeyFigure>& figures, const Requirements& requirements, double x, double y,
                       const std::string& where) {
  const Requirement* r = requirements.find(Quantity::kLateralStiffness, LoadCase::kWithPayload);
  for (int axis = 0; axis < 2; ++axis) {
    KeyFigure f = checkedFigure(std::string("lateral stiffness along ") + (axis == 0 ? "x" : "y") + ", " + where,
                                axis == 0 ? x : y, "N/um", r);
    std::string quoted;
    const ReferenceId measured = axis == 0 ? ReferenceId::kLateralStiffnessMeasuredX : ReferenceId::kLateralStiffnessMeasuredY;
    for (const ReferenceId id : {ReferenceId::kLateralStiffnessSimulated, measured})
      if (const Reference* ref = requirements.reference(id))
        quoted += (quoted.empty() ? "reference " : "; ") + ref->quoted();
    f.detail = quoted;
    figures.push_back(std::move(f));
  }
}

KeyFigure informativeFigure(const std::string& what, const std::string& value) {
  KeyFigure f;
  f.what = what;
  f.value = value;
  return f;
}

}  // namespace hexbench::sim
