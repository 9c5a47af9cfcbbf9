// Fuzz target: scenario files (row::scenario::parse, the text of a file given to `row fleet`, `row vehicle` and
// `row scenario check`).
//
// Properties checked beyond "no crash, no hang, no sanitizer report":
//  - the same text gives the same result (parse is pure; the vehicles' seeds and order included);
//  - a parsed plan holds what its users rely on: at least one vehicle, unique valid ids, lanes 0..3, finite
//    positions, known vendors, step and until in range; problems always carry the file name and a message.
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <variant>

#include "fuzz_input.hpp"
#include "row/protocol/validation.hpp"
#include "row/scenario/scenario.hpp"

namespace {

bool same(const row::scenario::PlanOrProblems& a, const row::scenario::PlanOrProblems& b) {
  if (a.index() != b.index()) return false;
  if (const auto* pa = std::get_if<row::scenario::Plan>(&a)) {
    const auto& pb = std::get<row::scenario::Plan>(b);
    if (pa->vehicles.size() != pb.vehicles.size() || pa->seed != pb.seed || pa->step != pb.step) return false;
    for (std::size_t i = 0; i < pa->vehicles.size(); ++i) {
      const auto& va = pa->vehicles[i];
      const auto& vb = pb.vehicles[i];
      if (va.setup.id != vb.setup.id || va.seed != vb.seed || va.vendor != vb.vendor) return false;
      // NaN-free by the plan's own checks, so == is exact here.
      if (va.setup.position_m != vb.setup.position_m) return false;
    }
    return true;
  }
  const auto& qa = std::get<std::vector<row::scenario::Problem>>(a);
  const auto& qb = std::get<std::vector<row::scenario::Problem>>(b);
  if (qa.size() != qb.size()) return false;
  for (std::size_t i = 0; i < qa.size(); ++i) {
    if (to_string(qa[i]) != to_string(qb[i])) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto result = row::scenario::parse(text, "fuzz.textproto");
  ROW_FUZZ_CHECK(same(result, row::scenario::parse(text, "fuzz.textproto")));

  if (const auto* problems = std::get_if<std::vector<row::scenario::Problem>>(&result)) {
    ROW_FUZZ_CHECK(!problems->empty());
    for (const auto& p : *problems) {
      ROW_FUZZ_CHECK(p.file == "fuzz.textproto" && !p.message.empty() && p.line >= 0 && p.column >= 0);
    }
    return 0;
  }
  const auto& plan = std::get<row::scenario::Plan>(result);
  ROW_FUZZ_CHECK(!plan.vehicles.empty());
  ROW_FUZZ_CHECK(plan.step > row::Duration{} && plan.until > row::Duration{});
  ROW_FUZZ_CHECK(plan.domain_id >= 0 && plan.domain_id <= 232);
  std::set<std::string> ids;
  for (const auto& v : plan.vehicles) {
    ROW_FUZZ_CHECK(row::valid_vehicle_id(v.setup.id));
    ROW_FUZZ_CHECK(ids.insert(v.setup.id).second);
    ROW_FUZZ_CHECK(v.setup.lane >= 0 && v.setup.lane < 4);
    ROW_FUZZ_CHECK(std::isfinite(v.setup.position_m) && std::isfinite(v.setup.speed_mps));
    ROW_FUZZ_CHECK(v.vendor == "cyclonedds" || v.vendor == "fastdds" || v.vendor == "inproc");
  }
  return 0;
}
