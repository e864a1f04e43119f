// cf_attitude_analysis: seed 000's attitude-loop chain rebuilt from the
// firmware gains (closed loops, Hankel singular values, first- and
// second-order models, 6/8-state ZOH models, LQR), compared number by number
// with the seed, plotted as its figures 8, 10 and 11, and checked against a
// roll step flown by the MuJoCo Crazyflie with the firmware cascade.
#include "experiments/cf_attitude_analysis/analysis.h"
#include "experiments/cf_attitude_analysis/flight.h"
#include "experiments/cf_attitude_analysis/report.h"
#include "src/io/csv_log.h"
#include "src/io/experiment.h"
#include "src/io/shared_params.h"
#include "src/sim/error.h"

namespace pg {
namespace {

void Declare(ParamSet& p) {
  att::AnalysisParams().Declare(p);
  att::FlightParams().Declare(p);
  VideoParamBlock().Declare(p);
  // honoured by every Simulation the run builds (src/sim/fault_injection)
  DebugParamBlock().Declare(p);
}

// Everything the configuration decides, checked before the run folder
// exists: the analytic chain is cheap (well under a second), so it is
// computed once here to reject gains it cannot analyse (e.g. an unstable
// closed loop) naming the keys.
void Validate(const ParamSet& p) {
  const att::AnalysisSetup setup = att::AnalysisSetupFromParams(p);
  att::FlightSetupFromParams(p, att::FirmwareGains(setup),
                             setup.crazyflie.mass_kg,
                             setup.crazyflie.motor_tau_s);
  try {
    att::RunAnalysis(setup);
  } catch (const Error& e) {
    throw Error(
        "parameters gains.*, analysis.*, lqr.*, crazyflie.*, plot.*: the "
        "attitude-loop analysis cannot be made with these values: " +
        std::string(e.what()));
  }
}

void Run(RunContext& ctx) {
  // the analytic chain
  const att::AnalysisSetup setup = att::AnalysisSetupFromParams(ctx.params);
  const att::Analysis analysis = att::RunAnalysis(setup);
  ctx.metrics.update(att::AnalysisMetrics(analysis));
  att::WriteAnalysisCsvs(analysis, ctx.folder);

  // the real plant: hover, then a roll set-point step
  const att::FlightSetup flight_setup = att::FlightSetupFromParams(
      ctx.params, att::FirmwareGains(setup), setup.crazyflie.mass_kg,
      setup.crazyflie.motor_tau_s);
  const att::FlightResult flight =
      att::FlyRollStep(flight_setup, analysis, ctx);
  ctx.metrics["flight"] = att::FlightMetrics(flight_setup, flight);
  if (ctx.video) ctx.metrics["video_frames"] = flight.video_frames;

  // report and plots
  att::WriteReport(analysis, flight_setup, flight, ctx.folder, ctx.metrics);
  att::WritePlots(analysis, flight_setup, flight, ctx.folder);
  const auto& full = analysis.step_metrics[0];
  ctx.folder.Log("cf_attitude_analysis: " +
                 std::to_string(ctx.metrics["seed_numbers_agree"].get<int>()) +
                 " of " +
                 std::to_string(ctx.metrics["seed_numbers"].get<int>()) +
                 " seed numbers agree; roll step rise " +
                 FormatDouble(flight.metrics.rise_time) + " s (full model " +
                 FormatDouble(full.rise_time) + " s), overshoot " +
                 FormatDouble(flight.metrics.overshoot_pct) + " % (" +
                 FormatDouble(full.overshoot_pct) + " %)");
}

}  // namespace
}  // namespace pg

int main(int argc, char** argv) {
  const pg::ExperimentSpec spec{
      "cf_attitude_analysis",
      "Seed 000's Crazyflie attitude-loop analysis from the firmware gains: "
      "inner and outer closed loops, Hankel singular values, first-order and "
      "averaged models, second-order models, 6/8-state ZOH models and the LQR "
      "gain, each compared with the seed (attitude_chain.md); Bode and step "
      "plots (seed figures 8, 10, 11); and a roll set-point step flown by the "
      "MuJoCo Crazyflie with the firmware cascade, overlaid on the models.",
      3.0,
      pg::Declare,
      /*declares_shared_blocks=*/true,
      pg::Validate};
  return pg::RunExperiment(argc, argv, spec, pg::Run);
}
