#pragma once
/// @file
/// @brief Transport faults at the seam: seeded drop, delay, duplication and reordering of incoming samples, per
/// topic. Pure (time comes in, no clock, no threads): the in-process world and a `row vehicle` process put the same
/// receiver's samples through the same channel with the same seed, so a faulty run is as reproducible as a clean one.
///
/// Applied on the receiving side, after the lockstep accounting: the clock still hears every sample, the vehicle's
/// logic hears what the faulty channel lets through, when it lets it through.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "row/model/random.hpp"
#include "row/protocol/messages.hpp"

namespace row {

/// What happens to the samples of one topic.
struct TopicFaults {
  double drop = 0.0;       ///< probability a sample is lost
  double duplicate = 0.0;  ///< probability a sample arrives twice (the copy one delay later)
  double reorder = 0.0;    ///< probability a sample is held back by one extra delay step, behind later ones
  Duration delay{};        ///< every sample arrives this much later (lockstep: rounded up to whole steps)
  bool any() const noexcept { return drop > 0.0 || duplicate > 0.0 || reorder > 0.0 || delay.count() > 0; }
};

inline constexpr std::size_t faultable_topic_count = 5;  ///< state, intent, request, response, status

struct ChannelFaults {
  std::array<TopicFaults, faultable_topic_count> topics{};
  bool any() const noexcept;
  TopicFaults& of(Topic t);
  const TopicFaults& of(Topic t) const;
};

/// @return the topic named as in topic_name() ("row_vehicle_state") or by its short name ("vehicle_state").
std::optional<Topic> faultable_topic(std::string_view name) noexcept;

/// Counters of one faulty channel.
struct ChannelStats {
  std::uint64_t passed = 0, dropped = 0, duplicated = 0, delayed = 0, reordered = 0;
};

class FaultyChannel {
 public:
  /// @param step the granularity of delays (the lockstep period; 0: exact times).
  FaultyChannel(const ChannelFaults& faults, std::uint64_t seed, Duration step = {});

  /// Takes in a sample that arrived at `now` (clock ticks and step reports pass untouched).
  void push(const Message& m, Time now);
  /// Appends every held sample due at or before `now`, in due order (ties: arrival order).
  void pop_due(Time now, std::vector<Message>& out);

  const ChannelStats& stats() const noexcept { return stats_; }

 private:
  struct Held {
    Time due;
    std::uint64_t order;
    Message m;
  };
  Time later(Time now, Duration by) const noexcept;

  ChannelFaults faults_;
  Rng rng_;
  Duration step_;
  std::uint64_t next_order_ = 0;
  std::vector<Held> held_;
  ChannelStats stats_;
};

}  // namespace row
