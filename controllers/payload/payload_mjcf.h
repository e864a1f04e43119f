// MJCF of the cooperative payload: one free rigid body "frame" (the payload
// box, the cross arms and N quadrotors rigidly attached at the arm tips,
// drawn as geoms of that body) whose inertial is the composite of the
// payload and the quadrotors about their centre of mass. Each rotor is a
// site "q<i>_r<k>" (k = 1..4 at +y, +x, -y, -x of its quadrotor) and an
// actuator of the same name whose ctrl is the commanded rotor speed
// [rad/s] (clamped to the rotor-speed limits) and whose activation is the
// rotor speed after the first-order lag (dyntype filter); the actuators
// apply no force themselves (zero gain and gear on the free joint, the
// cheapest transmission; RotorForces applies the rotors' forces from the
// activations).
// The frame body's origin is the centre of mass. Mocap bodies "target" and
// "wind_arrow" are drawn only. No geom collides.
#ifndef PG_CONTROLLERS_PAYLOAD_PAYLOAD_MJCF_H_
#define PG_CONTROLLERS_PAYLOAD_PAYLOAD_MJCF_H_

#include <array>
#include <string>

#include "controllers/payload/payload_params.h"

namespace pg::payload {

struct MjcfOptions {
  double timestep_s = 1e-4;
  std::string integrator = "RK4";
  std::array<double, 3> target_m{2, 2, 2};
  int offscreen_width = 1280, offscreen_height = 960;
};

// The model carrying `f.payload_mass_kg`.
std::string PayloadMjcf(const QuadParams& q, const FrameParams& f,
                        const MjcfOptions& o);

std::string RotorName(int quad, int rotor);  // "q<quad+1>_r<rotor+1>"
std::string QuadName(int quad);              // "q<quad+1>"

}  // namespace pg::payload

#endif  // PG_CONTROLLERS_PAYLOAD_PAYLOAD_MJCF_H_
