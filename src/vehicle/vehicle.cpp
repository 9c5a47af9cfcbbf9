#include "row/vehicle/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "row/model/areas.hpp"

namespace row {
namespace {

std::unique_ptr<ResponderPolicy> make_policy(const VehicleSetup& s) {
  switch (s.responder) {
    case ResponderKind::rational: return std::make_unique<RationalResponder>();
    case ResponderKind::probabilistic: return std::make_unique<ProbabilisticResponder>(s.consent_probability);
    case ResponderKind::human: return std::make_unique<HumanLikeResponder>(s.consent_probability);
  }
  return std::make_unique<RationalResponder>();
}

// How strongly a silent answer is shown: a mild deceleration (consent) or a clear acceleration (reject).
constexpr double silent_consent_accel_mps2 = -0.5;  // m/s^2
constexpr double silent_reject_accel_mps2 = 1.0;    // m/s^2

// Below this speed error the cruise controller is at its desired speed: a = 0 exactly. The geometric approach
// v' = v + 0.08 (v_d - v) stalls within a few dozen ulps of v_d (18 -> 20 m/s settles at 19.99999999999998), and
// the residual 1.7e-14 m/s^2 would read as accelerating to a requester whose tolerance is 0 (the paper's).
constexpr double cruise_deadband_mps = 1e-9;

double cruise_acceleration(double desired_mps, double speed_mps, const Params& p) {
  const double error = desired_mps - speed_mps;
  if (std::abs(error) < cruise_deadband_mps) return 0.0;
  return std::clamp(0.8 * error, -p.comfort_brake_mps2, p.a_max_accel_mps2);
}

}  // namespace

const char* to_string(Role r) noexcept { return r == Role::merging ? "merging" : "driving"; }

const char* to_string(ResponderKind k) noexcept {
  switch (k) {
    case ResponderKind::rational: return "rational";
    case ResponderKind::probabilistic: return "probabilistic";
    case ResponderKind::human: return "human";
  }
  return "unknown";
}

Vehicle::Vehicle(const VehicleSetup& setup, const Params& params, Rng rng, FaultAgent* fault)
    : setup_(setup), params_(params), rng_(rng), fault_(fault) {
  state_.id = setup.id;
  state_.position_m = setup.position_m;
  state_.lane = setup.lane;
  state_.target_lane = setup.lane;
  state_.speed_mps = setup.speed_mps;
  state_.negotiates = true;  // from the initial state on (docs/protocol.md 1.4): nothing granted, nothing to echo
  lateral_.lane = setup.lane;
  lateral_.target_lane = setup.lane;
  if (setup.role == Role::merging) {
    strategy_ = make_strategy(StrategySetup{setup.strategy, setup.id, setup.lane, setup.target_lane, params});
  }
  responder_ = std::make_unique<ResponderEndpoint>(setup.id, make_policy(setup));
}

Vehicle::~Vehicle() = default;
Vehicle::Vehicle(Vehicle&&) noexcept = default;
Vehicle& Vehicle::operator=(Vehicle&&) noexcept = default;

double Vehicle::driving_acceleration(Time now, const Perception& perceived) {
  const Params& p = params_;
  double a = cruise_acceleration(setup_.desired_speed_mps, state_.speed_mps, p);
  if (shown_answer_ && now < shown_until_ && (!fault_ || fault_->shows_silent_answers())) {
    a = *shown_answer_ == Answer::silent_reject ? silent_reject_accel_mps2 : std::min(a, silent_consent_accel_mps2);
  }
  // Keep out of the forbidden area of the vehicle ahead in this lane (a merging vehicle counts from the moment its
  // lateral move starts, A4), and of the vehicle this one granted its negotiable area to.
  // Where the others are by now, not where their newest states put them (samples lost or late).
  const auto reckoned = dead_reckoned(perceived, now, p);
  const Perception& seen = reckoned ? *reckoned : perceived;
  const Neighbours n = find_neighbours(state_, state_.lane, state_.lane, seen, p.search_horizon_m);
  return grant_limit(seen, std::min(a, follow_limit(state_, n.l1, p)));
}

double Vehicle::grant_limit(const Perception& perceived, double a) const {
  if (!responder_->granted_to()) return a;
  const auto it = perceived.find(*responder_->granted_to());
  if (it != perceived.end() && it->second.state.position_m > state_.position_m) {
    a = std::min(a, follow_limit(state_, &it->second, params_));
  }
  return a;
}

void Vehicle::answer_requests(Time now, const Perception& perceived, const std::vector<Message>& inbox,
                              std::vector<Message>& outbox) {
  for (const auto& m : inbox) {
    if (const auto* status = std::get_if<MergeStatus>(&m)) {
      responder_->on_status(*status);
      continue;
    }
    const auto* request = std::get_if<MergeRequest>(&m);
    if (!request) continue;
    ResponderContext c;
    c.own_speed_mps = state_.speed_mps;
    c.own_lane = state_.lane;
    c.own_target_lane = state_.target_lane;
    c.params = params_;
    if (const auto it = perceived.find(request->from); it != perceived.end()) {
      c.requester_speed_mps = it->second.state.speed_mps;
      c.gap_to_requester_m = gap_behind(it->second.state, state_, params_);
      c.requester_lane = it->second.state.lane;
    }
    if (auto response = responder_->on_request(*request, c, now, rng_)) outbox.emplace_back(*response);
    const auto answer = responder_->last_answer();
    if (request->to == setup_.id && answer && (*answer == Answer::silent_consent || *answer == Answer::silent_reject)) {
      shown_answer_ = answer;
      shown_until_ = now + params_.feedback_window;
    }
  }
}

void Vehicle::show_stance(Time now) {
  state_.negotiates = true;
  state_.grant_to = responder_->granted_to().value_or(VehicleId{});
  state_.grant_request = responder_->granted_request();
  const auto echo = responder_->echo(now, state_.seq);
  state_.echo_to = echo ? echo->to : VehicleId{};
  state_.echo_request = echo ? echo->request : 0;
  state_.echo_answer = echo ? echo->answer : EchoAnswer::none;
  state_.echo_reason = echo ? echo->reason : RejectReason::none;
  if (fault_) fault_->stance(now, state_);
}

double Vehicle::merging_acceleration(Time now, Duration dt, const Perception& perceived,
                                     const std::vector<Message>& inbox, std::vector<Message>& outbox) {
  StrategyInput in;
  in.now = now;
  in.dt_s = to_seconds(dt);
  in.ego = &state_;
  in.perceived = &perceived;
  in.intents = std::move(heard_intents_);  // heard before the wish to merge began, too
  heard_intents_.clear();
  for (const auto& m : inbox) {
    if (const auto* r = std::get_if<MergeResponse>(&m); r && r->to == setup_.id) in.responses.push_back(*r);
    if (const auto* i = std::get_if<MergeIntent>(&m)) in.intents.push_back(*i);
  }
  StrategyOutput out = strategy_->step(in);
  if (out.lateral == LateralCommand::start && !lateral_.moving()) {
    lateral_.target_lane = setup_.target_lane;
    lateral_.returning = false;
  } else if (out.lateral == LateralCommand::return_ && lateral_.moving()) {
    lateral_.returning = true;
  }
  return_speedup_ = lateral_.returning ? std::max(return_speedup_, out.lateral_speedup) : 1.0;
  for (auto& m : out.send) outbox.push_back(std::move(m));
  // A merging vehicle that granted its negotiable area keeps out of the grantee's forbidden area too.
  return grant_limit(perceived, out.accel_mps2);
}

void Vehicle::step(Time now, Duration dt, const Perception& perceived, const std::vector<Message>& inbox,
                   std::vector<Message>& outbox) {
  raw_extras_.clear();
  if (fault_) {
    fault_->hear(now, state_, perceived, inbox);
    if (fault_->liveness() != Liveness::alive) return;  // gone or frozen: no decision, no motion, no word
  }
  const double dt_s = to_seconds(dt);
  state_.stamp = now;
  std::vector<Message> sent;
  // A grantee whose state stream stopped cannot use the area, nor report that it is done with it: release it.
  if (const auto& owner = responder_->granted_to()) {
    const auto it = perceived.find(*owner);
    if (it == perceived.end() || !stream_fresh(it->second, now, params_)) responder_->release(*owner);
  }
  answer_requests(now, perceived, inbox, sent);
  const bool merging = strategy_ && now >= setup_.merge_after;
  if (strategy_ && !merging) {
    for (const auto& m : inbox) {
      if (const auto* i = std::get_if<MergeIntent>(&m)) heard_intents_.push_back(*i);
    }
  }
  double a = merging ? merging_acceleration(now, dt, perceived, inbox, sent) : driving_acceleration(now, perceived);
  if (fault_) {
    a = fault_->acceleration(now, state_, a);
    if (const auto lane = fault_->lane_change(now, state_); lane && !lateral_.moving() && *lane != lateral_.lane) {
      lateral_.target_lane = *lane;
      lateral_.returning = false;
    }
    fault_->filter(now, state_, sent);
    raw_extras_ = fault_->raw_extras(now, state_);
  }
  show_stance(now);
  for (auto& m : sent) outbox.push_back(std::move(m));

  a = clamp_acceleration(a, params_);
  const LongitudinalState x = advance(LongitudinalState(state_.position_m, state_.speed_mps), a, dt_s, params_);
  lateral_ = advance_lateral(lateral_, dt_s, params_, return_speedup_);
  state_.position_m = x(0);
  state_.speed_mps = x(1);
  state_.accel_mps2 = a;
  state_.lane = lateral_.lane;
  state_.target_lane = lateral_.target_lane;
  state_.lateral_progress = lateral_.progress;
  state_.stamp = now + dt;
  ++state_.seq;
}

}  // namespace row
