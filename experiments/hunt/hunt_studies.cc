#include "experiments/hunt/hunt_studies.h"

#include <sstream>

#include "controllers/hunting/sweep_plot.h"
#include "src/io/csv_log.h"

namespace pg::hunt_exp {
namespace {

std::vector<SweepVariant> Family(
    const HuntSetup& base, const std::vector<double>& values,
    const std::function<std::string(double)>& label,
    const std::function<void(HuntSetup&, double)>& set) {
  std::vector<SweepVariant> out;
  for (const double v : values) {
    HuntSetup s = base;
    s.visuals = false;  // no video in a sweep
    set(s, v);
    out.push_back({label(v), s});
  }
  return out;
}

}  // namespace

std::vector<ComparisonRow> RunComparison(const HuntSetup& base) {
  std::vector<ComparisonRow> rows;
  // from the ring nobody comes near anybody, so avoidance and downwash
  // change nothing there; the cluster start makes paths cross
  for (int k = 0; k < 2 * 3 * 2 * 2 * 2; ++k) {
    HuntSetup s = base;
    s.visuals = false;  // no video in the grid
    s.cluster_start = k / 24 == 1;
    const int design = 1 + k / 8 % 3;  // 3: simultaneous
    s.design = design == 3 ? 1 : design;
    s.improvement = design == 3;
    s.motion = k / 4 % 2 ? TargetMotion::kCircle : TargetMotion::kStatic;
    s.avoidance = k / 2 % 2 == 0;
    s.aero.downwash = k % 2 == 1;
    rows.push_back({s, RunHunt(s)});
  }
  return rows;
}

std::string ComparisonMarkdown(const std::vector<ComparisonRow>& rows) {
  std::ostringstream o;
  o << "# Hunting comparison\n\n";
  if (!rows.empty()) {
    const HuntSetup& s = rows[0].setup;
    o << s.hunters << " hunters, l = " << s.l << " m, tolerance " << s.tolerance
      << " m, controller " << (s.path == ControlPath::kLqr ? "lqr" : "firmware")
      << ", " << s.duration << " s simulated; times from the start of hunting ("
      << s.hunt_start_s << " s).\n\n";
  }
  std::vector<std::string> head = {"start", "reference", "target", "avoidance",
                                   "downwash"};
  for (const std::string& h : hunt::SummaryHeader()) head.push_back(h);
  auto line = [&o](const std::vector<std::string>& cells) {
    for (const std::string& c : cells) o << "| " << c << " ";
    o << "|\n";
  };
  line(head);
  for (size_t i = 0; i < head.size(); ++i) o << "|---";
  o << "|\n";
  for (const ComparisonRow& r : rows) {
    const HuntSetup& s = r.setup;
    std::vector<std::string> cells = {
        s.cluster_start ? "cluster" : "ring",
        s.improvement ? "simultaneous" : "design " + std::to_string(s.design),
        MotionName(s.motion), s.avoidance ? "on" : "off",
        s.aero.downwash ? "on" : "off"};
    for (const std::string& c : hunt::SummaryCells(r.summary))
      cells.push_back(c);
    line(cells);
  }
  return o.str();
}

std::vector<SweepVariant> AlphaVariants(const HuntSetup& base) {
  return Family(
      base, {0.03, base.alphas.alpha1, 0.3},
      [](double a) { return "alpha1 = alpha2 = " + FormatDouble(a); },
      [](HuntSetup& s, double a) {
        s.design = 2;
        s.alphas.alpha1 = a;
        s.alphas.alpha2 = a;
      });
}

std::vector<SweepVariant> WaypointVariants(const HuntSetup& base) {
  return Family(
      base, {10, 20, 50},
      [](double n) { return FormatDouble(n) + " waypoints"; },
      [](HuntSetup& s, double n) {
        s.design = 1;
        s.improvement = false;
        s.waypoints = static_cast<int>(n);
      });
}

std::vector<SweepVariant> LookaheadVariants(const HuntSetup& base) {
  return Family(
      base, {0.05, 0.15, 0.30},
      [](double l) { return "look-ahead " + FormatDouble(100 * l) + " cm"; },
      [](HuntSetup& s, double l) {
        s.design = 1;
        s.improvement = false;
        s.lookahead_m = l;
      });
}

nlohmann::json RunSweep(
    const std::string& name, const std::string& title,
    const std::vector<SweepVariant>& variants,
    const std::function<std::string(const std::string&)>& path_of) {
  hunt::SweepPlot plot(title);
  for (const SweepVariant& v : variants) {
    HuntRun run(v.setup);
    plot.Begin(v.label, v.setup.hunters, 2.0 * v.setup.start_radius);
    run.OnSample([&](Simulation& sim) {
      plot.Sample(sim.time(), run.metrics().errors(), run.world());
    });
    run.Run();
    plot.End(run.Summary());
  }
  plot.Save(name, path_of);
  return plot.results();
}

}  // namespace pg::hunt_exp
