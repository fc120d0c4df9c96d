// Reading a monte_carlo scenario: the metrics, the moves and the push, and the `vary` entries
// (key_distributions.h), checked against the strict hexapod reader before any sample is drawn.
//
// Tests: tests/sim/kinds/monte_carlo_test.cc and range_ends_test.cc (the reader's refusals).
#include <algorithm>
#include <cmath>

#include "sim/config/hexapod_reader.h"
#include "sim/kinds/key_distributions.h"
#include "sim/kinds/monte_carlo_study.h"

namespace hexbench::sim::monte_carlo {
namespace {

using units::kDeg;

// samples, metrics, and the moves and the push (read only for the metrics that use them).
void readChoices(KindInput& in, Study& s) {
  YamlMap& parameters = in.parameters;
  s.samples = std::size_t(std::max(0, parameters.integer("samples", Range::closed(1, 1e6))));
  s.groups = !parameters.has("metrics") ? kMetricGroups
             : parameters.isScalar("metrics") ? std::vector<std::string>{parameters.choice("metrics", kMetricGroups)}
                                              : parameters.choiceList("metrics", kMetricGroups);
  const bool moves = s.chosen("table3") || s.chosen("table3_compensated") || s.chosen("safety");
  for (const char* key : {"translation_mm", "rotation_deg", "push_N"}) {
    const bool push = std::string(key) == "push_N";
    const bool used = push ? s.chosen("lateral_stiffness") : moves;
    if (parameters.has(key) && !used) {
      parameters.claim(key);
      in.problem(parameters, key, parameters.isScalar(key) ? parameters.text(key) : "",
                 std::string("is used by ") +
                     (push ? "the lateral_stiffness metrics" : "the table3, table3_compensated and safety metrics") +
                     " only, and none of them is chosen");
    }
  }
  if (moves) {
    s.translation = parameters.optionalQuantity("translation_mm", kMoveRange_mm).value_or(6e-3);
    s.rotation = parameters.optionalQuantity("rotation_deg", kTiltRange_deg).value_or(0.6 * kDeg);
  }
  if (s.chosen("lateral_stiffness")) s.push = parameters.optionalQuantity("push_N", kPushRange_N).value_or(1000.0);
  s.metrics = metricsOf(s.groups, s.nominal.requirements);
}

}  // namespace

std::unique_ptr<Study> readStudy(KindInput& in) {
  auto s = std::make_unique<Study>();
  s->nominal = in.context.hexapod;
  s->solver = in.context.solver;
  s->seed = in.context.seed;
  readChoices(in, *s);
  std::optional<KeyDistributions> d = readKeyDistributions(in, "vary");
  if (!d) return nullptr;
  s->tree = d->tree;
  s->inputs = std::move(d->inputs);
  return s;
}

}  // namespace hexbench::sim::monte_carlo
