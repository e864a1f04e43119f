#include "experiments/hunt/hunt_world.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "controllers/crazyflie/thrust_map.h"

namespace pg::hunt_exp {
namespace {

Vec ToVec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

}  // namespace

Vec TargetPoint(const HuntSetup& s, double t) {
  const Vec hover(s.target_x, s.target_y, s.target_z);
  const double tau = std::max(0.0, t - s.hunt_start_s);
  const double r = s.target_radius;
  const double w = s.target_speed / r;  // [rad/s]
  switch (s.motion) {
    case TargetMotion::kCircle:
      return hover +
             Vec(r * (std::cos(w * tau) - 1.0), r * std::sin(w * tau), 0.0);
    case TargetMotion::kLine:
      return hover + Vec(r * std::sin(w * tau), 0.0, 0.0);
    default:
      return hover;
  }
}

Vec HunterStart(const HuntSetup& s, int i) {
  if (s.cluster_start) {
    // columns of 4 along y, 0.5 m apart, rows going away from the target
    const int cols = std::min(s.hunters, 4);
    const double y = 0.5 * ((i % cols) - 0.5 * (cols - 1));
    const double x = -s.start_radius - 0.5 * (i / cols);
    const double dz = 0.3 * ((i % 3) - 1);
    return Vec(s.target_x + x, s.target_y + y, s.target_z + dz);
  }
  const double angle = 2.0 * std::numbers::pi * i / s.hunters + 0.4;
  const double dz = 0.4 * ((i % 3) - 1);
  return Vec(s.target_x + s.start_radius * std::cos(angle),
             s.target_y + s.start_radius * std::sin(angle), s.target_z + dz);
}

HuntScript::HuntScript(const HuntSetup& setup,
                       std::vector<cf::CrazyflieFirmware*> drones)
    : setup_(setup), drones_(std::move(drones)), planner_(setup) {
  hunt::TrackerParams tp;
  tp.dt = period();
  // the seed's linear thrust map, centred on the hover PWM
  tp.min_thrust_pwm =
      2.0 * cf::HoverPwm(setup.plant.mass_kg) - tp.max_thrust_pwm;
  trackers_.assign(setup.hunters, hunt::HunterTracker(tp));
  position_kp_ = cf::DefaultGains().x.kp;
}

void HuntScript::Reset(const mjModel*, const mjData*) {
  phase_ = 0;
  planner_ = HuntPlanner(setup_);
  for (auto& tr : trackers_) tr.Reset();
}

void HuntScript::Compute(const mjModel*, mjData* d) {
  const double t = d->time;
  const int n = setup_.hunters;
  cf::CrazyflieFirmware& target = *drones_[n];
  if (phase_ == 0) {
    for (int i = 0; i < n; ++i) {
      drones_[i]->commander().takeoff(HunterStart(setup_, i).z(),
                                      setup_.takeoff_s);
    }
    target.commander().takeoff(setup_.target_z, setup_.takeoff_s);
    phase_ = 1;
  }
  if (phase_ < 1 || t < setup_.hunt_start_s - 1e-9) return;
  std::vector<Vec> q(n), p(n);
  for (int i = 0; i < n; ++i) {
    q[i] = ToVec(drones_[i]->estimate().position);
    p[i] = ToVec(drones_[i]->estimate().velocity);
  }
  const Vec tq = ToVec(target.estimate().position);
  const Vec tv = ToVec(target.estimate().velocity);
  if (phase_ == 1) {
    planner_.Start(t, q, tq);
    phase_ = 2;
  }
  const Vec tp = TargetPoint(setup_, t);
  target.commander().send_position_setpoint(tp.x(), tp.y(), tp.z(), 0.0);
  const std::vector<hunt::Reference>& refs = planner_.Update(t, q, p, tq, tv);
  for (int i = 0; i < n; ++i) {
    cf::Commander& c = drones_[i]->commander();
    if (setup_.path == ControlPath::kLqr) {
      const hunt::TrackerCommand cmd =
          trackers_[i].Update(drones_[i]->estimate(), {refs[i], 0.0});
      c.send_setpoint(cmd.roll_deg, cmd.pitch_deg, cmd.yawrate_dps,
                      cmd.thrust_pwm);
    } else {
      // the firmware's position loop is P only (vel_sp = kp e): leading the
      // set-point by v / kp feeds the reference velocity forward
      const Vec sp = refs[i].p + refs[i].v / position_kp_;
      c.send_position_setpoint(sp.x(), sp.y(), sp.z(), 0.0);
    }
  }
}

HuntWorld::HuntWorld(const HuntSetup& setup) : setup_(setup) {
  const int n = setup.hunters;
  std::vector<cf::DroneSpec> drones(n + 1);
  for (int i = 0; i <= n; ++i) {
    const Vec start = i < n ? HunterStart(setup, i) : TargetPoint(setup, 0.0);
    drones[i].pos = {start.x(), start.y(), cf::kRestHeight};
    // hunters blue to green, the target red (the seed's LED ring deck)
    const double f = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
    drones[i].led_rgba =
        i < n ? std::array<double, 4>{0.1, 0.3 + 0.6 * f, 1.0 - 0.6 * f, 1.0}
              : std::array<double, 4>{1.0, 0.05, 0.05, 1.0};
  }
  // render-only geoms for the video
  cf::SwarmSpec spec = cf::LeanFirmwareSwarm(
      "hunt", drones, setup.plant.mass_kg, setup.timestep, setup.visuals);
  spec.firmware.positioning = setup.positioning;
  spec.seed = setup.seed;
  spec.aero = setup.aero;
  cf::ApplyEngine(setup.engine, spec);
  swarm_ = std::make_unique<cf::Swarm>(spec);
  // host script first, then the firmware of every drone
  script_ = std::make_shared<HuntScript>(setup_, swarm_->firmwares());
  swarm_->sim().AddController(script_);
  swarm_->Start();
}

Vec HuntWorld::Position(int i) const { return ToVec(swarm_->Position(i)); }

Vec HuntWorld::Velocity(int i) const { return ToVec(swarm_->Velocity(i)); }

HuntRun::HuntRun(const HuntSetup& setup, bool progress)
    : world_(setup),
      metrics_(
          {setup.hunters, setup.tolerance, setup.hold_s, setup.hunt_start_s}),
      sample_every_(
          std::max(1, static_cast<int>(std::lround(0.01 / setup.timestep)))),
      loop_(world_.sim(), {setup.duration, "hunt", progress}) {
  loop_.Add(
      [this](Simulation&) { metrics_.StepContacts(world_.DroneContacts()); });
  loop_.Add([this](Simulation& sim) { metrics_.Sample(world_, sim.time()); },
            sample_every_);
}

hunt::HuntSummary RunHunt(const HuntSetup& setup) {
  HuntRun run(setup);
  run.Run();
  return run.Summary();
}

}  // namespace pg::hunt_exp
