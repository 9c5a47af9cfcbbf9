#include "bench/peer_report.hpp"

#include <nlohmann/json.hpp>

namespace row::bench {

std::string to_json(const PeerReport& report) {
  nlohmann::json j;
  j["id"] = report.id;
  j["neighbours_heard"] = report.neighbours_heard;
  j["all_heard_ns"] = report.all_heard_ns ? nlohmann::json(*report.all_heard_ns) : nlohmann::json(nullptr);
  j["refused"] = report.refused;
  nlohmann::json bins = nlohmann::json::array();
  for (const auto& [index, n] : report.ages.bins()) bins.push_back({index, n});
  j["age_bins"] = std::move(bins);
  return j.dump();
}

std::optional<PeerReport> parse_peer_report(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  try {
    PeerReport r;
    r.id = j.at("id").get<std::string>();
    r.neighbours_heard = j.at("neighbours_heard").get<std::int64_t>();
    if (!j.at("all_heard_ns").is_null()) r.all_heard_ns = j.at("all_heard_ns").get<std::int64_t>();
    r.refused = j.at("refused").get<std::uint64_t>();
    for (const auto& bin : j.at("age_bins"))
      r.ages.add_bin(bin.at(0).get<std::int64_t>(), bin.at(1).get<std::uint64_t>());
    return r;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace row::bench
