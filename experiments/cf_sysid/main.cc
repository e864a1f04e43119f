// cf_sysid: identification of a Crazyflie 2.1 from simulated experiments on
// the full MuJoCo plant with the firmware cascade, with Ceres: the PWM to
// thrust map and the motor time constant on a thrust stand, the yaw torque
// coefficient on a yaw bearing, the mass from hover, and first- and
// second-order models of the attitude loop from roll steps and a chirp,
// compared with the seed's analytic reductions. Noise-free, noisy and
// outlier-corrupted data; a markdown table, metrics, plots and an MP4.
#include "experiments/cf_sysid/parts.h"
#include "src/io/csv_log.h"
#include "src/io/experiment.h"
#include "src/sim/error.h"

namespace pg {
namespace {

void Run(RunContext& ctx) {
  sysid::Tables tables;
  const sysid::Maps maps = sysid::RunStandPart(ctx, tables);
  const double mass = sysid::RunHoverPart(ctx, tables, maps);
  sysid::RunAttitudePart(ctx, tables, mass, maps.clean);
  ctx.folder.WriteText("sysid_table.md",
                       sysid::TableMarkdown(tables, ctx.params));
}

// The fits need the whole attitude flight (48 bytes per physics step):
// its length is bounded so that it fits in memory.
void Validate(const ParamSet& p) {
  constexpr double kMaxFlight = 3600.0;  // s: about 170 MB of records
  const double d = p.GetDouble("run.duration_s");
  if (d > kMaxFlight) {
    throw Error("parameter 'run.duration_s': " + FormatDouble(d) +
                " s; cf_sysid keeps its attitude flight for the fits, at "
                "most " +
                FormatDouble(kMaxFlight) + " s");
  }
}

}  // namespace
}  // namespace pg

int main(int argc, char** argv) {
  const pg::ExperimentSpec spec{
      "cf_sysid",
      "System identification of a Crazyflie 2.1 on the MuJoCo plant with the "
      "firmware cascade (Ceres): thrust map and motor lag (thrust stand), yaw "
      "torque coefficient (yaw bearing), mass (hover), attitude-loop first- "
      "and second-order models (roll steps and chirp) against the seed's "
      "analytic reductions; noise-free, noisy and with outliers. --duration "
      "is the attitude flight's length.",
      16.0,
      pg::sysid::DeclareSysidParams,
      /*declares_shared_blocks=*/true,
      pg::Validate};
  return pg::RunExperiment(argc, argv, spec, pg::Run);
}
