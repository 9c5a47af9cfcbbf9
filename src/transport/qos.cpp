// The QoS of each topic, in one table. docs/transport.md gives the reasons.
#include "row/transport/backend.hpp"

namespace row::transport {

TopicQos qos_of(Topic t) noexcept {
  switch (t) {
    // Periodic state: only the newest sample matters (keep-last 1), but reliable, so that in lockstep every vehicle
    // hears each peer's state of step k before it computes step k+1.
    // Every topic is transient-local: a sample written before a reader matched (discovery is per endpoint and
    // finishes at different times for different topics) still reaches it, from the writer's history.
    case Topic::vehicle_state: return {true, true, 1};
    // The turn signal is a state too; transient-local so that a vehicle that joins late sees signals already on.
    case Topic::merge_intent: return {true, true, 1};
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

}  // namespace row::transport
