// Flights written as Bitcraze's published cflib examples (crazyflie-lib-
// python 0.1.32) use the API: their calls, in their order, with their
// arguments, each time.sleep(s) of the script being s simulated seconds.
// The lean plant with the firmware, 1 ms step, 1 mm Lighthouse noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "controllers/crazyflie/cflib.h"
#include "controllers/crazyflie/swarm_builder.h"

namespace pg::cf {
namespace {

constexpr double kDt = 0.001;

struct Flight {
  std::unique_ptr<Swarm> swarm;
  std::unique_ptr<cflib::Crazyflie> cf;
  double max_tilt_deg = 0;

  explicit Flight(std::uint64_t seed = 1) {
    SwarmSpec spec =
        LeanFirmwareSwarm("cflib_flight", {DroneSpec{}}, kMass, kDt, false);
    spec.seed = seed;
    swarm = std::make_unique<Swarm>(spec);
    cf = std::make_unique<cflib::Crazyflie>(swarm->firmware(0).commander());
    swarm->Start();
  }
  // the script's time.sleep(s)
  void sleep(double s) {
    const long n = std::lround(s / kDt);
    for (long k = 0; k < n; ++k) {
      swarm->sim().Step();
      const auto rp = swarm->RollPitch(0);
      max_tilt_deg = std::max({max_tilt_deg, std::abs(rp[0]), std::abs(rp[1])});
    }
  }
  std::array<double, 3> pos() const { return swarm->Position(0); }
  double t() const { return swarm->sim().time(); }
  const std::array<double, 4>& pwm() const {
    return swarm->firmware(0).motor_pwm();
  }
};

double Dist(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

// The firmware's position loop on a point mass whose velocity follows the
// loop's output at once (position_controller_pid.c at 100 Hz: P on x, y,
// PI on z, kp 2 /s, ki 0.5 /s^2 on z, output limited to 1.1 m/s; pid.c
// integrates before the output and has no anti-windup below its 5000
// limit). What the drone does beyond it is the velocity loop, the
// attitude loops and the motor lag: the reference for the flown paths.
struct PositionLoopModel {
  std::array<double, 3> p{}, v{}, integ{};
  void Reset(const std::array<double, 3>& at,
             const std::array<double, 3>& vel) {
    p = at;
    v = vel;
    integ = {};
  }
  // one 10 ms position-loop period toward the set-point `sp`
  void Step(const std::array<double, 3>& sp) {
    constexpr double kPeriod = 0.01, kp = 2.0, kiz = 0.5, kLimit = 1.1;
    std::array<double, 3> vc{};
    for (int a = 0; a < 3; ++a) {
      const double e = sp[a] - p[a];
      integ[a] += e * kPeriod;
      vc[a] =
          std::clamp(kp * e + (a == 2 ? kiz * integ[a] : 0.0), -kLimit, kLimit);
    }
    // the velocity loop, proportional part only, in 1 ms steps:
    // horizontally kp 25 deg per m/s of tilt, limited to 20 deg, gives
    // g tan(tilt); vertically 25 x 1000 PWM per m/s times the thrust
    // map's slope at hover (4 x 2.58e-6 N/PWM) over the 27 g mass
    constexpr double kG = 9.81, kDeg = 3.14159265358979 / 180.0;
    constexpr double kZGain = 25.0 * 1000.0 * 4 * 2.58e-6 / 0.027;
    for (int k = 0; k < 10; ++k) {
      for (int a = 0; a < 3; ++a) {
        const double dv = vc[a] - v[a];
        const double acc =
            a < 2 ? kG * std::tan(std::clamp(25.0 * dv, -20.0, 20.0) * kDeg)
                  : kZGain * dv;
        v[a] += acc * 0.001;
        p[a] += v[a] * 0.001;
      }
    }
  }
};

// examples/autonomy/autonomous_sequence.py: a velocity take-off, then each
// waypoint streamed at 10 Hz for 5 s, then stop and notify-setpoint-stop.
TEST(CflibFlight, AutonomousSequenceReachesEveryWaypoint) {
  const std::array<std::array<double, 4>, 9> sequence = {{
      {0.0, 0.0, 0.4, 0},
      {0.0, 0.0, 1.2, 0},
      {0.5, -0.5, 1.2, 0},
      {0.5, 0.5, 1.2, 0},
      {-0.5, 0.5, 1.2, 0},
      {-0.5, -0.5, 1.2, 0},
      {0.0, 0.0, 1.2, 0},
      {0.0, 0.0, 0.4, 0},
      {0.0, 0.0, 0.0, 0},
  }};
  for (std::uint64_t seed : {1u, 2u}) {
    Flight f(seed);
    auto& cf = *f.cf;
    f.sleep(1.0);  // cf.supervisor.send_arming_request(True); sleep(1.0)
    // take_off(cf, sequence[0])
    const double take_off_time = 1.0, sleep_time = 0.1;
    const int steps = static_cast<int>(take_off_time / sleep_time);
    const double vz = sequence[0][2] / take_off_time;
    for (int i = 0; i < steps; ++i) {
      cf.commander.send_velocity_world_setpoint(0, 0, vz, 0);
      f.sleep(sleep_time);
    }
    // climbed vz x 1 s less the 0.1 s start of the velocity loop
    EXPECT_NEAR(f.pos()[2], 0.015 + 0.4, 0.06);
    f.sleep(1.0);
    // the watchdog levelled the set-point after 0.5 s without a packet
    EXPECT_EQ(f.swarm->firmware(0).setpoint().x, Mode::kDisable);
    // the switch to position mode resets the position PIDs (firmware
    // controllerPidReinitialize): the model starts where the drone is
    PositionLoopModel model;
    model.Reset(f.pos(), f.swarm->Velocity(0));
    double path_worst = 0;
    for (const auto& position : sequence) {
      double worst = 0;
      for (int i = 0; i < 50; ++i) {
        cf.commander.send_position_setpoint(position[0], position[1],
                                            position[2], position[3]);
        for (int k = 0; k < 10; ++k) {
          f.sleep(0.01);
          if (position[2] > 0) {
            model.Step({position[0], position[1], position[2]});
            path_worst = std::max(path_worst, Dist(f.pos(), model.p));
          }
        }
        // the last second of each 5 s hold
        if (i >= 40 && position[2] > 0)
          worst = std::max(worst, Dist(f.pos(), model.p));
      }
      // the last second of a hold: where the firmware's loops put it (the
      // model keeps the z integrator wound up by a climb: 4 cm above 1.2 m
      // after 5 s), to the 1 mm positioning noise and the integrators the
      // model leaves out (measured 3-6 mm)
      if (position[2] > 0) {
        EXPECT_LT(worst, 0.01) << "seed " << seed;
      }
    }
    // on the moves the drone overshoots what the model does (the attitude
    // loop's lag, t90 0.3 s, and the velocity integrators: 5.5 cm on a
    // 0.5 m step, docs/CRAZYFLIE.md); measured 0.109 m on both seeds
    EXPECT_LT(path_worst, 0.15) << "seed " << seed;
    // the last waypoint is the floor: resting, body origin at rest height
    EXPECT_NEAR(f.pos()[2], kRestHeight, 0.003);
    cf.commander.send_stop_setpoint();
    cf.commander.send_notify_setpoint_stop();
    f.sleep(0.1);
    EXPECT_EQ(f.pwm()[0], 0.0);
    EXPECT_EQ(f.swarm->firmware(0).commander().firmware_commander().priority(),
              kPriorityHighLevel);
    EXPECT_LT(f.max_tilt_deg, 20.0);  // the cascade's 20 deg limit
  }
}

// examples/step-by-step/sbs_swarm.py, one drone: take_off, the relative
// square of run_square_sequence, land, stop.
TEST(CflibFlight, HighLevelSquareFollowsThePlannedPath) {
  Flight f;
  auto& commander = f.cf->high_level_commander;
  const auto& fw = f.swarm->firmware(0);
  PositionLoopModel model;
  double worst = 0;
  // time.sleep(s), with the loop model fed the planner's set-point
  auto sleep = [&](double s) {
    for (long k = std::lround(s / 0.01); k > 0; --k) {
      f.sleep(0.01);
      model.Step(fw.setpoint().position);
      worst = std::max(worst, Dist(f.pos(), model.p));
    }
  };
  f.sleep(1.0);  // arm(scf): send_arming_request(True); sleep(1.0)
  // take_off(scf); the switch to the planner's set-points resets the
  // position PIDs: the model starts at the resting drone
  commander.takeoff(1.0, 2.0);
  model.Reset(f.pos(), {0, 0, 0});
  sleep(3);
  // the take-off's end: straight above where the estimate had the drone
  const std::array<double, 3> start = fw.setpoint().position;
  EXPECT_LT(std::hypot(start[0], start[1]), 0.005);
  EXPECT_FLOAT_EQ(start[2], 1.0);
  // run_square_sequence(scf)
  const double box_size = 1.0;
  const double flight_time = 3.0;
  const std::array<std::array<double, 2>, 4> legs = {
      {{box_size, 0}, {0, box_size}, {-box_size, 0}, {0, -box_size}}};
  std::array<double, 3> corner = start;
  for (const auto& leg : legs) {
    commander.go_to(leg[0], leg[1], 0, 0, flight_time, true);
    sleep(flight_time / 2);
    // relative to the planner's target, half way: SmoothStep7(1/2) = 1/2
    EXPECT_NEAR(fw.setpoint().position[0], corner[0] + 0.5 * leg[0], 0.01);
    EXPECT_NEAR(fw.setpoint().position[1], corner[1] + 0.5 * leg[1], 0.01);
    sleep(flight_time / 2);
    corner[0] += leg[0];
    corner[1] += leg[1];
    EXPECT_LT(Dist(fw.setpoint().position, corner), 1e-6);
  }
  // the p-only loop lags a 3 s smooth step by up to v_peak / kp = 0.31 m,
  // which the model reproduces; what it leaves out (attitude-loop lag,
  // velocity integrators) is measured at 2.7 cm over the whole flight
  EXPECT_LT(worst, 0.05);
  // land(scf): land(0.0, 2.0), sleep(2), stop()
  commander.land(0.0, 2.0);
  sleep(2);
  commander.stop();
  f.sleep(0.5);
  EXPECT_NEAR(f.pos()[2], kRestHeight, 0.005);
  EXPECT_LT(std::hypot(f.pos()[0], f.pos()[1]), 0.03);  // square closed
  EXPECT_EQ(f.pwm()[0], 0.0);  // a finished landing is the idle planner
  EXPECT_TRUE(fw.commander().firmware_commander().planner_idle());
}

// examples/autonomy/autonomous_sequence_high_level.py with a trajectory of
// our own (a 0.5 m circle in 8 s, four Poly4D pieces: the degree-7 Taylor
// polynomials of cos and sin at each piece's start) instead of figure8:
// upload_trajectory, then run_sequence without relative yaw.
TEST(CflibFlight, UploadedTrajectoryIsFlownRelativeToTheTakeoffPoint) {
  Flight f;
  auto& cf = *f.cf;
  const auto& fw = f.swarm->firmware(0);
  // upload_trajectory(cf, trajectory_id, trajectory)
  const int trajectory_id = 1;
  const double r = 0.5, w = 2.0 * 3.14159265358979323846 / 8.0;
  cf.trajectory_memory.trajectory.clear();
  double total_duration = 0;
  for (int k = 0; k < 8; ++k) {
    cflib::Poly4D p;
    p.duration = 1.0;
    double fact = 1.0, wn = 1.0;
    for (int n = 0; n < 8; ++n) {
      if (n > 0) fact *= n;
      const double phase = w * k + n * 3.14159265358979323846 / 2;
      p.x.values[n] = r * wn * std::cos(phase) / fact;
      p.y.values[n] = r * wn * std::sin(phase) / fact;
      wn *= w;
    }
    cf.trajectory_memory.trajectory.push_back(p);
    total_duration += p.duration;
  }
  ASSERT_TRUE(cf.trajectory_memory.write_data_sync());
  cf.high_level_commander.define_trajectory(
      trajectory_id, 0,
      static_cast<int>(cf.trajectory_memory.trajectory.size()));
  // run_sequence(cf, trajectory_id, duration, relative_yaw=False)
  PositionLoopModel model;
  double worst = 0, radius_min = 1e9, radius_max = 0;
  auto sleep = [&](double s, bool on_circle) {
    for (long k = std::lround(s / 0.01); k > 0; --k) {
      f.sleep(0.01);
      model.Step(fw.setpoint().position);
      worst = std::max(worst, Dist(f.pos(), model.p));
      if (on_circle) {
        const double d = std::hypot(f.pos()[0] + r, f.pos()[1]);
        radius_min = std::min(radius_min, d);
        radius_max = std::max(radius_max, d);
      }
    }
  };
  f.sleep(1.0);  // arming
  cf.high_level_commander.takeoff(1.0, 2.0,
                                  cflib::HighLevelCommander::ALL_GROUPS, 0.0);
  model.Reset(f.pos(), {0, 0, 0});
  sleep(3.0, false);
  cf.high_level_commander.start_trajectory(trajectory_id, 1.0, true, false);
  sleep(1.0, false);  // the first second: the loop's lag builds up
  sleep(total_duration - 1.0, true);
  // the path within 5 cm of the loop model (measured 2.0 cm); the radius
  // flown about the shifted centre between what a P loop alone would fly,
  // r / sqrt(1 + (w / kp)^2) = 0.465 m, and r plus the 2 cm the model
  // misses (measured 0.494-0.504 m: the velocity integrators make up most
  // of the P loop's lag)
  EXPECT_LT(worst, 0.05);
  EXPECT_GT(radius_min, 0.46);
  EXPECT_LT(radius_max, 0.52);
  cf.high_level_commander.land(0.0, 2.0);
  sleep(2.0, false);
  cf.high_level_commander.stop();
  f.sleep(0.5);
  EXPECT_EQ(f.pwm()[0], 0.0);
  EXPECT_NEAR(f.pos()[2], kRestHeight, 0.005);
}

// Positive pitch in send_setpoint accelerates +x and positive yaw rate
// turns clockwise, as on the real Crazyflie; the firmware-sign API
// (cf::Commander) does the opposite.
TEST(CflibFlight, PositivePitchAcceleratesForwardAsOnTheRealDrone) {
  for (bool cflib_api : {true, false}) {
    Flight f;
    auto& commander = f.cf->commander;
    f.sleep(0.5);
    f.cf->high_level_commander.takeoff(0.8, 2.0);
    f.sleep(3.0);
    const std::array<double, 3> p0 = f.pos();
    commander.send_setpoint(0, 0, 0, 0);  // unlock the thrust
    // hover thrust (36344 PWM) over cos 5 deg
    for (int i = 0; i < 60; ++i) {
      if (cflib_api) {
        commander.send_setpoint(0, 5.0, 30.0, 36483);
      } else {
        f.swarm->firmware(0).commander().send_setpoint(0, 5.0, 30.0, 36483);
      }
      f.sleep(0.01);
    }
    const double dx = f.pos()[0] - p0[0];
    const double yaw = f.swarm->firmware(0).estimate().yaw_deg;
    // 0.6 s at g tan 5 deg = 0.86 m/s^2 gives 15 cm, 8.7 cm after the
    // attitude loop's rise (t90 0.3 s): 4 cm either way is the sign
    if (cflib_api) {
      EXPECT_GT(dx, 0.04);
      EXPECT_LT(yaw, -9.0);  // clockwise: 30 deg/s for 0.6 s = -18 deg
    } else {
      EXPECT_LT(dx, -0.04);
      EXPECT_GT(yaw, 9.0);
    }
  }
}

}  // namespace
}  // namespace pg::cf
