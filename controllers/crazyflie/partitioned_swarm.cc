#include "controllers/crazyflie/partitioned_swarm.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

#include "controllers/crazyflie/accelerometers.h"
#include "controllers/crazyflie/aero.h"
#include "controllers/crazyflie/params.h"
#include "controllers/crazyflie/rotors.h"
#include "controllers/crazyflie/swarm_builder.h"
#include "controllers/crazyflie/thrust_map.h"
#include "src/sim/error.h"
#include "src/sim/free_body.h"
#include "src/sim/model.h"

namespace pg::cf {
namespace {

// drones per world above which the automatic count adds partitions
// (2.2.2's mjData holds njmax^2 numbers, so memory and the time to build a
// world grow with its square: 32 drones build in milliseconds)
constexpr int kAutoDronesPerPartition = 32;

int SensorAdr(const mjModel* m, int i, const char* what, int dim,
              const std::string& who) {
  return SensorAddress(m, SensorName(i, what), dim, who);
}

}  // namespace

// One MuJoCo world of the swarm: drones `drones` (global indices,
// ascending) in slots 0..K-1, named cf<slot> in its model.
struct PartitionedEngine::Partition {
  std::vector<int> drones;
  std::unique_ptr<Simulation> sim;
  std::shared_ptr<Rotors> rotors;
  std::shared_ptr<Accelerometers> acc;
  std::vector<int> qpos, qvel, body;
  std::vector<std::array<int, 4>> site;
  std::vector<std::array<int, 3>> sensor;  // gyro, quat, pos
};

// what moves with a drone into another world
struct PartitionedEngine::DroneState {
  std::array<mjtNum, 7> qpos{};
  std::array<mjtNum, 6> qvel{}, warm{};
  std::array<double, 4> thrust{}, command{};
};

// MotorBank and Imu of drone i, wherever it is stepped. Called from the
// partitions' threads, each for its own drones only.
class PartitionedEngine::Router : public MotorBank, public Imu {
 public:
  explicit Router(PartitionedEngine& e)
      : e_(e), command_(4 * e.n_, 0.0), force_(e.n_, {0.0, 0.0, 0.0}) {}
  void BindDrone(const mjModel*, int i, const std::string& who) override {
    if (i < 0 || i >= e_.n_) {
      throw Error(who + ": the partitioned swarm has " + std::to_string(e_.n_) +
                  " drones");
    }
  }
  void Command(mjData*, int i, int k, double thrust_n) override {
    command_[4 * i + k] = thrust_n;
    Rotors(i).SetCommand(e_.where_[i].slot, k, thrust_n);
  }
  double Thrust(const mjModel*, const mjData*, int i, int k) const override {
    return e_.parts_[e_.where_[i].part]->rotors->Thrust(e_.where_[i].slot, k);
  }
  void Hold(const mjModel*, mjData*, int i, int k, double thrust_n) override {
    command_[4 * i + k] = thrust_n;
    Rotors(i).SetThrust(e_.where_[i].slot, k, thrust_n);
  }
  // the gyro as copied into the view with the drone's other sensors
  std::array<double, 3> Gyro(const mjData* d, int i) const override {
    const mjtNum* s = d->sensordata + e_.view_sensor_[i][0];
    return {s[0], s[1], s[2]};
  }
  // the accelerometer after the last step (as cf::Accelerometers gives it)
  std::array<double, 3> SpecificForce(const mjData*, int i) const override {
    return force_[i];
  }
  double command(int i, int k) const { return command_[4 * i + k]; }
  void set_force(int i, const std::array<double, 3>& f) { force_[i] = f; }

 private:
  cf::Rotors& Rotors(int i) { return *e_.parts_[e_.where_[i].part]->rotors; }
  PartitionedEngine& e_;
  std::vector<double> command_;
  std::vector<std::array<double, 3>> force_;
};

namespace {

double RotorOmega(double thrust) { return PwmToOmega(ThrustToPwm(thrust)); }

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

// cf::Downwash's force on the drones of one partition from every drone of
// the swarm: the same arithmetic, the upper drones' discs from the engine's
// snapshot of this step's position stage.
class PartitionDownwash : public ForceModel {
 public:
  using Discs = std::vector<std::array<RotorDisc, 4>>;
  PartitionDownwash(const DownwashFlow& flow, const Discs& discs,
                    const std::vector<Vec3>& centre,
                    const PartitionedEngine::Partition& part)
      : flow_(flow), discs_(discs), centre_(centre), part_(part) {}
  std::string name() const override { return "crazyflie_downwash"; }
  void Bind(const mjModel*) override {}
  void Apply(const mjModel* m, mjData* d, mjtNum* qfrc) override;

 private:
  const DownwashFlow& flow_;
  const Discs& discs_;
  const std::vector<Vec3>& centre_;
  const PartitionedEngine::Partition& part_;
  std::vector<size_t> above_;
};

void PartitionDownwash::Apply(const mjModel* m, mjData* d, mjtNum* qfrc) {
  const size_t n = discs_.size();
  for (size_t s = 0; s < part_.drones.size(); ++s) {
    const size_t lo = part_.drones[s];
    const Vec3& pl = centre_[lo];
    above_.clear();
    for (size_t up = 0; up < n; ++up) {
      const Vec3& pu = centre_[up];
      const double dz = pu[2] - pl[2];
      if (up == lo || dz < -2.0 * kArm) continue;  // tilt moves rotors < arm
      const double reach = flow_.Reach(discs_[up], std::max(dz, 0.0) + kArm);
      if (std::hypot(pu[0] - pl[0], pu[1] - pl[1]) > reach + 2.0 * kArm)
        continue;
      above_.push_back(up);
    }
    if (above_.empty()) continue;
    const int body = part_.body[s];
    const mjtNum* R = d->xmat + 9 * body;
    const mjtNum* v = d->qvel + part_.qvel[s];
    const double climb = R[2] * v[0] + R[5] * v[1] + R[8] * v[2];
    for (int k = 0; k < 4; ++k) {
      double w2 = 0.0;
      for (size_t up : above_) {
        const double u = flow_.DownwardVelocity(discs_[up], discs_[lo][k].pos);
        w2 += u * u;
      }
      const double w = std::sqrt(w2);
      const double t = discs_[lo][k].thrust;
      const double dt = flow_.ThrustChange(t, RotorOmega(t), climb, w * R[8]);
      if (dt == 0.0) continue;
      mjtNum f[3] = {R[2] * dt, R[5] * dt, R[8] * dt}, zero[3] = {0, 0, 0};
      mj_applyFT(m, d, f, zero, d->site_xpos + 3 * part_.site[s][k], body,
                 qfrc);
    }
  }
}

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

PartitionedEngine::DroneState PartitionedEngine::Capture(int i) const {
  const Partition& p = *parts_[where_[i].part];
  const int s = where_[i].slot;
  const mjData* d = p.sim->data();
  DroneState st;
  std::copy_n(d->qpos + p.qpos[s], 7, st.qpos.begin());
  std::copy_n(d->qvel + p.qvel[s], 6, st.qvel.begin());
  std::copy_n(d->qacc_warmstart + p.qvel[s], 6, st.warm.begin());
  for (int k = 0; k < 4; ++k) {
    st.thrust[k] = p.rotors->Thrust(s, k);
    st.command[k] = router_->command(i, k);
  }
  return st;
}

void PartitionedEngine::Restore(int i, const DroneState& st) {
  Partition& p = *parts_[where_[i].part];
  const int s = where_[i].slot;
  mjData* d = p.sim->data();
  std::copy_n(st.qpos.begin(), 7, d->qpos + p.qpos[s]);
  std::copy_n(st.qvel.begin(), 6, d->qvel + p.qvel[s]);
  std::copy_n(st.warm.begin(), 6, d->qacc_warmstart + p.qvel[s]);
  for (int k = 0; k < 4; ++k) {
    p.rotors->SetThrust(s, k, st.thrust[k]);
    p.rotors->SetCommand(s, k, st.command[k]);
  }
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

namespace {

int Root(std::vector<int>& up, int i) {
  while (up[i] != i) i = up[i] = up[up[i]];
  return i;
}

}  // namespace

void PartitionedEngine::Migrate() {
  const mjtNum* q = view_d_->qpos;
  auto pos = [&](int i) { return q + view_qpos_[i]; };
  // sweep along x; the order of the last step is nearly sorted
  for (size_t a = 1; a < order_.size(); ++a) {
    const int v = order_[a];
    const double xv = pos(v)[0];
    size_t b = a;
    for (; b > 0 && pos(order_[b - 1])[0] > xv; --b) order_[b] = order_[b - 1];
    order_[b] = v;
  }
  std::vector<std::pair<int, int>> near;
  bool across = false;
  for (size_t a = 0; a < order_.size(); ++a) {
    const mjtNum* pi = pos(order_[a]);
    for (size_t b = a + 1; b < order_.size(); ++b) {
      const mjtNum* pj = pos(order_[b]);
      if (pj[0] - pi[0] > near_m_) break;
      if (mju_dist3(pi, pj) > near_m_) continue;
      const int i = order_[a], j = order_[b];
      near.emplace_back(std::min(i, j), std::max(i, j));
      across = across || where_[i].part != where_[j].part;
    }
  }
  if (!across) return;
  // clusters of near drones go to the partition of their lowest index
  std::vector<int> up(n_);
  std::iota(up.begin(), up.end(), 0);
  for (auto [i, j] : near) {
    const int a = Root(up, i), b = Root(up, j);
    up[std::max(a, b)] = std::min(a, b);  // the root is the lowest index
  }
  std::vector<int> target(n_);
  std::vector<bool> changed(parts_.size(), false);
  for (int i = 0; i < n_; ++i) {
    target[i] = where_[Root(up, i)].part;
    if (target[i] != where_[i].part) {
      changed[target[i]] = changed[where_[i].part] = true;
      ++migrations_;
    }
  }
  std::vector<std::vector<int>> lists(parts_.size());
  std::vector<DroneState> states(n_);
  for (int i = 0; i < n_; ++i) {
    if (!changed[where_[i].part] && !changed[target[i]]) continue;
    states[i] = Capture(i);
    lists[target[i]].push_back(i);
  }
  const double t = view_d_->time;
  for (size_t p = 0; p < parts_.size(); ++p) {
    if (!changed[p]) continue;
    parts_[p] =
        lists[p].empty() ? nullptr : Build(static_cast<int>(p), lists[p], t);
    for (size_t s = 0; s < lists[p].size(); ++s)
      where_[lists[p][s]] = {static_cast<int>(p), static_cast<int>(s)};
  }
  for (size_t p = 0; p < parts_.size(); ++p) {
    for (int i : lists[p]) Restore(i, states[i]);
  }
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
