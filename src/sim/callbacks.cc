#include "src/sim/callbacks.h"

#include <atomic>
#include <cstdint>
#include <mutex>
#include <shared_mutex>
#include <unordered_map>

#include "src/sim/error.h"

namespace pg {
namespace {

std::shared_mutex registry_mutex;
std::unordered_map<const mjData*, CallbackTarget*>& Registry() {
  static auto* registry =
      new std::unordered_map<const mjData*, CallbackTarget*>;
  return *registry;
}

// bumped on every registry change, so no thread's cache outlives an entry
std::atomic<std::uint64_t> registry_generation{0};

// per-thread cache of the last dispatch: a step calls the hooks many times
// for the same mjData, so the shared lock is taken once per data change
thread_local const mjData* cached_data = nullptr;
thread_local CallbackTarget* cached_target = nullptr;
thread_local std::uint64_t cached_generation = ~std::uint64_t{0};
thread_local std::string last_warning;

CallbackTarget* Find(const mjData* d) {
  const std::uint64_t gen = registry_generation.load(std::memory_order_acquire);
  if (d == cached_data && gen == cached_generation) return cached_target;
  std::shared_lock lock(registry_mutex);
  auto it = Registry().find(d);
  cached_data = d;
  cached_target = it == Registry().end() ? nullptr : it->second;
  cached_generation = registry_generation.load(std::memory_order_relaxed);
  return cached_target;
}

void ControlHook(const mjModel* m, mjData* d) {
  if (CallbackTarget* t = Find(d)) t->OnControl(m, d);
}

void PassiveHook(const mjModel* m, mjData* d) {
  if (CallbackTarget* t = Find(d)) t->OnPassive(m, d);
}

void ErrorHook(const char* msg) { throw Error(std::string("MuJoCo: ") + msg); }

void WarningHook(const char* msg) { last_warning = msg; }

}  // namespace

void InstallMujocoHooks() {
  static std::once_flag once;
  std::call_once(once, [] {
    mjcb_control = ControlHook;
    mjcb_passive = PassiveHook;
    mju_user_error = ErrorHook;
    mju_user_warning = WarningHook;
  });
}

void RegisterCallbackTarget(const mjData* d, CallbackTarget* target) {
  InstallMujocoHooks();
  std::unique_lock lock(registry_mutex);
  Registry()[d] = target;
  registry_generation.fetch_add(1, std::memory_order_release);
}

void UnregisterCallbackTarget(const mjData* d) {
  std::unique_lock lock(registry_mutex);
  Registry().erase(d);
  registry_generation.fetch_add(1, std::memory_order_release);
}

std::string TakeLastMujocoWarning() {
  std::string w;
  w.swap(last_warning);
  return w;
}

}  // namespace pg
