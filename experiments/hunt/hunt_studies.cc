#include "experiments/hunt/hunt_studies.h"

namespace pg::hunt_exp {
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
