// pingpong: seed 004's closed loop. A launcher throws a table-tennis ball
// towards a six-joint arm; every frame of the camera cam_main is rendered,
// tracked and mapped to the flight plane; the flight is fitted and
// predicted to the arm's plane (for planning at 0.3 s and 0.7 s into the
// flight, and continuously); the seed's IK and a sigmoid reference move the
// paddle to the hit point just in time under the manufacturer's PD or
// computed torque. N throws; writes frames/arm/throws CSVs, metrics (hit
// rate, prediction errors, detection rate, joint RMSE in the seed's table),
// plots and an MP4 of the scene beside the camera view with overlays.
// Memory is flat with the number of throws: frames.csv and arm.csv are
// streamed, and only the first throw's records are kept (for its plots).
#include <chrono>
#include <memory>

#include "controllers/arm/tracking_metrics.h"
#include "experiments/pingpong/rally.h"
#include "experiments/pingpong/report.h"
#include "experiments/pingpong/setup.h"
#include "experiments/pingpong/video.h"
#include "src/io/csv_log.h"
#include "src/io/experiment.h"
#include "src/io/interrupt.h"
#include "src/io/progress.h"
#include "src/io/provenance.h"
#include "src/io/shared_params.h"
#include "src/render/recorder.h"
#include "src/sim/error.h"

namespace pg {
namespace {

// records of the first throw kept for its plots (a 1.3 s throw has about
// 220 frames and 650 arm rows; a longer one is plotted from its start).
// Within a throw the vision pipeline keeps its detections for the fit: a
// throw is one flight.
constexpr std::size_t kPlotRecords = 20000;

void Declare(ParamSet& p) {
  PingpongParams().Declare(p);
  VideoParams v;  // the scene beside the camera view, no shadows
  v.width = 1280;
  v.height = 400;
  v.shadows = false;
  VideoParamBlock().Declare(p, v);
}

// The rig, calibrated (when camera.calibrate) before the run folder exists:
// whether the chessboard is found in the rendered views is decided by the
// configuration alone. Validate builds it, Run uses it.
std::unique_ptr<PingpongRig> g_rig;

std::unique_ptr<PingpongRig> MakeRig(const ParamSet& p, double duration) {
  const PingpongSetup setup = PingpongSetupFromParams(p, duration);
  const VideoOptions vo = VideoOptionsFromParams(p);
  try {
    return std::make_unique<PingpongRig>(setup, vo.backend, vo.width / 2,
                                         vo.height, vo.shadows);
  } catch (const Error& e) {
    if (!setup.calibrate) throw;
    throw Error("parameter 'camera.width' / 'camera.height': " +
                std::to_string(setup.cam_width) + " x " +
                std::to_string(setup.cam_height) + " px: " + e.what() +
                "; use a larger camera image or camera.calibrate=false");
  }
}

void Validate(const ParamSet& p) {
  const double duration = p.GetDouble("run.duration_s");
  CheckPingpongSetup(PingpongSetupFromParams(p, duration));
  g_rig = MakeRig(p, duration);
}

void PutCalibration(RunContext& ctx, const PingpongRig& rig) {
  ctx.metrics["calibration_focal_error"] = rig.calibration().focal_error;
  ctx.metrics["calibration_principal_error_px"] =
      rig.calibration().principal_error_px;
  ctx.metrics["calibration_position_error_m"] =
      rig.calibration().position_error_m;
  if (rig.calibrations().size() > 1) {
    const CalibrationResult& side = rig.calibrations()[1];
    ctx.metrics["calibration_side_focal_error"] = side.focal_error;
    ctx.metrics["calibration_side_position_error_m"] = side.position_error_m;
  }
}

// frames.csv and arm.csv, streamed as the throws run
class StreamedLogs {
 public:
  explicit StreamedLogs(RunContext& ctx)
      : frames_(ctx.folder.Path("frames.csv"), FrameColumns()),
        arm_(ctx.folder.Path("arm.csv"), ArmColumns()) {}
  ThrowLog For(bool keep) {
    ThrowLog log;
    log.frame = [this](int i, const FrameRecord& f) {
      FrameRow(i, f, row_);
      frames_.Log(row_);
    };
    log.arm = [this](int i, const ArmRecord& a) {
      ArmRow(i, a, row_);
      arm_.Log(row_);
    };
    log.keep_max = keep ? kPlotRecords : 0;
    return log;
  }
  void Close() {
    frames_.Close();
    arm_.Close();
  }

 private:
  CsvLog frames_, arm_;
  std::vector<double> row_;
};

void LogThrow(RunContext& ctx, const ThrowResult& r) {
  const std::string name = "pingpong: throw " + std::to_string(r.spec.index);
  if (r.interrupted) {  // logged, not counted
    ctx.folder.Log(name + " interrupted at t = " + FormatDouble(r.t_end) +
                   " s");
    return;
  }
  ctx.folder.Log(name + " (" + ThrowClassName(r.kind) + ")" +
                 (r.hit ? " hit" : " missed") +
                 ", paddle-ball distance at the predicted time " +
                 FormatDouble(r.distance_at_predicted) + " m, detections " +
                 std::to_string(r.detections) + "/" +
                 std::to_string(r.frames_in_view));
}

// The throws end to end (each from t = 0; the video lays them out in one
// global time); stops at Ctrl-C or a divergence, with what ran logged.
std::vector<ThrowResult> RunThrows(RunContext& ctx, const PingpongSetup& setup,
                                   PingpongRig& rig, PingpongVideo* video) {
  std::vector<ThrowResult> results;
  StreamedLogs logs(ctx);
  Progress progress("pingpong", setup.throws * setup.throw_duration,
                    ctx.progress);
  for (const ThrowSpec& th : MakeThrows(setup, ctx.seed)) {
    if (Interrupted()) break;
    const double offset = th.index * setup.throw_duration;
    results.push_back(
        rig.RunThrow(th, ctx.seed, video, offset, logs.For(th.index == 0)));
    const ThrowResult& r = results.back();
    if (r.diverged) break;
    LogThrow(ctx, r);
    if (r.interrupted) break;
    progress.Update(offset + setup.throw_duration);
  }
  progress.Finish();
  logs.Close();
  return results;
}

// the figures count whole throws only (the CSVs keep what ran)
void Report(RunContext& ctx, const PingpongSetup& setup,
            const std::vector<ThrowResult>& results) {
  WriteThrowsCsv(ctx.folder.Path("throws.csv"), results);
  // a divergence stops the run once what ran is written
  if (!results.empty() && results.back().diverged) {
    std::rethrow_exception(results.back().diverged);
  }
  std::vector<ThrowResult> whole;
  for (const auto& r : results) {
    if (!r.interrupted) whole.push_back(r);
  }
  SummarizeThrows(whole, setup.design, ctx.metrics);
  std::vector<std::pair<std::string, arm::TrackingRmse>> rows;
  for (const auto& r : whole)
    rows.push_back({"throw " + std::to_string(r.spec.index), r.rmse});
  const std::string table = arm::FormatRmseTable(rows, 3);
  ctx.metrics["rmse_table"] = table;
  ctx.folder.Log("pingpong: joint tracking RMSE (deg)\n" + table);
  if (!whole.empty()) {
    SavePingpongPlots(whole.front(), ctx.folder.Path("plots/predictions.png"),
                      ctx.folder.Path("plots/joints.png"));
  }
}

void Run(RunContext& ctx) {
  const PingpongSetup setup = PingpongSetupFromParams(ctx.params, ctx.duration);
  std::unique_ptr<PingpongRig> rig =
      g_rig ? std::move(g_rig) : MakeRig(ctx.params, ctx.duration);
  PutCalibration(ctx, *rig);
  const VideoOptions vo = VideoOptionsFromParams(ctx.params);
  std::unique_ptr<PingpongVideo> video;
  if (ctx.video) {
    video = std::make_unique<PingpongVideo>(ctx.folder.Path("pingpong.mp4"),
                                            vo.width, vo.height, vo.fps,
                                            vo.overlay);
  }
  const auto wall0 = std::chrono::steady_clock::now();
  const std::vector<ThrowResult> results =
      RunThrows(ctx, setup, *rig, video.get());
  if (video) {
    video->Close();
    ctx.metrics["video_frames"] = video->frames();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0)
          .count();
  Report(ctx, setup, results);
  int whole = 0;
  for (const auto& r : results) whole += !r.interrupted;
  ctx.folder.Log("pingpong: " + std::to_string(whole) + " throws in " +
                 FormatReadable(wall, 3) + " s wall");
}

}  // namespace
}  // namespace pg

int main(int argc, char** argv) {
  const pg::ExperimentSpec spec{
      "pingpong",
      "Seed 004's closed loop in 3D: a thrown table-tennis ball (lateral "
      "spread, drag and lift drawn per throw) seen by two calibrated cameras "
      "at 165 fps, tracked, triangulated, fitted and predicted; a six-joint "
      "arm moves its paddle to a 3D interception point (seed IK, sigmoid "
      "references, the manufacturer's PD or computed torque). --duration is "
      "the simulated time per throw.",
      1.3,
      pg::Declare,
      /*declares_shared_blocks=*/true,
      pg::Validate};
  return pg::RunExperiment(argc, argv, spec, pg::Run);
}
