#include "controllers/crazyflie/partitioned_swarm.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

#include "controllers/crazyflie/aero.h"
#include "controllers/crazyflie/partition_downwash.h"
#include "controllers/crazyflie/partitioned_swarm_parts.h"
#include "controllers/crazyflie/swarm_builder.h"
#include "src/sim/error.h"
#include "src/sim/free_body.h"
#include "src/sim/model.h"

namespace pg::cf {
namespace {

// drones per world above which the automatic count adds partitions
// (2.2.2's mjData holds njmax^2 numbers, so memory and the time to build a
// world grow with its square: a 32-drone world builds in about 0.1 s, a
// 64-drone one in 0.6 s)
constexpr int kAutoDronesPerPartition = 32;

int SensorAdr(const mjModel* m, int i, const char* what, int dim,
              const std::string& who) {
  return SensorAddress(m, SensorName(i, what), dim, who);
}

// Runs the firmware of a partition's drones where the single world's
// control callback would (after mj_step1).
class FirmwareRunner : public Controller {
 public:
  FirmwareRunner(double dt, std::function<void()> run)
      : dt_(dt), run_(std::move(run)) {}
  std::string name() const override { return "partition_firmware"; }
  double period() const override { return dt_; }
  void Bind(const mjModel*) override {}
  void Compute(const mjModel*, mjData*) override { run_(); }

 private:
  double dt_;
  std::function<void()> run_;
};

}  // namespace

PartitionedEngine::PartitionedEngine(const SwarmConfig& world,
                                     const AeroSwitches& aero,
                                     const PartitionSettings& settings,
                                     bool check_divergence,
                                     const std::string& name)
    : world_(world),
      aero_(aero),
      check_divergence_(check_divergence),
      name_(name),
      n_(static_cast<int>(world.drones.size())),
      requested_threads_(settings.threads),
      discs_(n_),
      centre_(n_) {
  if (n_ < 1) throw Error(name_ + ": a partitioned swarm needs drones");
  if (settings.partitions < 0 || settings.threads < 0) {
    throw Error(name_ + ": partitions and threads must be >= 0 (0: automatic)");
  }
  if (world_.integrator == "RK4") {
    throw Error(name_ +
                ": the partitioned engine needs the Euler or implicit "
                "integrator (forces are exchanged once per step)");
  }
  int p = settings.partitions;
  if (p == 0) {
    p = (n_ + kAutoDronesPerPartition - 1) / kAutoDronesPerPartition;
  }
  p = std::min(p, n_);
  parts_.resize(p);
  where_.resize(n_);
  router_ = std::make_shared<Router>(*this);
}

PartitionedEngine::~PartitionedEngine() = default;

std::shared_ptr<MotorBank> PartitionedEngine::motors() { return router_; }
std::shared_ptr<Imu> PartitionedEngine::imu() { return router_; }

void PartitionedEngine::SetFirmware(
    std::vector<std::shared_ptr<CrazyflieFirmware>> firmware) {
  if (!firmware.empty() && static_cast<int>(firmware.size()) != n_) {
    throw Error(name_ + ": one firmware per drone");
  }
  firmware_ = std::move(firmware);
}

std::vector<int> PartitionedEngine::DronesOf(int p) const {
  return parts_[p] ? parts_[p]->drones : std::vector<int>{};
}

const mjModel* PartitionedEngine::partition_model(int p) const {
  return parts_[p] ? parts_[p]->sim->model() : nullptr;
}
const mjData* PartitionedEngine::partition_data(int p) const {
  return parts_[p] ? parts_[p]->sim->data() : nullptr;
}

std::unique_ptr<PartitionedEngine::Partition> PartitionedEngine::Build(
    int p, const std::vector<int>& drones, double time) {
  auto part = std::make_unique<Partition>();
  part->drones = drones;
  const int k = static_cast<int>(drones.size());
  SwarmConfig sc = world_;
  sc.drones.clear();
  for (int i : drones) sc.drones.push_back(world_.drones[i]);
  MakeLean(sc, false);
  sc.explicit_contacts = false;  // MuJoCo's broadphase, O(K log K)
  sc.extra_worldbody_xml.clear();
  sc.extra_actuator_xml.clear();
  sc.cameras.clear();
  sc.model_name = world_.model_name + "_partition" + std::to_string(p);
  // a drone resting on the floor takes 4 contacts of 4 rows (pyramidal
  // cones), two boxes in contact up to 8 contacts; a full table is the
  // fatal CNSTRFULL warning, never silent
  sc.nconmax = 8 * k + 40;
  sc.njmax = 24 * k + 200;
  // no passive forces: the model has no springs, dampers or fluid, and the
  // plain stepping applies every force model to qfrc_applied (skipping the
  // pass changes no bit: tests/crazyflie/partitioned_swarm_test.cc)
  std::shared_ptr<mjModel> model =
      CopyModel(LoadModelString(CrazyflieMjcf(sc), name_).get());
  model->opt.disableflags |= mjDSBL_PASSIVE;
  part->sim = std::make_unique<Simulation>(
      std::move(model), SimulationOptions{StepMode::kPlain, check_divergence_});
  Simulation& sim = *part->sim;
  part->rotors = std::make_shared<Rotors>(k, world_.motor_tau);
  part->acc = std::make_shared<Accelerometers>(k);
  sim.AddForceModel(part->rotors);
  sim.AddPlantState(part->rotors);
  sim.AddPlantState(part->acc);
  std::vector<std::shared_ptr<RotorForceModel>> aero;
  if (aero_.rotor_drag) aero.push_back(std::make_shared<RotorDrag>(k));
  if (aero_.ground_effect) aero.push_back(std::make_shared<GroundEffect>(k));
  for (auto& a : aero) {
    a->ReadThrustFrom(part->rotors);
    sim.AddForceModel(a);
  }
  if (aero_.downwash) {
    sim.AddForceModel(
        std::make_shared<PartitionDownwash>(flow_, discs_, centre_, *part));
  }
  const Partition* self = part.get();
  sim.AddController(std::make_shared<FirmwareRunner>(
      world_.timestep, [this, self] { RunFirmware(*self); }));
  sim.Start();
  const mjModel* m = sim.model();
  for (int s = 0; s < k; ++s) {
    const int j = RequireId(m, mjOBJ_JOINT, DroneName(s) + "_root", name_);
    part->qpos.push_back(m->jnt_qposadr[j]);
    part->qvel.push_back(m->jnt_dofadr[j]);
    part->body.push_back(m->jnt_bodyid[j]);
    std::array<int, 4> sites{};
    for (int r = 0; r < 4; ++r)
      sites[r] = RequireId(m, mjOBJ_SITE, MotorName(s, r + 1), name_);
    part->site.push_back(sites);
    part->sensor.push_back({SensorAdr(m, s, "gyro", 3, name_),
                            SensorAdr(m, s, "quat", 4, name_),
                            SensorAdr(m, s, "pos", 3, name_)});
  }
  sim.data()->time = time;
  if (near_m_ == 0.0) {
    // contacts need the collision spheres (plus margins) to overlap
    const int g = RequireId(m, mjOBJ_GEOM, DroneName(0) + "_collision", name_);
    near_m_ = 2.0 * (m->geom_rbound[g] + m->geom_margin[g]) + 0.01;
  }
  return part;
}

void PartitionedEngine::Start(const mjModel* m, mjData* d) {
  view_m_ = m;
  view_d_ = d;
  for (int i = 0; i < n_; ++i) {
    const int j = RequireId(m, mjOBJ_JOINT, DroneName(i) + "_root", name_);
    view_qpos_.push_back(m->jnt_qposadr[j]);
    view_qvel_.push_back(m->jnt_dofadr[j]);
    view_sensor_.push_back({SensorAdr(m, i, "gyro", 3, name_),
                            SensorAdr(m, i, "quat", 4, name_),
                            SensorAdr(m, i, "pos", 3, name_)});
  }
  if (m->nq != 7 * n_) {
    throw Error(name_ +
                ": the partitioned engine steps the drones only; the model "
                "has other joints");
  }
  // contiguous blocks of drone indices; the view's state is the start
  const int p = partitions();
  std::vector<std::vector<int>> lists(p);
  for (int i = 0; i < n_; ++i)
    lists[static_cast<long>(i) * p / n_].push_back(i);
  for (int q = 0; q < p; ++q) {
    parts_[q] = Build(q, lists[q], d->time);
    for (size_t s = 0; s < lists[q].size(); ++s)
      where_[lists[q][s]] = {q, static_cast<int>(s)};
  }
  for (int i = 0; i < n_; ++i) {
    DroneState st;
    std::copy_n(d->qpos + view_qpos_[i], 7, st.qpos.begin());
    std::copy_n(d->qvel + view_qvel_[i], 6, st.qvel.begin());
    Restore(i, st);
  }
  const double dt = world_.timestep;
  firmware_divisor_.clear();
  for (auto& f : firmware_) {
    f->Bind(m);
    f->Reset(m, d);  // as Simulation::Start resets its controllers
    firmware_divisor_.push_back(std::llround(f->period() / dt));
  }
  int threads = requested_threads_;
  if (threads == 0) {
    threads = std::max(
        1, std::min(p, static_cast<int>(std::thread::hardware_concurrency())));
  }
  pool_ = std::make_unique<StepPool>(std::min(threads, p));
  order_.resize(n_);
  std::iota(order_.begin(), order_.end(), 0);
  tick_ = 0;
}

void PartitionedEngine::RunFirmware(const Partition& part) {
  mjtNum* view = view_d_->sensordata;
  const mjtNum* own = part.sim->data()->sensordata;
  for (size_t s = 0; s < part.drones.size(); ++s) {
    const int i = part.drones[s];
    std::copy_n(own + part.sensor[s][0], 3, view + view_sensor_[i][0]);
    std::copy_n(own + part.sensor[s][1], 4, view + view_sensor_[i][1]);
    std::copy_n(own + part.sensor[s][2], 3, view + view_sensor_[i][2]);
    if (!firmware_.empty() && tick_ % firmware_divisor_[i] == 0)
      firmware_[i]->Compute(view_m_, view_d_);
  }
}

void PartitionedEngine::Publish(const Partition& part) {
  const mjData* d = part.sim->data();
  for (size_t s = 0; s < part.drones.size(); ++s) {
    const int i = part.drones[s];
    for (int k = 0; k < 4; ++k) {
      const mjtNum* x = d->site_xpos + 3 * part.site[s][k];
      discs_[i][k] = {{x[0], x[1], x[2]}, part.rotors->Thrust(s, k)};
    }
    const mjtNum* c = d->xpos + 3 * part.body[s];
    centre_[i] = {c[0], c[1], c[2]};
  }
}

void PartitionedEngine::Mirror(const Partition& part) {
  const mjData* d = part.sim->data();
  for (size_t s = 0; s < part.drones.size(); ++s) {
    const int i = part.drones[s];
    std::copy_n(d->qpos + part.qpos[s], 7, view_d_->qpos + view_qpos_[i]);
    std::copy_n(d->qvel + part.qvel[s], 6, view_d_->qvel + view_qvel_[i]);
    router_->set_force(i, part.acc->SpecificForce(static_cast<int>(s)));
  }
}

void PartitionedEngine::Step(const mjModel* m, mjData* d) {
  const int p = partitions();
  if (aero_.downwash) {
    // position stage everywhere, then the forces from every drone's discs
    pool_->Run(p, [this](int q) {
      if (!parts_[q]) return;
      parts_[q]->sim->BeginStep();
      Publish(*parts_[q]);
    });
    pool_->Run(p, [this](int q) {
      if (!parts_[q]) return;
      parts_[q]->sim->EndStep();
      Mirror(*parts_[q]);
    });
  } else {
    pool_->Run(p, [this](int q) {
      if (!parts_[q]) return;
      parts_[q]->sim->Step();
      Mirror(*parts_[q]);
    });
  }
  ++tick_;
  for (const auto& part : parts_) {
    if (part) {
      d->time = part->sim->data()->time;
      break;
    }
  }
  if (world_.visuals) {
    // the view's kinematics for the renderer
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_camlight(m, d);
  }
  Migrate();
}

int PartitionedEngine::DroneContacts() const {
  int count = 0;
  for (const auto& part : parts_) {
    if (part)
      count += ContactsBetweenFreeBodies(part->sim->model(), part->sim->data());
  }
  return count;
}

}  // namespace pg::cf
