// hunt: N hunter Crazyflies (default 4) encircle a target Crazyflie (red LED
// ring) on the vertices of a platonic solid (seed 000): take-off to the
// start positions, then the Hungarian assignment on the -cos cost with a
// re-assignment policy, references from design #1 (offline waypoints + pure
// pursuit), design #2 (online look-ahead) or our simultaneous timed arcs
// through the seed's spline, Olfati-Saber avoidance, and the seed's LQR
// tracker (send_setpoint) or the firmware's position loop. Every drone runs
// its firmware on the lean plant. Writes the trajectories, metrics, plots,
// an MP4; the comparison grid is a sweep spec (sweeps/comparison.toml).
#include "controllers/crazyflie/crazyflie_mjcf.h"
#include "controllers/hunting/hunt_decor.h"
#include "controllers/hunting/hunt_trace.h"
#include "experiments/hunt/hunt_studies.h"
#include "src/io/experiment.h"
#include "src/io/provenance.h"
#include "src/io/shared_params.h"

namespace pg {
namespace {

using namespace hunt_exp;

// the video's end: it stops this long after the encirclement is confirmed
// (no long idle tail), the run goes on without frames
struct HuntVideo {
  double after_encircled_s = 3.0;
};

ParamBinding<HuntVideo> HuntVideoParams() {
  ParamBinding<HuntVideo> b;
  b.Bind("video.after_encircled_s", &HuntVideo::after_encircled_s, "s",
         {0.0, 1e6},
         "the video ends this long after the encirclement is confirmed (the "
         "run goes on without frames)");
  return b;
}

// the studies beside the one run (hunt_studies.h), each without video
struct Studies {
  bool alphas = false, design1 = false;
};

ParamBinding<Studies> StudyParams() {
  ParamBinding<Studies> b;
  b.Renamed("compare.enabled",
            "a sweep: sweep experiments/hunt/sweeps/comparison.toml");
  b.Bind("sweep.alphas", &Studies::alphas,
         "also fly design 2 with small, default and large alphas and plot "
         "their vertex errors and paths");
  b.Bind("sweep.design1", &Studies::design1,
         "also fly design 1 with 10/20/50 waypoints (seed figure 16) and "
         "look-ahead 5/15/30 cm (figure 19)");
  return b;
}

void Declare(ParamSet& p) {
  HuntParams().Declare(p);
  StudyParams().Declare(p);
  HuntVideoParams().Declare(p);
  VideoParamBlock().Declare(p, VideoParams{true, 1280, 480});
  // honoured by every Simulation (src/sim/fault_injection.h)
  DebugParamBlock().Declare(p);
}

// overview and target views, the vertices and edges, a two-line overlay
void RecordHunt(HuntRun& run, const std::string& path,
                const VideoOptions& options, double after_encircled_s) {
  const HuntWorld& world = run.world();
  const hunt::HuntMetrics& metrics = run.metrics();
  const HuntSetup& s = world.setup();
  auto recorder = std::make_unique<Recorder>(
      world.sim().model(), path, options,
      std::vector<CameraView>{
          CameraView::Free(s.target_x, s.target_y, 0.7 * s.target_z,
                           2.2 * s.start_radius + 1.5, 60, -25),
          CameraView::Tracking(cf::DroneName(s.hunters), 2.5 * s.l + 0.8, 135,
                               -20)},
      2);
  recorder->renderer().set_decorator([&world, &metrics](mjvScene* scene) {
    hunt::DrawHunt(world, metrics.formed_now(), scene);
  });
  const std::string line1 = std::to_string(s.hunters) + " hunters (" +
                            hunt::SolidName(world.planner().solid()) +
                            "), red: target";
  auto encircled_at = std::make_shared<double>(-1.0);  // sim time [s]
  run.loop().Record(
      std::move(recorder),
      [&s, &metrics, line1] {
        return std::vector<std::string>{
            line1,
            SetupLabel(s) + (metrics.formed_now() ? "  -- ENCIRCLED" : "")};
      },
      [&world, &metrics, encircled_at, after_encircled_s] {
        const double t = world.sim().time();
        if (*encircled_at < 0 && metrics.encircled()) *encircled_at = t;
        return *encircled_at >= 0 && t >= *encircled_at + after_encircled_s;
      });
}

void PutMetrics(RunContext& ctx, const HuntRun& run, const RunResult& result) {
  const HuntSetup& s = run.world().setup();
  const hunt::Solid solid = hunt::SolidForCount(s.hunters);
  // avoidance reaching near the solid's edge pushes neighbours off their
  // vertices (docs/HUNTING.md); the planner caps d' at avoid.edge_fraction
  const double edge = hunt::EdgeLength(solid, s.l);
  const double avoid_d = hunt::AvoidanceDistanceFor(solid, s.l, s.flocking.d,
                                                    s.avoid_edge_fraction);
  const bool crowded = s.avoidance && avoid_d > 0.9 * edge;
  if (crowded) {
    ctx.folder.Log("hunt: note: avoidance distance " + FormatReadable(avoid_d) +
                   " m is within 10 % of the solid's edge length " +
                   FormatReadable(edge) +
                   " m: neighbours near their vertices repel each other "
                   "(raise hunt.l_m or lower avoid.distance_m)");
  }
  ctx.metrics = SummaryJson(run.Summary());
  // encircle_time_s counts from the start of hunting (the plots' clock is
  // the simulation's): both, and where hunting starts
  ctx.metrics["hunt_start_s"] = s.hunt_start_s;
  const double et = ctx.metrics["encircle_time_s"].is_number()
                        ? ctx.metrics["encircle_time_s"].get<double>()
                        : NAN;
  ctx.metrics["encircle_sim_time_s"] = et + s.hunt_start_s;
  ctx.metrics["hunters"] = s.hunters;
  ctx.metrics["solid"] = hunt::SolidName(solid);
  ctx.metrics["configuration"] = SetupLabel(s);
  ctx.metrics["edge_length_m"] = edge;
  ctx.metrics["avoidance_reaches_neighbours"] = crowded;
  ctx.metrics["avoidance_distance_m"] = avoid_d;
  ctx.folder.Log("hunt: " + SetupLabel(s) + ", " +
                 FormatReadable(result.real_time_factor(), 3) +
                 "x real time (video: " + (ctx.video ? "yes" : "no") + ")");
}

void RunStudies(RunContext& ctx, const HuntSetup& setup) {
  const Studies st = StudyParams().Read(ctx.params);
  const auto path_of = [&](const std::string& f) { return ctx.folder.Path(f); };
  if (st.alphas) {
    ctx.metrics["alpha_sweep"] =
        RunSweep("alpha_sweep", "Design 2: effect of the look-ahead gains",
                 setup, hunt::AlphaSweep(setup.alphas.alpha1), path_of);
  }
  if (st.design1) {
    ctx.metrics["waypoint_sweep"] =
        RunSweep("waypoint_sweep", "Design 1: 10, 20 and 50 waypoints", setup,
                 hunt::WaypointSweep(), path_of);
    ctx.metrics["lookahead_sweep"] =
        RunSweep("lookahead_sweep", "Design 1: pure-pursuit look-ahead", setup,
                 hunt::LookaheadSweep(), path_of);
  }
}

void Run(RunContext& ctx) {
  HuntSetup setup = HuntParams().Read(ctx.params);
  setup.duration = ctx.duration;
  setup.seed = ctx.seed;
  setup.visuals = ctx.video;
  HuntRun run(setup, ctx.progress);
  hunt::HuntTrace trace(setup.hunters);
  run.loop().Log(ctx.folder.Path("hunt.csv"), trace.Columns(),
                 run.sample_every(), [&](std::vector<double>& row) {
                   trace.Row(run.world(), run.metrics(),
                             run.world().sim().step_time(), row);
                 });
  if (ctx.video) {
    RecordHunt(run, ctx.folder.Path("hunt.mp4"),
               VideoOptionsFromParams(ctx.params),
               HuntVideoParams().Read(ctx.params).after_encircled_s);
  }
  const RunResult result = run.Run();
  trace.SavePlots(run.world(),
                  [&](const std::string& f) { return ctx.folder.Path(f); });
  PutMetrics(ctx, run, result);
  RunStudies(ctx, setup);
}

}  // namespace
}  // namespace pg

int main(int argc, char** argv) {
  const pg::ExperimentSpec spec{
      "hunt",
      "Cooperative hunting (seed 000): N hunter Crazyflies encircle a static "
      "or moving target Crazyflie on the vertices of a platonic solid; "
      "design 1/2 references, Hungarian assignment, avoidance, LQR or "
      "firmware tracking.",
      25.0,
      pg::Declare,
      /*declares_shared_blocks=*/true,
      pg::hunt_exp::ValidateHuntParams};
  return pg::RunExperiment(argc, argv, spec, pg::Run);
}
