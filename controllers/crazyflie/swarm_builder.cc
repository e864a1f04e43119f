#include "controllers/crazyflie/swarm_builder.h"

#include <cmath>
#include <string>
#include <utility>

#include "controllers/crazyflie/accelerometers.h"
#include "controllers/crazyflie/aero.h"
#include "controllers/crazyflie/rotors.h"
#include "src/sim/error.h"
#include "src/sim/free_body.h"
#include "src/sim/model.h"
#include "src/sim/random.h"

namespace pg::cf {

void MakeLean(SwarmConfig& sc, bool visuals) {
  sc.visuals = visuals;
  sc.rotor_actuators = false;
  sc.accelerometers = false;
  sc.explicit_contacts = true;
}

SwarmSpec LeanFirmwareSwarm(const std::string& name,
                            std::vector<DroneSpec> drones, double mass_kg,
                            double timestep_s, bool visuals) {
  SwarmSpec spec;
  spec.name = name;
  spec.model.drones = std::move(drones);
  spec.model.mass = mass_kg;
  spec.model.timestep = timestep_s;
  spec.model.visuals = visuals;
  spec.plant = PlantKind::kLean;
  spec.firmware.period_s = timestep_s;
  return spec;
}

std::array<double, 4> WheelColour(int i, int n) {
  const double hue = static_cast<double>(i) / n;
  return {0.5 + 0.5 * std::cos(6.2832 * hue),
          0.5 + 0.5 * std::cos(6.2832 * (hue - 1.0 / 3)),
          0.5 + 0.5 * std::cos(6.2832 * (hue - 2.0 / 3)), 1.0};
}

Swarm::Swarm(const SwarmSpec& spec)
    : n_(static_cast<int>(ResolveDrones(spec.model).size())),
      plant_(spec.plant) {
  SwarmConfig sc = spec.model;
  sc.drones = ResolveDrones(spec.model);
  if (spec.engine == SwarmEngine::kPartitioned) {
    BuildPartitioned(spec, sc);
    return;
  }
  if (plant_ == PlantKind::kLean) MakeLean(sc, spec.model.visuals);
  ModelPtr model = LoadModelString(CrazyflieMjcf(sc), spec.name);
  for (int i = 0; i < n_; ++i) {
    const int j =
        RequireId(model.get(), mjOBJ_JOINT, DroneName(i) + "_root", spec.name);
    qpos_.push_back(model->jnt_qposadr[j]);
    qvel_.push_back(model->jnt_dofadr[j]);
  }
  sim_ = std::make_unique<Simulation>(std::move(model), spec.options);
  AttachPlant(spec);
  AttachAero(spec.aero);
  MakeFirmware(spec);
}

void Swarm::MakeFirmware(const SwarmSpec& spec) {
  for (int i = 0; spec.with_firmware && i < n_; ++i) {
    FirmwareConfig fc = spec.firmware;
    fc.drone = i;
    fc.motors = motors_;
    fc.imu = imu_;
    if (spec.stream_seeds) {
      fc.positioning.seed =
          StreamSeed(spec.seed, "positioning/" + std::to_string(i));
      fc.radio.seed = StreamSeed(spec.seed, "radio/" + std::to_string(i));
    }
    firmware_.push_back(std::make_shared<CrazyflieFirmware>(fc));
  }
}

void Swarm::BuildPartitioned(const SwarmSpec& spec, SwarmConfig sc) {
  if (plant_ != PlantKind::kLean) {
    throw Error(spec.name + ": the partitioned engine needs the lean plant");
  }
  engine_ = std::make_shared<PartitionedEngine>(
      sc, spec.aero, spec.partitioning, spec.options.check_divergence,
      spec.name);
  // the view: the whole swarm for scripts, metrics and the video, never
  // stepped by MuJoCo (no contacts, a token constraint table)
  MakeLean(sc, spec.model.visuals);
  sc.explicit_contacts = false;
  sc.nconmax = 1;
  sc.njmax = 1;
  std::shared_ptr<mjModel> view =
      CopyModel(LoadModelString(CrazyflieMjcf(sc), spec.name).get());
  view->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_CONSTRAINT;
  for (int i = 0; i < n_; ++i) {
    const int j =
        RequireId(view.get(), mjOBJ_JOINT, DroneName(i) + "_root", spec.name);
    qpos_.push_back(view->jnt_qposadr[j]);
    qvel_.push_back(view->jnt_dofadr[j]);
  }
  sim_ = std::make_unique<Simulation>(std::move(view), spec.options);
  sim_->SetStepper(engine_);
  motors_ = engine_->motors();
  imu_ = engine_->imu();
  MakeFirmware(spec);
  engine_->SetFirmware(firmware_);
}

void Swarm::AttachPlant(const SwarmSpec& spec) {
  if (plant_ == PlantKind::kFull) {
    motors_ = std::make_shared<ActuatorMotors>();
    imu_ = std::make_shared<SensorImu>();
    return;
  }
  auto rotors = std::make_shared<Rotors>(n_, spec.model.motor_tau);
  auto accelerometers = std::make_shared<Accelerometers>(n_);
  // the rotors' thrust is a force during the step and a state after it
  sim_->AddForceModel(rotors);
  sim_->AddPlantState(rotors);
  sim_->AddPlantState(accelerometers);
  motors_ = rotors;
  imu_ = accelerometers;
}

void Swarm::AttachAero(const AeroSwitches& aero) {
  std::vector<std::shared_ptr<RotorForceModel>> models;
  if (aero.rotor_drag) models.push_back(std::make_shared<RotorDrag>(n_));
  if (aero.ground_effect) models.push_back(std::make_shared<GroundEffect>(n_));
  if (aero.downwash) models.push_back(std::make_shared<Downwash>(n_));
  for (auto& m : models) {
    m->ReadThrustFrom(motors_);
    sim_->AddForceModel(m);
  }
}

void Swarm::Start() {
  if (!started_ && engine_ && !after_firmware_.empty()) {
    throw Error("Swarm: controllers after the firmware need the single engine");
  }
  if (!started_) {
    // the partitioned engine runs the firmware itself, in each partition
    for (auto& f : firmware_) {
      if (!engine_) sim_->AddController(f);
    }
    for (auto& c : after_firmware_) sim_->AddController(c);
    started_ = true;
  }
  sim_->Start();
}

void Swarm::AddAfterFirmware(std::shared_ptr<Controller> c) {
  if (started_) throw Error("Swarm: AddAfterFirmware after Start()");
  after_firmware_.push_back(std::move(c));
}

std::vector<CrazyflieFirmware*> Swarm::firmwares() const {
  std::vector<CrazyflieFirmware*> out;
  for (const auto& f : firmware_) out.push_back(f.get());
  return out;
}

std::array<double, 3> Swarm::Position(int i) const {
  const mjtNum* q = sim_->data()->qpos + qpos_[i];
  return {q[0], q[1], q[2]};
}

std::array<double, 3> Swarm::Velocity(int i) const {
  const mjtNum* v = sim_->data()->qvel + qvel_[i];
  return {v[0], v[1], v[2]};
}

std::array<double, 2> Swarm::RollPitch(int i) const {
  const auto e = QuatToEulerDeg(sim_->data()->qpos + qpos_[i] + 3);
  return {e[0], e[1]};
}

int Swarm::DroneContacts() const {
  if (engine_) return engine_->DroneContacts();
  return ContactsBetweenFreeBodies(sim_->model(), sim_->data());
}

}  // namespace pg::cf
