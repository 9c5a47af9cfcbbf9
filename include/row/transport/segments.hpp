#pragma once
/// @file
/// @brief Road-segment partitions of the vehicle_state topic (BackendConfig::segment_length_m): the segment
/// arithmetic, the partition names, the sender check's parsing and the aggregation of per-segment peer events.
///
/// The road is cut into segments of segment_length_m metres: segment k holds positions [k * L, (k + 1) * L). A
/// vehicle in segment k publishes its VehicleState in the partition `s<k>.<id>` (id: BackendConfig::partition; `s<k>`
/// when that is empty, and then no sender check) and reads segments k-1, k and k+1 (each through the partitions
/// `s<j>` and `s<j>.*`). Every other topic keeps its partitions. A backend reads each segment with a reader (or a
/// partition) of its own, so a peer may be heard in up to three of them at once, and while it crosses a boundary in
/// two: SegmentPeers turns the per-segment alive/lost events into one event per peer (docs/transport.md).
///
/// Vendor-independent; no DDS type, no clock. SegmentPeers is thread-safe, the functions are pure.

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "row/transport/backend.hpp"

namespace row::transport {

/// Segments a vehicle reads: its own and one on each side.
inline constexpr int segments_read_count = 3;

/// @return the segment of `position_m` on a road cut every `segment_length_m` metres: floor(position / length),
///         saturated to [INT32_MIN + 1, INT32_MAX - 1] (so that k - 1 and k + 1 exist); 0 for a non-finite position
///         or a length that is not positive and finite.
std::int32_t segment_of(double position_m, double segment_length_m) noexcept;

/// @return the segments a vehicle in segment `k` reads: k - 1, k, k + 1 (k as segment_of saturates it).
std::array<std::int32_t, segments_read_count> segments_read(std::int32_t k) noexcept;

/// @return whether segment `j` is one that a vehicle in segment `k` reads (|j - k| <= 1).
bool reads_segment(std::int32_t k, std::int32_t j) noexcept;

/// @return the partition a vehicle `id` in segment `k` publishes its state in: "s<k>.<id>", or "s<k>" when id is
///         empty. Allocates.
std::string segment_writer_partition(std::int32_t k, std::string_view id);

/// @return the partitions through which segment `j` is read: "s<j>" and "s<j>.*" (the DDS wildcard; both vendors
///         match it with fnmatch semantics). Allocates.
std::array<std::string, 2> segment_reader_partitions(std::int32_t j);

/// @return the vehicle id of a segment partition name: what follows the first '.', or "" when there is no '.'
///         ("s3.car.1" -> "car.1"; "s3" -> ""). The sender check (Transport::drain) compares it with the sender.
std::string_view sender_of_segment_partition(std::string_view partition) noexcept;

/// @brief One peer event per peer out of the per-segment ones (thread-safe; the vendor's listener threads call it).
///
/// A peer is alive while at least one segment reader has it alive: the first segment to report it alive pushes
/// PeerEvent{id, true}; a segment reporting it lost pushes PeerEvent{id, false} only when no other segment still
/// has it (the handover across a boundary is silent). Events are pushed under the lock, so that the queue sees
/// them in the order the aggregate changed.
class SegmentPeers {
 public:
  explicit SegmentPeers(std::shared_ptr<IncomingQueue> queue) noexcept : queue_{std::move(queue)} {}

  /// @brief Segment `segment`'s reader saw peer `id` come alive (true) or be lost (false). Allocates.
  /// @return whether an event was pushed.
  bool report(std::int32_t segment, const VehicleId& id, bool alive);

  /// @brief Segment `segment` is no longer read (its reader was deleted): every peer alive only there is lost
  /// (it is out of range), in id order. Allocates.
  /// @return the number of PeerEvent{id, false} pushed.
  std::size_t drop_segment(std::int32_t segment);

  /// @return whether `id` is alive in any segment read.
  bool alive(const VehicleId& id) const;

 private:
  std::shared_ptr<IncomingQueue> queue_;
  mutable std::mutex mutex_;
  std::map<VehicleId, std::set<std::int32_t>> segments_of_;  // alive peers -> the segments that have them alive
};

/// @brief The hand-over of a vehicle's state writer from segment to segment, written once for both adapters (each
/// keeps its own vendor entities and asks this which to make and which to delete). Not thread-safe: an adapter
/// calls it under its segment lock.
///
/// A move to segment k makes k's writer current; the writer of the segment left is deleted after handover_writes
/// more samples written in k, so that a reader that hears both segments has matched the new writer before the old
/// one is disposed (the hand-over is then silent, SegmentPeers). A move back into a segment being left makes its
/// writer current again. A move whose readers were not all made is retried by the next move to the same segment.
class SegmentHandover {
 public:
  /// Samples written in the new segment before the writer of the segment left is deleted: 2 s at the vehicles'
  /// 20 Hz.
  static constexpr int handover_writes = 40;

  /// @return the current segment; none before the first move.
  std::optional<std::int32_t> current() const noexcept { return segment_; }
  /// @return whether a move to `k` has anything to do (another segment, or readers still missing).
  bool move_needed(std::int32_t k) const noexcept { return segment_ != k || readers_pending_; }
  /// The writer of `k` exists: `k` is current, the segment left starts retiring.
  void moved_to(std::int32_t k);
  /// The readers of the current segment's range are being made (begin) or all made (done).
  void readers_begin() noexcept { readers_pending_ = true; }
  void readers_done() noexcept { readers_pending_ = false; }
  /// @brief One sample was written in the current segment.
  /// @return the segments whose writers are to be deleted now, in segment order. Allocates when there are some.
  std::vector<std::int32_t> wrote();

 private:
  std::optional<std::int32_t> segment_;
  bool readers_pending_ = false;          // the last move did not make every reader of its range
  std::map<std::int32_t, int> retiring_;  // segment left -> samples before its writer is deleted
};

}  // namespace row::transport
