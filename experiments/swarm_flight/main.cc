// swarm_flight: N Crazyflies (default 4) take off, fly a formation and land,
// all through the commander of each drone's firmware. Writes the
// trajectories, metrics (tracking RMSE, max tilt, minimum separation,
// collisions: controllers/crazyflie/swarm_metrics.h), plots, and an MP4 of
// an overview and a chase view.
#include "controllers/crazyflie/swarm_metrics.h"
#include "experiments/swarm_flight/swarm.h"
#include "src/io/experiment.h"
#include "src/io/provenance.h"
#include "src/run/run_loop.h"

namespace pg {
namespace {

void Declare(ParamSet& p) {
  SwarmParams().Declare(p);
  LogParamBlock().Declare(p, LogParams{10});
  VideoParamBlock().Declare(p, VideoParams{true, 1280, 480});
  // honoured by every Simulation (src/sim/fault_injection.h)
  DebugParamBlock().Declare(p);
}

void RecordVideo(RunContext& ctx, SwarmFlight& flight, RunLoop& loop) {
  const SwarmSetup& s = flight.setup();
  const double r = flight.formation().radius(), h = s.formation.height;
  const std::string line = std::to_string(flight.n()) + " Crazyflies, " +
                           s.formation.pattern + " formation";
  loop.Record(std::make_unique<Recorder>(
                  flight.sim().model(), ctx.folder.Path("swarm_flight.mp4"),
                  VideoOptionsFromParams(ctx.params),
                  std::vector<CameraView>{
                      CameraView::Free(0, 0, 0.6 * h, 2.0 * r + 1.0, 60, -25),
                      CameraView::Tracking("cf0", 0.45, 135, -20)},
                  2),
              [line] { return std::vector<std::string>{line}; });
}

void Run(RunContext& ctx) {
  SwarmSetup setup = SwarmParams().Read(ctx.params);
  setup.schedule.duration_s = ctx.duration;
  setup.seed = ctx.seed;
  setup.visuals = ctx.video;
  SwarmFlight flight(setup);
  const cf::FormationScript& script = flight.script();
  cf::SwarmMetrics m(
      flight.swarm(),
      [&script](int i, double t) { return script.Reference(i, t); },
      setup.schedule.takeoff_s);
  RunLoop loop(flight.sim(), {ctx.duration, "swarm_flight", ctx.progress});
  loop.Add([&](Simulation&) { m.Contacts(); });
  loop.Log(ctx.folder.Path("swarm.csv"), m.Columns(),
           LogParamBlock().Read(ctx.params).decimation,
           [&](std::vector<double>& row) { m.Sample(row); });
  if (ctx.video) RecordVideo(ctx, flight, loop);
  const RunResult r = loop.Run();
  bool landed = true;
  for (int i = 0; i < flight.n(); ++i)
    landed = landed && flight.swarm().Position(i)[2] < 0.05;
  ctx.metrics["drones"] = flight.n();
  m.Put(ctx.metrics);
  ctx.metrics["all_landed"] = landed;
  ctx.metrics["formation_radius_m"] = flight.formation().radius();
  ctx.metrics["simulated_s"] = r.simulated_s;
  ctx.folder.Log("swarm_flight: " + std::to_string(flight.n()) + " drones, " +
                 FormatReadable(r.real_time_factor(), 3) +
                 "x real time (with video: " + (ctx.video ? "yes" : "no") +
                 ")");
  m.SavePlots([&](const std::string& f) { return ctx.folder.Path(f); });
}

}  // namespace
}  // namespace pg

int main(int argc, char** argv) {
  const pg::ExperimentSpec spec{
      "swarm_flight",
      "N Crazyflie 2.1s take off, fly a formation and land, each through its "
      "firmware's commander and PID cascade on the lean MuJoCo plant.",
      14.0,
      pg::Declare,
      /*declares_shared_blocks=*/true,
      pg::ValidateSwarmParams};
  return pg::RunExperiment(argc, argv, spec, pg::Run);
}
