// PartitionedEngine (partitioned_swarm.h): drones near each other moved
// into one world, and the state that moves with them.
#include <algorithm>
#include <numeric>
#include <utility>

#include "controllers/crazyflie/partitioned_swarm.h"
#include "controllers/crazyflie/partitioned_swarm_parts.h"

namespace pg::cf {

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

}  // namespace pg::cf
