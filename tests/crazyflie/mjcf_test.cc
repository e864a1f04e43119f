// The generated MJCF: loads, mass and inertia, names, motor lag, binding
// errors of the firmware adapter.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "controllers/crazyflie/crazyflie_mjcf.h"
#include "controllers/crazyflie/firmware.h"
#include "controllers/crazyflie/params.h"
#include "src/sim/error.h"
#include "src/sim/model.h"

namespace pg::cf {
namespace {

TEST(CrazyflieMjcf, MassAndPrincipalInertiaMatchTheTensor) {
  SwarmConfig sc;
  sc.n = 3;
  ModelPtr m = LoadModelString(CrazyflieMjcf(sc), "mjcf_test");
  EXPECT_EQ(m->nu, 12);
  EXPECT_EQ(m->na, 12);
  for (int i = 0; i < 3; ++i) {
    const int b = mj_name2id(m.get(), mjOBJ_BODY, DroneName(i).c_str());
    ASSERT_GE(b, 0);
    EXPECT_NEAR(m->body_mass[b], kMass, 1e-12);
    // principal moments: same invariants as the full tensor of eq. 5.33
    const double* I = m->body_inertia + 3 * b;
    const double tr = kIxx + kIyy + kIzz;
    const double j2 = kIxx * kIyy + kIyy * kIzz + kIxx * kIzz - kIxy * kIxy -
                      kIxz * kIxz - kIyz * kIyz;
    const double det = kIxx * (kIyy * kIzz - kIyz * kIyz) -
                       kIxy * (kIxy * kIzz - kIyz * kIxz) +
                       kIxz * (kIxy * kIyz - kIyy * kIxz);
    EXPECT_NEAR(I[0] + I[1] + I[2], tr, 1e-12);
    EXPECT_NEAR(I[0] * I[1] + I[1] * I[2] + I[0] * I[2], j2, 1e-17);
    EXPECT_NEAR(I[0] * I[1] * I[2], det, 1e-22);
  }
}

TEST(CrazyflieMjcf, MassMatrixHoldsTheFullTensor) {
  SwarmConfig sc;
  sc.mass = 0.032;  // with a deck
  ModelPtr m = LoadModelString(CrazyflieMjcf(sc), "mjcf_test");
  mjData* d = mj_makeData(m.get());
  mj_forward(m.get(), d);
  std::vector<mjtNum> M(m->nv * m->nv);
  mj_fullM(m.get(), M.data(), d->qM);
  // free joint: translational block m * I, rotational block the body-frame
  // inertia at the centre of mass (drone at rest, level)
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(M[k * 6 + k], 0.032, 1e-12);
  const double expect[3][3] = {
      {kIxx, kIxy, kIxz}, {kIxy, kIyy, kIyz}, {kIxz, kIyz, kIzz}};
  // MuJoCo's compiler diagonalises the tensor iteratively (about 1e-7
  // relative): 1e-12 kg m^2 is 1e-6 of the smallest product of inertia
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(M[(3 + r) * 6 + 3 + c], expect[r][c], 1e-12);
  }
  mj_deleteData(d);
}

TEST(CrazyflieMjcf, MotorLagIsFirstOrder) {
  SwarmConfig sc;
  sc.floor = false;
  ModelPtr m = LoadModelString(CrazyflieMjcf(sc), "mjcf_test");
  mjData* d = mj_makeData(m.get());
  const int a = mj_name2id(m.get(), mjOBJ_ACTUATOR, "cf0_m1");
  d->ctrl[a] = 0.1;
  const int steps = static_cast<int>(std::lround(kMotorTau / 0.001));
  for (int k = 0; k < steps; ++k) mj_step(m.get(), d);
  // after one time constant: 1 - (1 - dt/tau)^n, close to 1 - 1/e
  const double expect = 0.1 * (1.0 - std::pow(1.0 - 0.001 / kMotorTau, steps));
  EXPECT_NEAR(d->act[a - (m->nu - m->na)], expect, 1e-9);
  EXPECT_NEAR(expect / 0.1, 1.0 - std::exp(-1.0), 0.005);
  mj_deleteData(d);
}

TEST(CrazyflieMjcf, RejectsBadInput) {
  SwarmConfig sc;
  sc.integrator = "Verlet";
  EXPECT_THROW(CrazyflieMjcf(sc), Error);
  sc.integrator = "RK4";
  sc.n = 0;
  EXPECT_THROW(CrazyflieMjcf(sc), Error);
}

TEST(CrazyflieMjcf, ExtrasAndCamerasAreInjected) {
  SwarmConfig sc;
  sc.extra_worldbody_xml =
      R"(<body name="target" pos="1 1 1"><geom type="sphere" size="0.05"/></body>)";
  sc.cameras = {
      R"(<camera name="overview" pos="0 -3 2" xyaxes="1 0 0 0 0.55 0.83"/>)"};
  sc.extra_actuator_xml =
      R"(<motor name="dummy" joint="cf0_root" gear="1 0 0 0 0 0"/>)";
  ModelPtr m = LoadModelString(CrazyflieMjcf(sc), "mjcf_test");
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "target"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, "overview"), 0);
  EXPECT_EQ(mj_name2id(m.get(), mjOBJ_ACTUATOR, "dummy"),
            0);  // stateless first
}

TEST(CrazyflieFirmware, BindFindsEverythingOrSaysWhatIsMissing) {
  SwarmConfig sc;
  sc.n = 2;
  ModelPtr m = LoadModelString(CrazyflieMjcf(sc), "mjcf_test");
  FirmwareConfig fc;
  fc.drone = 1;
  CrazyflieFirmware ok(fc);
  EXPECT_NO_THROW(ok.Bind(m.get()));
  fc.drone = 2;
  CrazyflieFirmware missing(fc);
  try {
    missing.Bind(m.get());
    FAIL() << "no error for drone cf2";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cf2_m1"), std::string::npos)
        << e.what();
  }
}

TEST(CrazyflieFirmware, StepMustDivideTheLoopPeriods) {
  SwarmConfig sc;
  sc.timestep = 0.002;
  ModelPtr m = LoadModelString(CrazyflieMjcf(sc), "mjcf_test");
  FirmwareConfig fc;
  fc.period_s = 0.002;
  CrazyflieFirmware fw(fc);
  try {
    fw.Bind(m.get());
    FAIL() << "no error for a 2 ms period";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not divide"), std::string::npos)
        << e.what();
  }
  fc.period_s = 0.001;  // 1 ms period on a 2 ms step
  CrazyflieFirmware fw2(fc);
  EXPECT_THROW(fw2.Bind(m.get()), Error);
  // a 0.5 ms step with a 0.5 ms period is fine
  sc.timestep = 0.0005;
  ModelPtr m2 = LoadModelString(CrazyflieMjcf(sc), "mjcf_test");
  fc.period_s = 0.0005;
  CrazyflieFirmware fw3(fc);
  EXPECT_NO_THROW(fw3.Bind(m2.get()));
}

TEST(QuatToEuler, KnownRotations) {
  const double h = std::sqrt(0.5);
  const double yaw90[4] = {h, 0, 0, h};
  EXPECT_NEAR(QuatToEulerDeg(yaw90)[2], 90.0, 1e-9);
  const double roll30[4] = {std::cos(std::numbers::pi / 12),
                            std::sin(std::numbers::pi / 12), 0, 0};
  EXPECT_NEAR(QuatToEulerDeg(roll30)[0], 30.0, 1e-9);
  const double pitch20[4] = {std::cos(std::numbers::pi / 18), 0,
                             std::sin(std::numbers::pi / 18), 0};
  EXPECT_NEAR(QuatToEulerDeg(pitch20)[1], 20.0, 1e-9);
}

}  // namespace
}  // namespace pg::cf
