// The QoS of each topic, in one table. docs/transport.md gives the reasons.
#include "row/transport/backend.hpp"

namespace row::transport {

TopicQos qos_of(Topic t) noexcept {
  switch (t) {
    // Every topic is reliable and transient-local: a sample written before a reader matched (discovery is per
    // endpoint and finishes at different times for different topics) still reaches it, from the writer's history.
    //
    // Periodic state: the newest sample is what matters, but keep-last 4, not 1: in lockstep a fast vehicle may
    // write its state of step k+1 before a slow peer has received (acknowledged) its state of step k, and with
    // depth 1 the writer would replace the unacknowledged sample and the peer would never get it.
    case Topic::vehicle_state: return {true, true, 4};
    // The turn signal is a state too (a vehicle that joins late sees signals already on); the same depth reasoning.
    case Topic::merge_intent: return {true, true, 4};
    // Negotiation messages must not be lost within the 3 s feedback window: reliable, and deep enough per
    // requester that a burst (request, cancel, retry) is never overwritten before it is read.
    case Topic::merge_request: return {true, true, 16};
    case Topic::merge_response: return {true, true, 16};
    case Topic::merge_status: return {true, true, 16};
    // Lockstep control: reliable; one tick is outstanding at a time, each vehicle reports once per step.
    case Topic::clock_tick: return {true, true, 4};
    case Topic::step_report: return {true, true, 4};
  }
  return {};
}

TopicQos reader_qos_of(Topic t, const BackendConfig& config) noexcept {
  // Outside lockstep the newest state supersedes the old: a best-effort reader of a reliable writer matches (RxO:
  // offered reliable >= requested best effort, offered transient-local >= requested volatile), sends no ACKNACK
  // and is sent no HEARTBEAT, and the writer keeps serving its reliable readers as before.
  if (t == Topic::vehicle_state && config.best_effort_state) return {false, false, 1};
  return qos_of(t);
}

}  // namespace row::transport
