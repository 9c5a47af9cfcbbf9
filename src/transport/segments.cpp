#include "row/transport/segments.hpp"

#include <cmath>
#include <limits>
#include <utility>

namespace row::transport {
namespace {

constexpr std::int32_t lowest_segment = std::numeric_limits<std::int32_t>::min() + 1;
constexpr std::int32_t highest_segment = std::numeric_limits<std::int32_t>::max() - 1;

}  // namespace

std::int32_t segment_of(double position_m, double segment_length_m) noexcept {
  if (!std::isfinite(position_m) || !std::isfinite(segment_length_m) || segment_length_m <= 0.0) {
    return 0;
  }
  const double k = std::floor(position_m / segment_length_m);
  if (!(k > static_cast<double>(lowest_segment))) {
    return lowest_segment;
  }
  if (!(k < static_cast<double>(highest_segment))) {
    return highest_segment;
  }
  return static_cast<std::int32_t>(k);
}

std::array<std::int32_t, segments_read_count> segments_read(std::int32_t k) noexcept {
  const std::int32_t c = k < lowest_segment ? lowest_segment : (k > highest_segment ? highest_segment : k);
  return {c - 1, c, c + 1};
}

bool reads_segment(std::int32_t k, std::int32_t j) noexcept {
  const std::int64_t d = static_cast<std::int64_t>(j) - static_cast<std::int64_t>(k);
  return d >= -1 && d <= 1;
}

std::string segment_writer_partition(std::int32_t k, std::string_view id) {
  std::string name = "s" + std::to_string(k);
  if (!id.empty()) {
    name += '.';
    name += id;
  }
  return name;
}

std::array<std::string, 2> segment_reader_partitions(std::int32_t j) {
  std::string plain = "s" + std::to_string(j);
  std::string any = plain + ".*";
  return {std::move(plain), std::move(any)};
}

std::string_view sender_of_segment_partition(std::string_view partition) noexcept {
  const std::size_t dot = partition.find('.');
  if (dot == std::string_view::npos) {
    return {};
  }
  return partition.substr(dot + 1);
}

bool SegmentPeers::report(std::int32_t segment, const VehicleId& id, bool alive) {
  const std::lock_guard<std::mutex> lock{mutex_};
  if (alive) {
    auto [it, added] = segments_of_.try_emplace(id);
    const bool was_alive = !added;
    it->second.insert(segment);
    if (!was_alive) {
      queue_->push(PeerEvent{id, true});
      return true;
    }
    return false;
  }
  auto it = segments_of_.find(id);
  if (it == segments_of_.end() || it->second.erase(segment) == 0 || !it->second.empty()) {
    return false;
  }
  segments_of_.erase(it);
  queue_->push(PeerEvent{id, false});
  return true;
}

std::size_t SegmentPeers::drop_segment(std::int32_t segment) {
  const std::lock_guard<std::mutex> lock{mutex_};
  std::size_t lost = 0;
  for (auto it = segments_of_.begin(); it != segments_of_.end();) {
    if (it->second.erase(segment) > 0 && it->second.empty()) {
      queue_->push(PeerEvent{it->first, false});
      ++lost;
      it = segments_of_.erase(it);
    } else {
      ++it;
    }
  }
  return lost;
}

bool SegmentPeers::alive(const VehicleId& id) const {
  const std::lock_guard<std::mutex> lock{mutex_};
  return segments_of_.count(id) > 0;
}

void SegmentHandover::moved_to(std::int32_t k) {
  retiring_.erase(k);  // back into a segment it was leaving: its writer is current again
  if (segment_ && *segment_ != k) retiring_[*segment_] = handover_writes;
  segment_ = k;
}

std::vector<std::int32_t> SegmentHandover::wrote() {
  std::vector<std::int32_t> done;
  for (auto it = retiring_.begin(); it != retiring_.end();) {
    if (--it->second > 0) {
      ++it;
      continue;
    }
    done.push_back(it->first);
    it = retiring_.erase(it);
  }
  return done;
}

}  // namespace row::transport
