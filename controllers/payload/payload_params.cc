#include "controllers/payload/payload_params.h"

#include <cmath>
#include <numbers>

#include "src/sim/error.h"
#include "src/sim/random.h"

namespace pg::payload {

ParamBinding<QuadParams> QuadParamBlock() {
  ParamBinding<QuadParams> b;
  b.Bind("quad.mass_kg", &QuadParams::mass_kg, "kg", {1e-3, 100},
         "mass of one quadrotor (Table 1)");
  b.Bind("quad.arm_m", &QuadParams::arm_m, "m", {1e-3, 10},
         "rotor arm l of eq. (2)");
  b.Bind("quad.rotor_inertia_kg_m2", &QuadParams::rotor_inertia_kg_m2, "kg m^2",
         {0, 1}, "rotor inertia jr (gyroscopic term)");
  b.Bind("quad.inertia_kg_m2", &QuadParams::inertia_kg_m2, "kg m^2",
         "Ix Iy Iz of one quadrotor about its centre");
  b.Bind("quad.thrust_factor_n_s2", &QuadParams::thrust_factor_n_s2, "N s^2",
         {1e-9, 1}, "b: rotor thrust = b Omega^2");
  b.Bind("quad.drag_ratio_m", &QuadParams::drag_ratio_m, "m", {0, 1},
         "d / b: rotor yaw torque per newton of thrust");
  b.Bind("quad.rotor_tau_s", &QuadParams::rotor_tau_s, "s", {1e-4, 1},
         "first-order rotor-speed lag");
  b.Bind("quad.rotor_min_rad_s", &QuadParams::rotor_min_rad_s, "rad/s",
         {0, 1e5}, "lowest rotor speed");
  b.Bind("quad.rotor_max_rad_s", &QuadParams::rotor_max_rad_s, "rad/s",
         {1, 1e5}, "highest rotor speed");
  return b;
}

ParamBinding<FrameParams> FrameParamBlock() {
  ParamBinding<FrameParams> b;
  b.Bind("frame.quads", &FrameParams::quads, "", {3, 8},
         "number of quadrotors on the frame");
  b.Bind("frame.layout", &FrameParams::layout, {"square", "ring", "random"},
         "attachment layout (square: Table 3, N = 4)");
  b.Bind("frame.half_span_m", &FrameParams::half_span_m, "m", {0.3, 10},
         "half side of the square / ring radius over sqrt(2)");
  b.Bind("frame.layout_seed", &FrameParams::layout_seed, "", {0, 1e9},
         "seed of the random layout");
  b.Bind("payload.mass_kg", &FrameParams::payload_mass_kg, "kg", {0.01, 100},
         "carried payload mass (the plant)");
  b.Bind("payload.design_mass_kg", &FrameParams::design_payload_mass_kg, "kg",
         {0.01, 100}, "payload mass the controllers are designed for");
  b.Bind("payload.size_m", &FrameParams::payload_size_m, "m",
         "payload box sides");
  return b;
}

std::vector<Attachment> RawAttachments(const FrameParams& f) {
  const double h = f.half_span_m;
  std::vector<Attachment> a;
  if (f.layout == "square") {
    if (f.quads != 4) {
      throw Error("frame.layout = square holds 4 quadrotors, frame.quads = " +
                  std::to_string(f.quads));
    }
    // Table 3's starts (0,0), (2.5,0), (2.5,2.5), (0,2.5) about their centre
    a = {{-h, -h, 0, 0}, {h, -h, 0, 0}, {h, h, 0, 0}, {-h, h, 0, 0}};
  } else if (f.layout == "ring") {
    const double r = h * std::numbers::sqrt2;
    for (int i = 0; i < f.quads; ++i) {
      const double th = 2 * std::numbers::pi * (i + 0.5) / f.quads;
      a.push_back({r * std::cos(th), r * std::sin(th), 0, th});
    }
  } else if (f.layout == "random") {
    Rng rng(StreamSeed(static_cast<std::uint64_t>(f.layout_seed), "layout"));
    for (int i = 0; i < f.quads; ++i) {
      const double th =
          2 * std::numbers::pi * (i + rng.Uniform(0.1, 0.9)) / f.quads;
      const double r = h * rng.Uniform(0.6, 1.4);
      a.push_back({r * std::cos(th), r * std::sin(th), rng.Uniform(-0.1, 0.1),
                   rng.Uniform(-std::numbers::pi, std::numbers::pi)});
    }
  } else {
    throw Error("frame.layout: unknown layout '" + f.layout + "'");
  }
  return a;
}

CoupledBody MakeCoupledBody(const QuadParams& q, const FrameParams& f,
                            double payload_mass_kg) {
  CoupledBody c;
  const std::vector<Attachment> raw = RawAttachments(f);
  const int n = static_cast<int>(raw.size());
  c.mass_kg = payload_mass_kg + n * q.mass_kg;
  c.rotor_inertia_kg_m2 = q.rotor_inertia_kg_m2;
  std::array<double, 3> com{};
  for (const Attachment& a : raw) {
    com[0] += q.mass_kg * a.x / c.mass_kg;
    com[1] += q.mass_kg * a.y / c.mass_kg;
    com[2] += q.mass_kg * a.z / c.mass_kg;
  }
  c.payload_offset_m = {-com[0], -com[1], -com[2]};
  const auto& s = f.payload_size_m;
  const double mp = payload_mass_kg;
  const auto& o = c.payload_offset_m;
  c.inertia_kg_m2 = {
      mp / 12 * (s[1] * s[1] + s[2] * s[2]) + mp * (o[1] * o[1] + o[2] * o[2]),
      mp / 12 * (s[0] * s[0] + s[2] * s[2]) + mp * (o[0] * o[0] + o[2] * o[2]),
      mp / 12 * (s[0] * s[0] + s[1] * s[1]) + mp * (o[0] * o[0] + o[1] * o[1])};
  const auto& iq = q.inertia_kg_m2;
  for (const Attachment& r : raw) {
    Attachment a{r.x - com[0], r.y - com[1], r.z - com[2], r.yaw};
    const double cy = std::cos(a.yaw), sy = std::sin(a.yaw);
    const double m = q.mass_kg;
    c.inertia_kg_m2[0] +=
        cy * cy * iq[0] + sy * sy * iq[1] + m * (a.y * a.y + a.z * a.z);
    c.inertia_kg_m2[1] +=
        sy * sy * iq[0] + cy * cy * iq[1] + m * (a.x * a.x + a.z * a.z);
    c.inertia_kg_m2[2] += iq[2] + m * (a.x * a.x + a.y * a.y);
    c.full_inertia_kg_m2[3] += cy * sy * (iq[0] - iq[1]) - m * a.x * a.y;
    c.full_inertia_kg_m2[4] += -m * a.x * a.z;
    c.full_inertia_kg_m2[5] += -m * a.y * a.z;
    c.attachments.push_back(a);
  }
  c.full_inertia_kg_m2[3] += -mp * o[0] * o[1];
  c.full_inertia_kg_m2[4] += -mp * o[0] * o[2];
  c.full_inertia_kg_m2[5] += -mp * o[1] * o[2];
  for (int i = 0; i < 3; ++i) c.full_inertia_kg_m2[i] = c.inertia_kg_m2[i];
  return c;
}

}  // namespace pg::payload
