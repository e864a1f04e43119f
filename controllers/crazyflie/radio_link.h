// The radio between the host (cflib) and one drone: packets go out one per
// radio slot (fixed period), each lost with a probability and delayed by a
// fixed latency plus uniform jitter drawn from an explicitly seeded stream,
// and arrive in order of arrival time. A low-level set-point can be
// streamed (resent every slot, as cflib's loop of seed 002 does).
#ifndef CONTROLLERS_CRAZYFLIE_RADIO_LINK_H_
#define CONTROLLERS_CRAZYFLIE_RADIO_LINK_H_

#include <cstdint>
#include <deque>

#include "controllers/crazyflie/cascade.h"
#include "src/sim/random.h"

namespace pg::cf {

struct RadioConfig {
  // the host loop sends one packet per period [s] (seed 002 sec. 2.3: 10 ms)
  double period_s = 0.010;
  // one-way latency [s]: fixed part plus a uniform 0..jitter_s part
  double latency_s = 0.0;
  double jitter_s = 0.0;
  // probability that a packet is lost, 0..1, drawn per packet
  double loss = 0.0;
  std::uint64_t seed = 1;
  // resend the last low-level set-point every period (the cflib loop of
  // seed 002); false sends each send_*() call once
  bool stream = true;
  // queue every packet and send them in order, one per slot (cflib's send
  // queue; the host's, so Reset keeps it: packets queued before the start
  // go out after it); false: a newer packet replaces one not yet sent
  bool fifo = false;
};

// What a packet carries (crtp commander and high-level commander packets).
struct Packet {
  // kNotifyStop: the generic commander's meta command notify-setpoint-stop;
  // kGroupMask: the high-level commander's set_group_mask
  enum class Kind {
    kLow,
    kStop,
    kTakeoff,
    kLand,
    kGoTo,
    kHlStop,
    kNotifyStop,
    kGroupMask,
    kDefineTrajectory,
    kStartTrajectory
  };
  Kind kind = Kind::kLow;
  Setpoint sp;                 // kLow
  double a[4] = {0, 0, 0, 0};  // x, y, z [m], yaw [deg] of a move
  double duration = 0;         // of a move [s]
  bool relative = false;       // go_to relative to the current target
  // high-level packets of the firmware commander (firmware_commander.h):
  // the group mask they address (0 = all), take-off / land with the
  // current yaw, go_to's linear interpolation
  int group_mask = 0;
  bool use_current_yaw = false;
  bool linear = false;
  // a legacy RPYT set-point (send_setpoint): sp.thrust is the raw thrust,
  // which the firmware commander locks and clamps
  bool rpyt = false;
  // define_trajectory / start_trajectory: id, byte offset and pieces in
  // the trajectory memory; time scale, relative position and yaw
  int traj_id = 0, traj_offset = 0, traj_pieces = 0;
  double time_scale = 1.0;
  bool relative_yaw = false;
  double arrival = 0;  // [s], set by the link
};

class RadioLink {
 public:
  explicit RadioLink(const RadioConfig& cfg = {});

  // host side: the next packet to send (replaces one not yet sent); a
  // low-level set-point keeps streaming when RadioConfig::stream is set
  void Queue(const Packet& p);
  // the host stops sending (a lost link or a crashed script)
  void StopStreaming() {
    streaming_ = have_pending_ = false;
    queue_.clear();
  }
  // switches the send queue (RadioConfig::fifo) and streaming
  void SetFifo(bool fifo, bool stream) {
    cfg_.fifo = fifo;
    cfg_.stream = stream;
  }

  // Sends the packets of every radio slot up to time t [s].
  void Transmit(double t);
  // The next packet arrived by time t, in arrival order; false if none.
  bool Receive(double t, Packet& out);

  void Reset();
  long sent() const { return sent_; }
  long lost() const { return lost_; }
  long delivered() const { return delivered_; }

 private:
  RadioConfig cfg_;
  Rng rng_;  // platform-independent stream (src/sim/random.h)
  double next_slot_ = 0;
  bool have_pending_ = false, streaming_ = false;
  Packet pending_;
  std::deque<Packet> queue_;  // RadioConfig::fifo
  std::deque<Packet> in_flight_;
  long sent_ = 0, lost_ = 0, delivered_ = 0;
};

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_RADIO_LINK_H_
