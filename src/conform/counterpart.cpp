// The kit's side of a case: its fakes stepped on the injected clock, and the log of what the IUT wrote.
#include "row/conform/counterpart.hpp"

#include "row/fleet/vehicle_runner.hpp"

#include <algorithm>
#include <cstdio>

namespace row::conform {

std::string seconds_text(Time t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", to_seconds(t));
  return text;
}

Counterpart::Counterpart(const scenario::Plan& plan, VehicleId peer, transport::Transport& transport, KitClock clock)
    : plan_(plan), peer_(std::move(peer)), transport_(transport), clock_(std::move(clock)), referee_(plan.params) {
  for (const auto& v : plan_.vehicles) {
    if (v.setup.id == peer_) continue;
    Fake f;
    f.state.id = v.setup.id;
    f.state.position_m = v.setup.position_m;
    f.state.lane = v.setup.lane;
    f.state.target_lane = v.setup.lane;
    f.state.speed_mps = v.setup.speed_mps;
    f.lateral_rate = 1.0 / plan_.params.lateral_duration_s;
    fakes_.emplace(v.setup.id, f);
  }
  // A late start joins at the current step, as the IUT does (LockstepVehicle::run_realtime).
  next_step_ = std::max<std::int64_t>(0, clock_.now() / plan_.step);
}

bool Counterpart::drain_arrivals() {
  bool ready = false;
  scratch_.clear();
  transport_.drain(now_, scratch_);
  for (auto& item : scratch_) {
    auto* m = std::get_if<Message>(&item);
    if (!m) continue;
    if (const auto* r = std::get_if<StepReport>(m))
      ready = ready || (r->vehicle == peer_ && r->step == fleet::ready_report);
    if (const auto* s = std::get_if<VehicleState>(m); s && s->id == peer_) peer_state_ = *s;
    referee_.observe(*m);
    heard_.push_back(Arrival{now_, std::move(*m)});
  }
  return ready;
}

bool Counterpart::join(Duration bound, const std::function<void()>& start) {
  const auto republish = std::chrono::milliseconds{100};
  const auto poll = std::chrono::milliseconds{10};
  const Time begin = clock_.now();
  Time next_state = begin;
  for (bool ready = false; !ready;) {
    const Time t = clock_.now();
    if (t - begin > bound) return false;
    if (t >= next_state) {  // the same sample each time, as step 0 will write it: receivers keep one copy
      for (const auto& [id, f] : fakes_) {
        if (!f.publishing) continue;
        VehicleState initial = f.state;
        initial.stamp = Time{0};
        initial.seq = f.state.seq + 1;
        transport_.publish(initial, Time{0});
      }
      next_state = t + republish;
    }
    ready = drain_arrivals();
    if (!ready) clock_.sleep_until(t + poll);
  }
  start();
  transport_.publish(ClockTick{0, Time{0}, 0}, Time{0});
  next_step_ = 0;
  return true;
}

void Counterpart::step() {
  now_ = plan_.step * next_step_++;
  clock_.sleep_until(now_);
  drain_arrivals();
  const double dt = to_seconds(plan_.step);
  for (auto& [id, f] : fakes_) {
    auto& s = f.state;
    const double a = s.speed_mps <= 0.0 && f.accel_mps2 < 0.0 ? 0.0 : f.accel_mps2;
    s.position_m += s.speed_mps * dt + a * dt * dt / 2.0;
    s.speed_mps = std::max(0.0, s.speed_mps + a * dt);
    s.accel_mps2 = a;
    if (s.target_lane != s.lane) {
      s.lateral_progress = std::min(1.0, s.lateral_progress + f.lateral_rate * dt);
      if (s.lateral_progress >= 1.0) {
        s.lane = s.target_lane;
        s.lateral_progress = 0.0;
      }
    }
  }
  publish_fakes();
  std::vector<VehicleState> states;
  for (const auto& [id, f] : fakes_) states.push_back(f.state);
  if (peer_state_) states.push_back(*peer_state_);
  referee_.judge(now_ + plan_.step, states);  // the time the fakes' new positions hold
}

void Counterpart::publish_fakes() {
  // Stamped with the time their positions hold, the end of the step, as a vehicle stamps its state (t_k+1).
  for (auto& [id, f] : fakes_) {
    if (!f.publishing) continue;
    f.state.stamp = now_ + plan_.step;
    ++f.state.seq;
    transport_.publish(f.state, now_);
  }
}

bool Counterpart::wait_for_peer(Duration bound) {
  return run_until(now_ + bound, [this] { return peer_state_.has_value(); });
}

void Counterpart::run_for(Duration d) {
  const Time until = now_ + d;
  while (now_ < until) step();
}

bool Counterpart::run_until(Time until, const std::function<bool()>& done) {
  while (now_ < until) {
    step();
    if (done()) return true;
  }
  return false;
}

transport::Status Counterpart::send(const Message& m) {
  referee_.observe(m);
  return transport_.publish(m, now_);
}

transport::Status Counterpart::send_raw(const Message& m) { return transport_.backend().write(m); }

Fake& Counterpart::fake(const VehicleId& id) { return fakes_.at(id); }

void Counterpart::start_lateral_move(const VehicleId& id, LaneIndex lane) {
  auto& s = fakes_.at(id).state;
  s.target_lane = lane;
  s.lateral_progress = 0.0;
}

std::vector<std::pair<Time, VehicleState>> Counterpart::peer_states() const {
  std::vector<std::pair<Time, VehicleState>> out;
  for (const auto& [at, s] : heard_of<VehicleState>()) {
    if (s.id == peer_) out.emplace_back(at, s);
  }
  return out;
}

std::optional<std::pair<Time, VehicleState>> Counterpart::peer_move_start() const {
  for (const auto& [at, s] : peer_states()) {
    if (s.target_lane != s.lane) return std::make_pair(at, s);
  }
  return std::nullopt;
}

std::vector<Violation> Counterpart::peer_violations() const {
  std::vector<Violation> out;
  for (const auto& v : referee_.violations()) {
    if (v.vehicle == peer_) out.push_back(v);
  }
  return out;
}

}  // namespace row::conform
