#include "experiments/hunt/hunt_studies.h"

#include <sstream>

namespace pg::hunt_exp {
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

nlohmann::json RunSweep(
    const std::string& name, const std::string& title, const HuntSetup& base,
    const std::vector<hunt::PlannerVariant>& variants,
    const std::function<std::string(const std::string&)>& path_of) {
  hunt::SweepPlot plot(title);
  for (const hunt::PlannerVariant& v : variants) {
    HuntSetup s = base;
    s.visuals = false;  // no video in a sweep
    v.apply(s);
    HuntRun run(s);
    plot.Begin(v.label, s.hunters, 2.0 * s.start_radius);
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
