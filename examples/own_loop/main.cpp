// own_loop: a program of a user's own on the installed row library (find_package(row)). Two vehicles, each with
// its own transport (Cyclone DDS or Fast DDS on loopback, or the in-process bus), driven by this program's own
// control loop through row::VehicleHost, the sans-I/O vehicle host that row's runners use too:
//
//   every step k (t = k * 0.1 s): drain what arrived -> host.hear(t, arrived) -> host.step(t, 0.1 s)
//                                 -> publish what it sends and its state -> wait until the other's state is here
//
// The ego (lane 1) changes into lane 2 in front of f2, negotiating if the gap needs it (Eq 2 / Eq 3).
//   own_loop [inproc|cyclonedds|fastdds] [domain]      exit 0: the ego completed its lane change
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "row/host/vehicle_host.hpp"
#include "row/transport/inproc.hpp"
#include "row/transport/transport.hpp"

namespace {

using row::transport::Transport;

struct Car {
  row::VehicleHost host;
  std::unique_ptr<Transport> transport;
  row::Time heard_until{};  // the stamp of the newest state of the other vehicle heard
};

std::unique_ptr<Transport> open(const std::string& vendor, const std::string& name, int domain,
                                const std::shared_ptr<row::transport::InprocBus>& bus) {
  row::transport::BackendConfig config;
  config.participant_name = name;
  config.domain_id = domain;
  auto opened = vendor == "inproc" ? Transport::open(vendor, config, bus) : Transport::open(vendor, config);
  if (auto* error = std::get_if<row::transport::Error>(&opened)) {
    std::fprintf(stderr, "own_loop: %s: %s\n", name.c_str(), error->message.c_str());
    return nullptr;
  }
  return std::move(std::get<std::unique_ptr<Transport>>(opened));
}

row::VehicleSetup setup(const char* id, row::LaneIndex lane, double x, bool merging) {
  row::VehicleSetup s;
  s.id = id;
  s.lane = lane;
  s.target_lane = merging ? 2 : lane;
  s.position_m = x;
  s.role = merging ? row::Role::merging : row::Role::driving;
  return s;
}

/// Drains `car`'s transport into its host.
void hear(Car& car, row::Time now) {
  std::vector<row::transport::Incoming> in;
  car.transport->drain(now, in);
  std::vector<row::Message> arrived;
  for (auto& item : in) {
    if (auto* m = std::get_if<row::Message>(&item)) {
      if (const auto* s = std::get_if<row::VehicleState>(m)) car.heard_until = std::max(car.heard_until, s->stamp);
      arrived.push_back(std::move(*m));
    }
  }
  car.host.hear(now, arrived);
}

/// Waits (at most 5 s of wall time) until `car` holds the other's state stamped `stamp`.
bool await_state(Car& car, row::Time stamp, row::Time now) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds{5};
  while (car.heard_until < stamp) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    car.transport->wait_for(std::chrono::milliseconds{10});
    hear(car, now);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string vendor = argc > 1 ? argv[1] : "inproc";
  const int domain = argc > 2 ? std::atoi(argv[2]) : 0;
  const row::Params params;  // the paper's defaults (Section 5.1)
  const row::Duration dt = std::chrono::milliseconds{100};
  auto bus = std::make_shared<row::transport::InprocBus>();
  Car cars[] = {{row::VehicleHost(setup("ego", 1, 30.0, true), params, row::Rng(1)), open(vendor, "ego", domain, bus)},
                {row::VehicleHost(setup("f2", 2, 0.0, false), params, row::Rng(2)), open(vendor, "f2", domain, bus)}};
  for (auto& c : cars) {
    if (!c.transport) return 2;
  }
  for (auto& c : cars) c.transport->publish(c.host.vehicle().state(), row::Time{0});  // the initial states
  for (auto& c : cars) {
    if (!await_state(c, row::Time{0}, row::Time{0})) return 3;
  }
  const auto& ego = *cars[0].host.vehicle().strategy();
  for (row::Time t{0}; t < std::chrono::seconds{30} && ego.stage() != row::Stage::completed; t += dt) {
    for (auto& c : cars) hear(c, t);  // both hear what arrived before either steps
    for (auto& c : cars) {
      const row::HostStep& out = c.host.step(t, dt);
      for (const auto& m : out.sent) c.transport->publish(m, t);
      c.transport->publish(c.host.vehicle().state(), t);
    }
    for (auto& c : cars) {
      if (!await_state(c, t + dt, t)) {
        std::fprintf(stderr, "own_loop: %s did not hear the other's state of %.1f s\n", c.host.id().c_str(),
                     row::to_seconds(t + dt));
        return 3;
      }
    }
  }
  const auto& state = cars[0].host.vehicle().state();
  std::printf("own_loop (%s): ego %s at %.1f s, lane %d, x %.1f m\n", vendor.c_str(), row::to_string(ego.stage()),
              row::to_seconds(state.stamp), state.lane, state.position_m);
  return ego.stage() == row::Stage::completed ? 0 : 1;
}
