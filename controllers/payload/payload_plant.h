// The plant side of the cooperative payload: rotor forces from the rotor
// speeds (eq. (2) per rotor, with rotor lag, speed limits, gyroscopic and
// spin-up torques), the wind of eq. (34) with an optional Dryden-style
// turbulence, and the true 12-state of the frame that sensors measure.
#ifndef PG_CONTROLLERS_PAYLOAD_PAYLOAD_PLANT_H_
#define PG_CONTROLLERS_PAYLOAD_PAYLOAD_PLANT_H_

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "controllers/payload/coupled_model.h"
#include "controllers/payload/payload_params.h"
#include "src/io/param_binding.h"
#include "src/sim/controller.h"
#include "src/sim/free_body.h"
#include "src/sim/random.h"

namespace pg::payload {

// Thrust loss of one quadrotor from a time on: its rotors' thrust and yaw
// torque factors are multiplied by `factor`.
struct RotorFault {
  int quad = -1;  // < 0: none
  double time_s = 0;
  double factor = 1.0;
};

// Every rotor of N quadrotors: thrust b W^2 along its quadrotor's z at the
// rotor site, yaw torque -/+ d W^2 (rotors 1, 3 spin about +z), the
// gyroscopic torque -w x h of the rotors' angular momentum h and the
// spin-up reaction -jr dW/dt; W is the actuator activation (lagged speed).
// One resultant force and torque on the frame at its centre of mass.
class RotorForces : public ForceModel {
 public:
  RotorForces(const QuadParams& q, int quads, RotorFault fault = {});
  std::string name() const override { return "payload rotors"; }
  void Bind(const mjModel* m) override;
  void Apply(const mjModel* m, mjData* d, mjtNum* qfrc) override;

 private:
  QuadParams q_;
  int n_;
  RotorFault fault_;
  int body_ = -1;
  std::vector<int> site_, act_, actuator_;
};

// wind.*: eq. (34)'s gust, applied as the disturbance accelerations of
// eq. (1) on the whole coupled mass ("acceleration") or as an air velocity
// through a quadratic drag F = k |v_air - v| (v_air - v) ("drag"), plus a
// Dryden-style turbulence on the air velocity (drag mode only).
struct WindParams {
  bool enabled = true;
  std::string mode = "acceleration";
  double gust_scale = 1.0;            // multiplies eq. (34)
  double drag_n_s2_m2 = 1.5;          // k of the drag mode
  double turbulence_sigma_m_s = 0.0;  // 0: off
  double turbulence_length_m = 30.0;  // Dryden scale length L
  double airspeed_m_s = 5.0;          // V in the Dryden time constant L / V
};
ParamBinding<WindParams> WindParamBlock();

// Eq. (34): [wx, wy, wz](t), m/s^2 (acceleration) or m/s (drag mode).
std::array<double, 3> Gust(double t_s);

// Dryden-style turbulence: each air-velocity component a first-order
// Gauss-Markov process (the Dryden longitudinal form 1 / (1 + (L/V) s)),
// standard deviation sigma, advanced once per physics step with its exact
// discretisation from the named stream "wind.turbulence".
class Turbulence : public PlantState {
 public:
  Turbulence(const WindParams& w, std::uint64_t seed);
  std::string name() const override { return "dryden turbulence"; }
  void Bind(const mjModel*) override {}
  void Reset(const mjModel*, const mjData*) override { v_ = {}; }
  void Advance(const mjModel* m, const mjData* d) override;
  const std::array<double, 3>& velocity() const { return v_; }

 private:
  WindParams w_;
  Rng rng_;
  std::array<double, 3> v_{};
};

class WindForce : public ForceModel {
 public:
  WindForce(const WindParams& w, std::shared_ptr<const Turbulence> turb);
  std::string name() const override { return "payload wind"; }
  void Bind(const mjModel* m) override;
  void Apply(const mjModel* m, mjData* d, mjtNum* qfrc) override;
  // air velocity (drag mode) or disturbance acceleration at time t
  std::array<double, 3> Wind(double t_s) const;

 private:
  WindParams w_;
  std::shared_ptr<const Turbulence> turb_;
  int body_ = -1;
  double mass_ = 0;
};

// The true state of the frame (coupled_model.h's 12-vector): ZYX Euler
// angles and their rates from the free joint "frame", CoM position and
// velocity (its origin is the CoM).
Vec12 FrameTruth(const mjModel* m, const mjData* d, const FreeJoint& j);
// Quaternion (w, x, y, z) of ZYX Euler angles [rad].
std::array<double, 4> QuatFromEuler(double phi, double theta, double psi);

}  // namespace pg::payload

#endif  // PG_CONTROLLERS_PAYLOAD_PAYLOAD_PLANT_H_
