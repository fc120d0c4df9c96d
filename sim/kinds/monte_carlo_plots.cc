// The monte_carlo kind's plots: histograms of the metrics and the sensitivity tornado.
//
// Tests: tests/sim/kinds/monte_carlo_test.cc and tests/sim/report/plot_test.cc (the plots are drawn
//  from a run).
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/text.h"
#include "sim/kinds/monte_carlo_study.h"
#include "sim/report/plot.h"

namespace hexbench::sim::monte_carlo {

Plot histogramPlot(const Study& study, const std::vector<std::vector<double>>& ok_metrics,
                   const std::vector<double>& nominal_values) {
  Plot p;
  p.name = "histograms";
  p.title = "Monte Carlo: each metric over the samples (nominal dashed, requirement in vermillion)";
  const std::size_t n = study.metrics.size();
  const int columns = n <= 4 ? 2 : 4;
  const int rows_of_panels = int((n + std::size_t(columns) - 1) / std::size_t(columns));
  p.width = 420 * columns;
  p.height = 110 + 300 * rows_of_panels;
  std::string data, script = "set multiplot layout " + std::to_string(rows_of_panels) + "," + std::to_string(columns) +
                                 " title TITLE font ',13'\nset grid ytics\nset style fill solid 0.7 border -1\nunset key\n"
                                 "set yrange [0:*]\n"
                                 "set ylabel 'samples'\nset xtics font ',8' rotate by 30 right\n";
  for (std::size_t m = 0; m < n; ++m) {
    const std::vector<double>& v = ok_metrics[m];
    // Bins: about √n, between 10 and 40, over the samples' range (and the nominal's).
    if (v.empty()) {
      // Nothing to count: an empty panel that says so (its data block keeps the indices in step).
      data += "0 0\n\n\n";
      script += "set title " + gnuplotString(study.metrics[m].name) + " font ',10'\nunset arrow\nset xrange [0:1]\n"
                "set label 1 'no sample ok' at graph 0.5, graph 0.5 center\nplot 'DATA' index " + std::to_string(m) +
                " using 1:2 with points ps 0 notitle\nunset label 1\n";
      continue;
    }
    double lo = std::isfinite(nominal_values[m]) ? nominal_values[m] : std::numeric_limits<double>::infinity();
    double hi = std::isfinite(nominal_values[m]) ? nominal_values[m] : -std::numeric_limits<double>::infinity();
    for (const double x : v) lo = std::min(lo, x), hi = std::max(hi, x);
    const int bins = std::clamp(int(std::sqrt(double(v.size()))), 10, 40);
    if (!(hi > lo)) hi = lo + (std::isfinite(lo) ? std::max(1e-9, 1e-6 * std::abs(lo)) : 1.0);
    const double width = (hi - lo) / bins;
    std::vector<int> counts(std::size_t(bins), 0);
    for (const double x : v) counts[std::size_t(std::min(bins - 1, int((x - lo) / width)))]++;
    for (int b = 0; b < bins; ++b) data += formatNumber(lo + (b + 0.5) * width, 12) + " " + std::to_string(counts[std::size_t(b)]) + "\n";
    data += "\n\n";
    const Metric& metric = study.metrics[m];
    std::string panel = "set title " + gnuplotString(metric.name) + " font ',10'\nset boxwidth " + formatNumber(width * 0.9, 12) + "\n";
    panel += "unset arrow\n";
    if (std::isfinite(nominal_values[m]))
      panel += "set arrow from " + formatNumber(nominal_values[m], 12) + ", graph 0 to " + formatNumber(nominal_values[m], 12) +
               ", graph 1 nohead dt 2 lw 2 lc " + gnuplotColour(kPlotColours[6]) + "\n";
    if (std::isfinite(metric.bound) && metric.bound >= lo - 0.5 * (hi - lo) && metric.bound <= hi + 0.5 * (hi - lo))
      panel += "set arrow from " + formatNumber(metric.bound, 12) + ", graph 0 to " + formatNumber(metric.bound, 12) +
               ", graph 1 nohead lw 2 lc " + gnuplotColour(kPlotColours[3]) + "\n";
    panel += "set xrange [" + formatNumber(std::min(lo, std::isfinite(metric.bound) && metric.bound >= lo - 0.5 * (hi - lo) ? metric.bound : lo) - 0.5 * width, 12) +
             ":" + formatNumber(std::max(hi, std::isfinite(metric.bound) && metric.bound <= hi + 0.5 * (hi - lo) ? metric.bound : hi) + 0.5 * width, 12) + "]\n";
    panel += "plot 'DATA' index " + std::to_string(m) + " using 1:2 with boxes lc " + gnuplotColour(kPlotColours[0]) + "\n";
    script += panel;
  }
  p.data = data;
  p.script = script + "unset multiplot\n";
  return p;
}

Plot tornadoPlot(const Study& study, const std::vector<std::vector<double>>& rho, std::size_t ok) {
  Plot p;
  p.name = "tornado";
  p.title = "Monte Carlo: the inputs each metric depends on most (Spearman rank correlation; blue rises with the input, "
            "vermillion falls; grey: within 2/sqrt(n), not told from none)";
  const std::size_t n = study.metrics.size();
  const int columns = n <= 4 ? 2 : 3;
  const int rows_of_panels = int((n + std::size_t(columns) - 1) / std::size_t(columns));
  const std::size_t top = std::min<std::size_t>(8, study.inputs.size());
  p.width = 760 * columns;
  p.height = 110 + 300 * rows_of_panels;
  const double noise = ok > 0 ? 2.0 / std::sqrt(double(ok)) : 1.0;
  std::string data, script = "set multiplot layout " + std::to_string(rows_of_panels) + "," + std::to_string(columns) +
                                 " title TITLE font ',13'\nset grid xtics\nunset key\nset xrange [-1:1]\n"
                                 "set style fill solid 0.8 border -1\nset ytics font ',8'\nset xtics font ',8'\n"
                                 "set lmargin 44\n"
                                 "set xlabel 'rank correlation' font ',9'\n";
  for (std::size_t m = 0; m < n; ++m) {
    std::vector<std::size_t> order(study.inputs.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    const auto magnitude = [&](std::size_t k) { return std::isfinite(rho[k][m]) ? std::abs(rho[k][m]) : -1.0; };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return magnitude(a) > magnitude(b); });
    // Largest at the top: y = top - rank.
    for (std::size_t r = 0; r < top; ++r) {
      const std::size_t k = order[r];
      const double value = std::isfinite(rho[k][m]) ? rho[k][m] : 0.0;
      data += std::to_string(top - r) + " " + formatNumber(value, 9) + " " + (value >= 0 ? "0" : "1") + " " +
              gnuplotDataLabel(study.inputs[k].path) + "\n";
    }
    data += "\n\n";
    script += "set title " + gnuplotString(study.metrics[m].name) + " font ',10'\nset yrange [0.4:" + std::to_string(top) + ".6]\n"
              "set object 1 rect from " + formatNumber(-noise, 6) + ", graph 0 to " + formatNumber(noise, 6) +
              ", graph 1 fc " + gnuplotColour(kPlotLightGrey) + " fs solid 0.5 noborder behind\n"
              "plot 'DATA' index " + std::to_string(m) + " using (0):1:(0):2:($1-0.35):($1+0.35):($3 == 0 ? 0x0072B2 : 0xD55E00):ytic(4) "
              "with boxxyerror lc rgb variable\nunset object 1\n";
  }
  p.data = data;
  p.script = script + "unset multiplot\n";
  return p;
}

}  // namespace hexbench::sim::monte_carlo
