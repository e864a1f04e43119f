// The payload plant in MuJoCo: the generated models for N = 3..8 carry the
// composite mass and inertia; the frame's accelerations under given rotor
// speeds are eqs. (2) and (6) on that rigid body; eq. (34)'s gust; and a
// closed-loop hover of the coupled system holds the closed-form rotor speed
// sqrt(m g / (4 N b)).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <sstream>

#include "controllers/payload/allocation.h"
#include "controllers/payload/payload_mjcf.h"
#include "controllers/payload/payload_plant.h"
#include "experiments/payload/scenario.h"
#include "src/sim/model.h"
#include "src/sim/random.h"

namespace pg::payload {
namespace {

TEST(PayloadMjcf, CompositeMassAndInertiaForEveryLayout) {
  for (const char* layout : {"ring", "random"}) {
    for (int n : {3, 4, 6, 8}) {
      FrameParams f;
      f.layout = layout;
      f.quads = n;
      f.layout_seed = n;
      const QuadParams q;
      ModelPtr m = LoadModelString(PayloadMjcf(q, f, MjcfOptions{}), "t");
      const int b = RequireId(m.get(), mjOBJ_BODY, "frame", "test");
      EXPECT_NEAR(m->body_mass[b], n * q.mass_kg + f.payload_mass_kg, 1e-12);
      EXPECT_EQ(m->nu, 4 * n);
      // MuJoCo diagonalises the inertia: compare principal moments
      const auto& fi =
          MakeCoupledBody(q, f, f.payload_mass_kg).full_inertia_kg_m2;
      Eigen::Matrix3d i;
      i << fi[0], fi[3], fi[4], fi[3], fi[1], fi[5], fi[4], fi[5], fi[2];
      Eigen::Vector3d ev = i.selfadjointView<Eigen::Lower>().eigenvalues();
      Eigen::Vector3d mj(m->body_inertia[3 * b], m->body_inertia[3 * b + 1],
                         m->body_inertia[3 * b + 2]);
      std::sort(mj.data(), mj.data() + 3);
      EXPECT_LT((ev - mj).norm(), 1e-9 * ev.norm()) << layout << " " << n;
    }
  }
}

TEST(PayloadPlant, AccelerationsAreEq2AndEq6OnTheRigidBody) {
  PayloadSetup s;
  s.wind.enabled = false;
  s.start_attitude_rad = {0, 0, 0};
  s.quad.rotor_inertia_kg_m2 = 0;  // no spin-up torque in this check
  PayloadSim p(s, 1);
  const mjModel* m = p.sim().model();
  mjData* d = p.sim().data();
  Rng rng(11);
  const CoupledBody& body = p.plant_body();
  const int n = p.quads();
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd u(4 * n);
    for (int i = 0; i < n; ++i) {
      std::array<double, 4> w;
      for (int k = 0; k < 4; ++k) {
        w[k] = rng.Uniform(800, 2000);
        d->act[4 * i + k] = d->ctrl[4 * i + k] = w[k];
      }
      u.segment<4>(4 * i) = WrenchFromRotorSpeeds(s.quad, w);
    }
    mj_forward(m, d);
    const Eigen::Vector4d wrench = AllocationMatrix(body.attachments) * u;
    // level and at rest: qacc = [F/m - g (z), M / I (body axes)]
    EXPECT_NEAR(d->qacc[0], 0, 1e-9);
    EXPECT_NEAR(d->qacc[2], wrench[0] / body.mass_kg - 9.81, 1e-9);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(d->qacc[3 + a], wrench[1 + a] / body.inertia_kg_m2[a], 1e-9);
    }
  }
}

TEST(PayloadPlant, GustIsEq34) {
  // t = 30: x phase pi/2 (0.5 + 0 + 0), y phase 0, z phase -pi/2
  const auto w = Gust(30.0);
  EXPECT_NEAR(w[0], 0.5, 1e-12);
  EXPECT_NEAR(w[1], 0.0, 1e-12);
  EXPECT_NEAR(w[2], -0.5, 1e-12);
}

TEST(PayloadPlant, HoverHoldsTheClosedFormRotorSpeed) {
  for (bool ekbf : {false, true}) {
    PayloadSetup s;
    s.wind.enabled = false;
    s.frame.payload_mass_kg = s.frame.design_payload_mass_kg;
    s.start_m = s.target_m;
    s.start_attitude_rad = {0, 0, 0};
    s.estimator.enabled = ekbf;
    PayloadSim p(s, 3);
    const int steps = 30000;  // 3 s
    double mean = 0, thrust = 0;
    long samples = 0, ticks = 0;
    for (int k = 0; k < steps; ++k) {
      p.sim().Step();
      if (k >= steps / 2) {
        for (int i = 0; i < p.quads(); ++i) {
          for (int r = 0; r < 4; ++r) {
            const double w = p.RotorSpeed(i, r);
            mean += w;
            thrust += s.quad.thrust_factor_n_s2 * w * w;
          }
        }
        samples += 4 * p.quads();
        ++ticks;
      }
    }
    mean /= samples;
    thrust /= ticks;
    const double m = p.plant_body().mass_kg;
    const double hover =
        std::sqrt(m * 9.81 / (4.0 * p.quads() * s.quad.thrust_factor_n_s2));
    if (!ekbf) {
      // on the truth every rotor sits at the closed form
      EXPECT_NEAR(mean, hover, 1e-6 * hover);
      EXPECT_NEAR(p.Truth()[kZ], 2.0, 1e-6);
    } else {
      // on estimates the rotors move with the noise, but the mean thrust
      // still carries the weight: 0.5 % covers the tilt (cos ~ 1 - 1e-4)
      // and a vertical speed change of a few cm/s over the 1.5 s window
      EXPECT_NEAR(thrust, m * 9.81, 5e-3 * m * 9.81);
      EXPECT_NEAR(p.Truth()[kZ], 2.0, 0.1);
    }
  }
}

}  // namespace
}  // namespace pg::payload

namespace pg::payload {
namespace {

TEST(PayloadMjcf, CheckedInSeedModelIsTheGeneratorsDefault) {
  // mjcf/payload_cross4.xml is the model.xml a default run writes (Table 1,
  // Table 3's square, 2.5 kg); regenerate it from a run after a change
  std::ifstream in(MjcfPath("payload_cross4.xml"));
  std::stringstream file;
  file << in.rdbuf();
  const PayloadSetup s;
  MjcfOptions o;
  o.timestep_s = s.sim.timestep_s;
  o.integrator = s.sim.integrator;
  o.target_m = s.target_m;
  EXPECT_EQ(file.str(), PayloadMjcf(s.quad, s.frame, o));
  EXPECT_NO_THROW(LoadModelFile(MjcfPath("payload_cross4.xml")));
}

}  // namespace
}  // namespace pg::payload

namespace pg::payload {
namespace {

TEST(PayloadWind, DragModeForceIsQuadraticInTheRelativeAirVelocity) {
  PayloadSetup s;
  s.wind.mode = "drag";
  s.start_attitude_rad = {0, 0, 0};
  PayloadSim p(s, 1);
  const mjModel* m = p.sim().model();
  mjData* d = p.sim().data();
  for (int k = 0; k < m->na; ++k) d->act[k] = d->ctrl[k] = 0;  // no thrust
  d->time = 30.0;  // eq. (34): air at (0.5, 0, -0.5) m/s, frame at rest
  mj_forward(m, d);
  const double k = s.wind.drag_n_s2_m2, w = std::sqrt(0.5);
  const double mass = p.plant_body().mass_kg;
  EXPECT_NEAR(d->qacc[0], k * w * 0.5 / mass, 1e-9);
  EXPECT_NEAR(d->qacc[1], 0, 1e-9);
  EXPECT_NEAR(d->qacc[2], -k * w * 0.5 / mass - 9.81, 1e-9);
}

TEST(PayloadWind, TurbulenceHasTheDrydenIntensityAndTimeConstant) {
  // sigma 2 m/s, L / V = 6 s, 2000 s at 10 ms: about 330 correlation
  // times, so the sample standard deviation is within ~4 % (10 % allowed)
  // and the autocorrelation at one time constant near exp(-1)
  WindParams w;
  w.mode = "drag";
  w.turbulence_sigma_m_s = 2.0;
  w.turbulence_length_m = 30.0;
  w.airspeed_m_s = 5.0;
  Turbulence turb(w, 9);
  const std::string xml =
      "<mujoco><option timestep=\"0.01\"/><worldbody/></mujoco>";
  ModelPtr m = LoadModelString(xml, "turbulence");
  const int n = 200000, lag = 600;  // 6 s
  std::vector<std::array<double, 3>> v(n);
  for (int k = 0; k < n; ++k) {
    turb.Advance(m.get(), nullptr);
    v[k] = turb.velocity();
  }
  for (int a = 0; a < 3; ++a) {
    double s2 = 0, c = 0;
    for (int k = 0; k < n; ++k) s2 += v[k][a] * v[k][a];
    for (int k = 0; k + lag < n; ++k) c += v[k][a] * v[k + lag][a];
    s2 /= n;
    c /= n - lag;
    EXPECT_NEAR(std::sqrt(s2), 2.0, 0.2) << a;
    EXPECT_NEAR(c / s2, std::exp(-1.0), 0.12) << a;
  }
}

}  // namespace
}  // namespace pg::payload
