// Aerodynamic force on a spinning ball, seed 004's model:
//   F_D = -1/2 rho S C_D |v| v          (drag)
//   F_M =  rho S C_L r (omega x v)      (Magnus lift)
// with S = pi r^2, v the ball's velocity relative to still air and omega its
// angular velocity, both in the world frame. The OCR of the seed prints the
// Magnus force as "rho omega r_b S C_L v"; we read the product omega v as the
// cross product (the only reading that gives a force normal to the flight
// path), see docs/BALL.md.
#ifndef PG_CONTROLLERS_BALL_BALL_AERODYNAMICS_H_
#define PG_CONTROLLERS_BALL_BALL_AERODYNAMICS_H_

#include <string>

#include "src/sim/controller.h"

namespace pg {

struct BallAeroParams {
  double air_density = 1.29;       // kg/m^3 (seed 004 prints 1.29e3: a typo)
  double drag_coefficient = 0.45;  // C_D, seed 004: 0.4-0.5
  // C_L of the Magnus term: 0.084 gives a = 0.001 (w x v) m/s^2 for the
  // 2.7 g ball, the constant of the MPI Tuebingen table-tennis code
  double lift_coefficient = 0.084;
  double radius = 0.02;  // m
};

// Acceleration of a ball of mass `mass` (kg) under gravity `g` (m/s^2,
// world frame) and the model above: the closed form that the MuJoCo force
// model is tested against. Arrays are world-frame 3-vectors.
void BallAcceleration(const BallAeroParams& p, double mass, const double g[3],
                      const double v[3], const double omega[3], double acc[3]);

// Drag constant K_m of the seed's point-mass form  a = -K_m |v| v + g:
// K_m = rho S C_D / (2 m).
double DragConstant(const BallAeroParams& p, double mass);

// The model as a pg::ForceModel acting on one body (at its centre of mass).
class BallAerodynamics : public ForceModel {
 public:
  BallAerodynamics(std::string body, BallAeroParams params);
  std::string name() const override {
    return "ball_aerodynamics(" + body_ + ")";
  }
  void Bind(const mjModel* m) override;
  void Apply(const mjModel* m, mjData* d, mjtNum* qfrc) override;
  const BallAeroParams& params() const { return params_; }

 private:
  std::string body_;
  BallAeroParams params_;
  int body_id_ = -1;
};

}  // namespace pg

#endif  // PG_CONTROLLERS_BALL_BALL_AERODYNAMICS_H_
