#include "cameras/flight_scene.h"

#include <cstdio>
#include <sstream>

#include "cameras/image_effects.h"
#include "src/sim/model.h"

namespace pg {
namespace {

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.9g", x);
  return buf;
}

}  // namespace

std::string FlightSceneXml(const FlightSceneOptions& o) {
  std::ostringstream x;
  x << R"(<mujoco model="ball_flight_vision">
  <compiler angle="degree" autolimits="true"/>
  <option timestep=")"
    << Num(o.timestep)
    << R"(" integrator="RK4" gravity="0 0 -9.81" density="0" viscosity="0"/>
  <visual>
    <quality shadowsize="2048" offsamples="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.7 0.9" rgb2="0.15 0.2 0.3" width="256" height="256"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.82 0.84 0.86" rgb2="0.72 0.74 0.76" width="256" height="256"/>
    <material name="floor" texture="grid" texrepeat="8 8"/>
    <material name="ball" rgba="1.0 0.45 0.0 1"/>
    <material name="decoy" rgba="0.95 0.5 0.12 1"/>
    <material name="stand" rgba="0.3 0.3 0.32 1"/>
  </asset>
  <worldbody>
    <light name="sun" pos="0 -1 4" dir="0 0.3 -1" castshadow=")"
    << (o.shadows ? "true" : "false") << R"(" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="6 6 0.1" material="floor"/>
)";
  if (o.distractor) {
    const cv::Vec3d& p = o.distractor_pos;
    const double h = o.distractor_half;
    x << "    <geom name=\"distractor\" type=\"box\" material=\"decoy\" "
         "contype=\"0\""
      << " conaffinity=\"0\" pos=\"" << Num(p[0]) << " " << Num(p[1]) << " "
      << Num(p[2]) << "\" size=\"" << Num(h) << " " << Num(h) << " " << Num(h)
      << "\"/>\n"
      << "    <geom name=\"stand\" type=\"cylinder\" material=\"stand\" "
         "contype=\"0\""
      << " conaffinity=\"0\" fromto=\"" << Num(p[0]) << " " << Num(p[1])
      << " 0 " << Num(p[0]) << " " << Num(p[1]) << " " << Num(p[2] - h)
      << "\" size=\"0.01\"/>\n";
  }
  x << R"(    <body name="ball" pos="-1.5 0 1.2">
      <freejoint name="ball"/>
      <inertial pos="0 0 0" mass="0.0027" diaginertia="7.2e-7 7.2e-7 7.2e-7"/>
      <geom name="ball" type="sphere" size="0.02" material="ball" contype="0" conaffinity="0"/>
    </body>
    <camera name="side" pos="0 -2.8 0.95" xyaxes="1 0 0 0 0 1" fovy="45"/>
    <camera name="end" pos="-3.2 0 1.6" xyaxes="0 -1 0 0.25 0 1" fovy="45"/>
  </worldbody>
</mujoco>
)";
  return x.str();
}

FlightScene::FlightScene(const FlightSceneOptions& options, int max_width,
                         int max_height) {
  const ModelPtr model =
      LoadModelString(FlightSceneXml(options), "flight scene");
  sim_ = std::make_unique<Simulation>(model);
  sim_->AddForceModel(std::make_shared<BallAerodynamics>("ball", options.aero));
  sim_->Start();  // binds the force model before the first mj_forward
  ball_ = FindFreeJoint(model.get(), "ball");
  RenderOptions ro;
  ro.max_width = max_width;
  ro.max_height = max_height;
  ro.shadows = options.shadows;
  ro.msaa = options.msaa;
  renderer_ = std::make_unique<Renderer>(model.get(), ro);
}

void FlightScene::Launch(const Throw& th) {
  sim_->Reset();
  SetFreeState(sim_->model(), sim_->data(), ball_,
               {th.start[0], th.start[1], th.start[2]}, {1, 0, 0, 0},
               {th.velocity[0], th.velocity[1], th.velocity[2]},
               {th.spin[0], th.spin[1], th.spin[2]});
  mj_forward(sim_->model(), sim_->data());
}

cv::Vec3d FlightScene::BallPosition() const {
  const mjtNum* q = sim_->data()->qpos + ball_.qpos;
  return {q[0], q[1], q[2]};
}

cv::Vec3d FlightScene::BallVelocity() const {
  const mjtNum* v = sim_->data()->qvel + ball_.qvel;
  return {v[0], v[1], v[2]};
}

cv::Mat FlightScene::Render(const std::string& camera, int width, int height) {
  return renderer_->Render(sim_->model(), sim_->data(),
                           CameraView::Fixed(camera), width, height);
}

FlightScene::Exposure FlightScene::RenderExposure(
    const std::vector<std::string>& cameras, int width, int height,
    double t_mid, double exposure_s, int subframes) {
  std::vector<std::vector<cv::Mat>> parts(cameras.size());
  Exposure e;
  const std::vector<double> times = SubframeTimes(t_mid, exposure_s, subframes);
  for (double ts : times) {
    StepUntil(ts);
    e.t += time() / static_cast<double>(times.size());
    e.ball += BallPosition() / static_cast<double>(times.size());
    for (size_t c = 0; c < cameras.size(); ++c) {
      parts[c].push_back(Render(cameras[c], width, height));
    }
  }
  for (const auto& p : parts) e.frames.push_back(AverageFrames(p));
  return e;
}

PinholeCamera FlightScene::TrueCamera(const std::string& camera, int width,
                                      int height) {
  mj_forward(sim_->model(), sim_->data());
  return PinholeFromMujoco(sim_->model(), sim_->data(), camera, width, height);
}

}  // namespace pg
