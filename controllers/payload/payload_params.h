// Physical parameters of the cooperative payload (seed 001): one quadrotor
// (Table 1, read as docs/PAYLOAD.md explains), the carried payload and the
// attachment layout of N quadrotors on the frame. Bound once to the
// quad.*, payload.* and frame.* keys.
#ifndef PG_CONTROLLERS_PAYLOAD_PAYLOAD_PARAMS_H_
#define PG_CONTROLLERS_PAYLOAD_PAYLOAD_PARAMS_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "src/io/param_binding.h"

namespace pg::payload {

// One quadrotor, Table 1 (SI units, its own body frame: z up, rotors 1..4
// at +y, +x, -y, -x at distance arm_m; 1 and 3 spin about +z).
struct QuadParams {
  double mass_kg = 1.80;
  double arm_m = 0.42;                   // l in eq. (2)
  double rotor_inertia_kg_m2 = 3.35e-5;  // jr
  // Table 1's Ix, Iy; its Iz (printed 4.52e-2) read as 4.52e-3 and capped
  // at Ix + Iy, the most a rigid body allows (docs/PAYLOAD.md)
  std::array<double, 3> inertia_kg_m2{2.16e-3, 2.16e-3, 4.32e-3};
  double thrust_factor_n_s2 = 2.98e-6;  // b: thrust = b Omega^2 [N]
  double drag_ratio_m = 2.25e-2;        // d / b: yaw torque per thrust
  double rotor_tau_s = 0.02;            // first-order rotor lag
  double rotor_min_rad_s = 0.0;
  double rotor_max_rad_s = 2500.0;

  // d of eq. (2): yaw torque = d Omega^2 [N m s^2]
  double DragFactor() const { return drag_ratio_m * thrust_factor_n_s2; }
};
ParamBinding<QuadParams> QuadParamBlock();

// Where one quadrotor sits on the frame: position of its centre relative to
// the coupled system's centre of mass, in frame axes [m], and the yaw of its
// body frame relative to the frame's [rad].
struct Attachment {
  double x = 0, y = 0, z = 0, yaw = 0;
};

// The frame and what it carries.
struct FrameParams {
  int quads = 4;
  // "square": the seed's Table 3 corners (N = 4 only); "ring": N equally
  // spaced on a circle of radius half_span_m * sqrt(2), yawed along it;
  // "random": seeded positions within the half span, random yaw
  std::string layout = "square";
  double half_span_m = 1.25;  // Table 3: a 2.5 m square
  std::int64_t layout_seed = 1;
  double payload_mass_kg = 2.5;         // carried (the plant)
  double design_payload_mass_kg = 1.8;  // what the controllers assume
  std::array<double, 3> payload_size_m{0.4, 0.4, 0.2};  // box, full sides
};
ParamBinding<FrameParams> FrameParamBlock();

// Attachment points relative to the payload centre before the centre of
// mass is taken out (throws pg::Error naming frame.layout / frame.quads
// for a layout that cannot hold N).
std::vector<Attachment> RawAttachments(const FrameParams& f);

// The coupled rigid body as a controller sees it (diagonal inertia about
// the centre of mass, frame axes), from the layout and a payload mass.
struct CoupledBody {
  double mass_kg = 0;
  std::array<double, 3> inertia_kg_m2{};
  // the full tensor about the CoM: xx, yy, zz, xy, xz, yz (MJCF order)
  std::array<double, 6> full_inertia_kg_m2{};
  double rotor_inertia_kg_m2 = 0;
  std::vector<Attachment> attachments;       // relative to the centre of mass
  std::array<double, 3> payload_offset_m{};  // payload centre from the CoM
};
CoupledBody MakeCoupledBody(const QuadParams& q, const FrameParams& f,
                            double payload_mass_kg);

}  // namespace pg::payload

#endif  // PG_CONTROLLERS_PAYLOAD_PAYLOAD_PARAMS_H_
