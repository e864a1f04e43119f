#include "experiments/pingpong/rally.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cameras/image_effects.h"
#include "controllers/arm/computed_torque.h"
#include "controllers/arm/lpv_controller.h"
#include "controllers/arm/lpv_eval.h"
#include "controllers/arm/pd_controller.h"
#include "controllers/ball/ball_aerodynamics.h"
#include "src/render/frames.h"
#include "src/run/run_loop.h"
#include "src/sim/error.h"
#include "src/sim/model.h"
#include "src/sim/random.h"
#include "src/sim/simulation.h"

namespace pg {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTableHalfX = 1.37, kTableHalfY = 0.7625;

double Dist(const Vec3d& a, const Vec3d& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

bool InImage(const PinholeCamera& c, const cv::Point2d& p) {
  return std::isfinite(p.x) && p.x >= 0 && p.y >= 0 && p.x <= c.width - 1 &&
         p.y <= c.height - 1;
}

bool Touching(const mjData* d, int g1, int g2) {
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (((c.geom1 == g1 && c.geom2 == g2) ||
         (c.geom1 == g2 && c.geom2 == g1)) &&
        c.dist < 0) {
      return true;
    }
  }
  return false;
}

std::shared_ptr<arm::JointController> MakeController(
    const std::string& design, std::shared_ptr<const arm::JointReference> r) {
  if (design == "ct") return std::make_shared<arm::ComputedTorque>(r);
  if (design == "lpv") {
    // one synthesis per process, on the MJCF arm (not a perturbed one)
    static const auto lpv =
        arm::DesignForModel(LoadModelFile(MjcfPath("pingpong_arm.xml")).get());
    return std::make_shared<arm::LpvController>(r, lpv);
  }
  return std::make_shared<arm::ManufacturerPd>(r);
}

arm::PlannerOptions PlannerFor(const PingpongSetup& s) {
  arm::PlannerOptions po;
  po.paddle_theta = s.paddle_theta_deg * kDeg;
  po.arrive_early = s.arrive_early;
  po.exact_ends = s.exact_ends;
  return po;
}

std::vector<cv::Point2d> Project(const PinholeCamera& c,
                                 const std::vector<BallState>& path) {
  std::vector<cv::Point2d> px;
  for (const auto& s : path)
    px.push_back(c.Project({s.pos[0], s.pos[1], s.pos[2]}));
  return px;
}

}  // namespace

PingpongRig::PingpongRig(const PingpongSetup& setup, GlBackend backend,
                         int render_w, int render_h, bool shadows)
    : setup_(setup),
      model_([&] {
        const ModelPtr file = LoadModelFile(MjcfPath("pingpong_arm.xml"));
        auto m =
            CopyModel(arm::PerturbedArm(file.get(), setup.forearm_mass_factor,
                                        setup.friction_factor)
                          .get());
        m->opt.timestep = setup.sim.timestep_s;
        return ModelPtr(m);
      }()),
      kin_(model_) {
  RenderOptions ro;
  ro.max_width = std::max(setup.cam_width, render_w);
  ro.max_height = std::max(setup.cam_height, render_h);
  ro.shadows = shadows;
  renderer_ = std::make_unique<Renderer>(model_.get(), ro, backend);
  const mjModel* m = model_.get();
  ball_ = FindFreeJoint(m, "ball");
  ball_geom_ = RequireId(m, mjOBJ_GEOM, "ball", "pingpong");
  blade_geom_ = RequireId(m, mjOBJ_GEOM, "blade", "pingpong");
  key_ready_ = RequireId(m, mjOBJ_KEY, "ready", "pingpong");
  const int table = RequireId(m, mjOBJ_GEOM, "table_top", "pingpong");
  DataPtr d(mj_makeData(m));
  mj_resetDataKeyframe(m, d.get(), key_ready_);
  mj_forward(m, d.get());
  table_top_ = d->geom_xpos[3 * table + 2] + m->geom_size[3 * table + 2];
  cam_names_ = {"cam_main"};
  if (setup.mapping == "stereo") cam_names_.push_back("cam_top");
  for (const std::string& name : cam_names_) {
    CalibrationResult c;
    c.camera = c.ground_truth = PinholeFromMujoco(
        m, d.get(), name.c_str(), setup.cam_width, setup.cam_height);
    if (setup.calibrate) {
      // as the seed does: chessboard views first, then the camera in use is
      // the calibrated one (intrinsics and pose), not the MJCF truth
      CalibrationOptions co;
      co.width = setup.cam_width;
      co.height = setup.cam_height;
      co.backend = backend;
      c = CalibrateCamera(PlacementFromModel(m, d.get(), name), Chessboard{},
                          co);
    }
    cams_.push_back(c.camera);
    calibrations_.push_back(c);
  }
}

PipelineOptions PingpongRig::VisionOptions(const ThrowSpec& spec) const {
  PipelineOptions o;
  o.mapping = setup_.mapping == "ray_plane"
                  ? PipelineOptions::Mapping::kRayPlane
                  : PipelineOptions::Mapping::kPlaneScale;
  if (setup_.mapping == "stereo") o.mapping = PipelineOptions::Mapping::kStereo;
  o.plane_y = spec.start.pos[1];
  // the estimator's own model: its constants, C_D from its start value,
  // spin from zero; C_D and the spin components it can see are fitted
  o.fit.model = EstimatorModel(setup_);
  o.fit.spin_prior_sigma = setup_.belief.spin_prior;
  if (o.mapping == PipelineOptions::Mapping::kStereo) {
    o.fit.fit_spin = {true, true, true};
  } else {
    o.fit.fit_spin = {false, true, false};  // only spin y bends a plane path
  }
  return o;
}

// The table before the arm's plane, the plane never reached, no point of
// the flight near the arm's plane within the paddle's reach (the planner's
// tolerance), or none reachable in time: the fastest move from the ready
// pose, started at t1, arrives after the ball everywhere.
ThrowClass PingpongRig::Classify(const ThrowSpec& spec, double* reach_error) {
  if (reach_error) *reach_error = NAN;
  const BallFlightModel truth = TrueFlightModel(setup_, spec);
  const double radius = model_->geom_size[3 * ball_geom_];
  arm::HitPlanner planner(kin_, PlannerFor(setup_));
  if (BouncesBefore(truth, spec.start, planner.plane_x(), table_top_, radius)) {
    return ThrowClass::kBounced;
  }
  const auto c = FlightCrossingX(truth, spec.start, planner.plane_x());
  if (!c) return ThrowClass::kNoCrossing;
  BallPrediction cross;
  cross.ok = true;
  cross.t = c->t;
  cross.pos = c->pos;
  cross.vel = c->vel;
  const std::vector<BallState> path = IntegrateBallFlight(
      truth, spec.start, c->t + planner.options().path_step * 20, 0.005);
  DataPtr d(mj_makeData(model_.get()));
  mj_resetDataKeyframe(model_.get(), d.get(), key_ready_);
  const arm::ArmVector q_ready = kin_.arm().Position(d.get());
  // with all the time in the world: can the paddle be anywhere on it?
  const arm::HitPlan any = planner.Intercept(-1e9, cross, path, q_ready);
  if (reach_error) *reach_error = any.ik.position_error;
  if (!any.in_time) return ThrowClass::kUnreachable;
  const arm::HitPlan at_t1 =
      planner.Intercept(setup_.predict_t1, cross, path, q_ready);
  return at_t1.in_time ? ThrowClass::kReachable : ThrowClass::kLate;
}

// One throw on the run loop: the physics bookkeeping after every step, the
// tracking error at 1 ms, the arm log, a camera frame when one is due, the
// video; in that order after each step.
class ThrowRunner {
 public:
  ThrowRunner(PingpongRig& rig, const ThrowSpec& spec, std::uint64_t seed,
              PingpongVideo* video, double t_offset, const ThrowLog& log);
  ThrowResult Run();

 private:
  void Launch();
  void Physics(const Simulation& sim);
  void TrackingError(const Simulation& sim);
  void LogArm(const Simulation& sim);
  void Camera(Simulation& sim);
  FrameRecord Detect(const Simulation& sim, const VisionDetection& det,
                     bool before_arm);
  void Predict(bool plan_due, FrameRecord& f);
  void Plan(double t, size_t next);
  void Video(Simulation& sim);

  PingpongRig& rig_;
  const PingpongSetup& s_;
  const mjModel* m_;
  ThrowSpec spec_;
  PingpongVideo* video_;
  double t_offset_;
  ThrowLog log_;
  ThrowResult r_;
  BallFlightModel truth_model_;
  arm::HitPlanner planner_;
  Simulation sim_;
  const arm::ArmModel& arm_;
  std::shared_ptr<arm::JointController> controller_;
  VisionPipeline vision_;
  SeedEstimatorOptions seed_opts_;  // the seed's K_m from the belief's C_D
  RandomStreams streams_;
  Rng& noise_;
  FrameClock camera_clock_;
  PredictionTarget target_;
  double r_ball_;
  cv::Mat overlay_view_;
  std::vector<cv::Point2d> path_px_, hit_px_;
  bool contact_was_ = false, out_done_ = false, dist_done_ = false;
  double min_dist_ = INFINITY;
  Vec3d ball_{}, paddle_{};  // after the current step
};

ThrowRunner::ThrowRunner(PingpongRig& rig, const ThrowSpec& spec,
                         std::uint64_t seed, PingpongVideo* video,
                         double t_offset, const ThrowLog& log)
    : rig_(rig),
      s_(rig.setup_),
      m_(rig.model_.get()),
      spec_(spec),
      video_(video),
      t_offset_(t_offset),
      log_(log),
      truth_model_(TrueFlightModel(s_, spec)),
      planner_(rig.kin_, PlannerFor(s_)),
      sim_(rig.model_),
      arm_(rig.kin_.arm()),
      vision_(rig.cams_, rig.VisionOptions(spec)),
      streams_(seed),
      noise_(streams_.Get("camera_noise_" + std::to_string(spec.index))),
      camera_clock_(s_.cam_fps),
      target_(planner_.Target()),
      r_ball_(m_->geom_size[3 * rig.ball_geom_]) {
  r_.spec = spec;
  // the truth the predictions are judged against: the free flight
  if (auto c = FlightCrossingX(truth_model_, spec.start, planner_.plane_x())) {
    r_.crosses = true;
    r_.truth_cross = *c;
    r_.truth_path = IntegrateBallFlight(truth_model_, spec.start, c->t, 0.005);
  }
  const BallFlightModel belief = EstimatorModel(s_);
  seed_opts_.drag_constant = DragConstant(belief.aero, belief.mass);
}

// arm at the ready pose holding it, ball launched
void ThrowRunner::Launch() {
  mjData* d = sim_.data();
  mj_resetDataKeyframe(m_, d, rig_.key_ready_);
  const arm::ArmVector q_ready = arm_.Position(d);
  r_.kind = rig_.Classify(spec_, &r_.reach_error);
  controller_ = MakeController(
      s_.design, std::make_shared<arm::ConstantReference>(q_ready));
  sim_.AddController(controller_);
  sim_.AddForceModel(std::make_shared<BallAerodynamics>("ball", spec_.aero));
  sim_.Start();
  sim_.Reset(rig_.key_ready_);
  SetFreeState(m_, d, rig_.ball_, spec_.start.pos, {1, 0, 0, 0},
               spec_.start.vel, spec_.spin);
  mj_forward(m_, d);
}

ThrowResult ThrowRunner::Run() {
  Launch();
  double t_stop = s_.throw_duration;
  if (s_.stop_after_crossing > 0 && r_.crosses) {
    t_stop = std::min(t_stop, r_.truth_cross.t + s_.stop_after_crossing);
  }
  RunLoop loop(sim_, {t_stop, "pingpong throw", false});
  loop.Add([this](Simulation& sim) { Physics(sim); });
  loop.Add([this](Simulation& sim) { TrackingError(sim); }, 2);
  loop.Add([this](Simulation& sim) { LogArm(sim); }, s_.log.decimation);
  loop.Add([this](Simulation& sim) { Camera(sim); });
  if (video_) loop.Add([this](Simulation& sim) { Video(sim); });
  try {
    r_.interrupted = loop.Run().interrupted;
  } catch (const DivergenceError&) {  // keep what ran; the caller rethrows
    r_.diverged = std::current_exception();
  }
  r_.t_end = sim_.step_time();
  r_.min_distance = min_dist_;
  r_.saturated_ticks = controller_->saturated_ticks();
  return std::move(r_);
}

// contact, the ball leaving the paddle, where it lands; the paddle against
// the free-flight ball at the planned crossing time
void ThrowRunner::Physics(const Simulation& sim) {
  const mjData* d = sim.data();
  const double t = sim.time(), dt = sim.timestep();
  for (int i = 0; i < 3; ++i) {
    ball_[i] = d->qpos[rig_.ball_.qpos + i];
    paddle_[i] = d->site_xpos[3 * arm_.paddle_site + i];
  }
  const bool contact = Touching(d, rig_.ball_geom_, rig_.blade_geom_);
  if (contact && !r_.hit) {
    r_.hit = true;
    r_.hit_time = sim.step_time();
    r_.contact_offset = Dist(ball_, paddle_);
  }
  if (!r_.hit) min_dist_ = std::min(min_dist_, Dist(ball_, paddle_));
  if (r_.hit && contact_was_ && !contact && !out_done_) {
    out_done_ = true;
    for (int i = 0; i < 3; ++i) r_.out_vel[i] = d->qvel[rig_.ball_.qvel + i];
  }
  if (out_done_ && !r_.lands_on_table && std::isnan(r_.landing[0]) &&
      ball_[2] <= rig_.table_top_ + r_ball_ + 1e-3 &&
      d->qvel[rig_.ball_.qvel + 2] < 0) {
    r_.landing = ball_;
    r_.lands_on_table =
        std::abs(ball_[0]) <= kTableHalfX && std::abs(ball_[1]) <= kTableHalfY;
  }
  contact_was_ = contact;
  if (!dist_done_ && !r_.planning.empty() &&
      t >= r_.planning.back().plan.prediction.t - 0.5 * dt) {
    dist_done_ = true;
    const BallState b = FlightAt(truth_model_, spec_.start, t);
    r_.distance_at_predicted = Dist(paddle_, b.pos);
  }
}

// tracking error over the planned motion (added at 1 ms)
void ThrowRunner::TrackingError(const Simulation& sim) {
  const double t = sim.time();
  auto ref = planner_.reference();
  if (ref && t >= ref->t_start() && t <= ref->t_end()) {
    r_.rmse.Add(ref->Sample(t).q, arm_.Position(sim.data()));
  }
}

void ThrowRunner::LogArm(const Simulation& sim) {
  ArmRecord a;
  a.t = sim.step_time();
  a.q_ref = controller_->reference().Sample(sim.time()).q;
  a.q = arm_.Position(sim.data());
  a.paddle = paddle_;
  a.ball = ball_;
  if (log_.arm) log_.arm(spec_.index, a);
  if (r_.arm.size() < log_.keep_max) r_.arm.push_back(a);
}

// a camera frame: render, track, map, predict, plan
void ThrowRunner::Camera(Simulation& sim) {
  const double t = sim.time(), dt = sim.timestep();
  if (!camera_clock_.Due(t)) return;
  std::vector<cv::Mat> views;
  for (const std::string& name : rig_.cam_names_) {
    views.push_back(rig_.renderer_->Render(
        m_, sim.data(), CameraView::Fixed(name), s_.cam_width, s_.cam_height));
    if (s_.noise_sigma > 0)
      AddSensorNoise(views.back(), s_.noise_sigma, noise_);
  }
  const VisionDetection& det = vision_.AddFrames(t, views);
  const bool before_arm = !r_.hit && (!r_.crosses || t <= r_.truth_cross.t);
  FrameRecord f = Detect(sim, det, before_arm);
  const int k = static_cast<int>(camera_clock_.frames()) - 1;
  const size_t next = r_.planning.size();
  const double plan_times[2] = {s_.predict_t1, s_.predict_t2};
  const bool plan_due = next < 2 && t >= plan_times[next] - 0.5 * dt;
  if (plan_due || (before_arm && k % s_.predict_every == 0)) {
    Predict(plan_due, f);
  }
  if (plan_due && r_.planning.size() > next) Plan(t, next);
  if (video_) {
    CameraOverlay o;
    o.track = &det.tracks[0];
    o.path = path_px_;
    o.hit_points = hit_px_;
    overlay_view_ = DrawCameraOverlay(views[0], o);
  }
  if (log_.frame) log_.frame(spec_.index, f);
  if (r_.frames.size() < log_.keep_max) r_.frames.push_back(f);
}

FrameRecord ThrowRunner::Detect(const Simulation& sim,
                                const VisionDetection& det, bool before_arm) {
  const PinholeCamera& cam = rig_.cams_[0];
  FrameRecord f;
  f.t = sim.step_time();
  f.truth = ball_;
  f.in_view =
      before_arm && InImage(cam, cam.Project({ball_[0], ball_[1], ball_[2]}));
  f.found = det.found;
  if (det.found) {
    f.px = det.tracks[0].blob.centroid;
    f.world = {det.world[0], det.world[1], det.world[2]};
  }
  f.window = det.tracks[0].searched;
  f.windowed = det.tracks[0].windowed;
  if (f.in_view) {
    ++r_.frames_in_view;
    if (det.found) ++r_.detections;
  }
  return f;
}

// the continuous prediction; at a planning time also the fitted paths
void ThrowRunner::Predict(bool plan_due, FrameRecord& f) {
  f.prediction = vision_.Predict(target_);
  if (!f.prediction.ok || !(video_ || plan_due)) return;
  const FlightFitResult& fit = vision_.last_fit();
  const BallFlightModel fm = fit.Model(vision_.options().fit);
  const double to_cross = std::max(0.0, f.prediction.t - fit.t_ref);
  std::vector<BallState> path =
      IntegrateBallFlight(fm, fit.State(), to_cross, 0.01);
  path_px_ = Project(rig_.cams_[0], path);
  if (!plan_due) return;
  PlanningPoint p;
  p.fit = f.prediction;
  // the planner may meet the ball off the plane: a bit beyond it
  p.plan_path = IntegrateBallFlight(fm, fit.State(), to_cross + 0.15, 0.005);
  p.fit_path = std::move(path);
  p.fit_drag = fit.drag_coefficient;
  p.fit_spin = fit.spin;
  r_.planning.push_back(p);
}

void ThrowRunner::Plan(double t, size_t next) {
  PlanningPoint& p = r_.planning.back();
  p.seed = vision_.PredictSeed(target_, seed_opts_);
  const bool seed = s_.predictor == "seed";
  p.plan = planner_.Plan(t, seed ? p.seed : p.fit, arm_.Position(sim_.data()),
                         seed ? std::vector<BallState>{} : p.plan_path);
  if (!p.plan.ok) {
    r_.planning.pop_back();  // try again at the next frame
    return;
  }
  if (next == 0) controller_->set_reference(planner_.reference());
  const auto& at = p.plan.prediction.pos;
  hit_px_.push_back(rig_.cams_[0].Project({at[0], at[1], at[2]}));
}

void ThrowRunner::Video(Simulation& sim) {
  char line[160];
  std::snprintf(line, sizeof(line), "throw %d  %s  detections %d/%d  %s",
                spec_.index,
                s_.design == "ct"    ? "computed torque"
                : s_.design == "lpv" ? "LPV"
                                     : "PD",
                r_.detections, r_.frames_in_view,
                r_.hit ? "HIT" : (r_.planning.empty() ? "tracking" : "moving"));
  video_->Observe(t_offset_ + sim.time(), *rig_.renderer_, m_, sim.data(),
                  overlay_view_, {line});
}

ThrowResult PingpongRig::RunThrow(const ThrowSpec& spec, std::uint64_t seed,
                                  PingpongVideo* video, double t_offset,
                                  const ThrowLog& log) {
  return ThrowRunner(*this, spec, seed, video, t_offset, log).Run();
}

}  // namespace pg
