// row areas: the right-of-way areas and gap requirements for one set of speeds, as one JSON object.
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "option_checks.hpp"
#include "row/model/areas.hpp"

namespace row::cli {
namespace {

constexpr const char* output_fields =
    R"(Output fields (metres unless stated; speeds in m/s; Params: Section 5.1 defaults):
  a_ego_brake_mps2         Eq 1-2/4-2: braking deceleration assumed for the ego as a follower
  a_f2_brake_mps2          Eq 6-2: braking deceleration assumed for f2
  forbidden_l1             Eq 4-1: F(l1,ego), l1's forbidden area behind it
  forbidden_l2             Eq 5-1: F(l2,ego), l2's forbidden area behind it
  forbidden_f2             Eq 6-1: F(f2,ego), f2's forbidden area ahead of it (rho_human)
  negotiable_boundary_f2   Eq 7: F(f2,ego)+N(f2,ego), outer edge of f2's negotiable area
  negotiable_f2            Eq 7 - Eq 6: N(f2,ego), the negotiable area alone
  rss_front_l1             RSS safe distance, ego (rho) behind l1
  rss_front_l2             RSS safe distance, ego (rho) behind l2
  rss_rear                 RSS safe distance, f2 (rho_human) behind the ego; equals Eq 7
  gap_new_negotiated       clear L2 gap (l2 rear to f2 front) the new strategy needs with consent (Eq 3):
                           forbidden_l2 + vehicle length + forbidden_f2
  gap_new_direct           the same without negotiation (Eq 2): forbidden_l2 + length + negotiable_boundary_f2
  gap_rss                  the RSS strategy's gap: rss_front_l2 + length + rss_rear)";

bool check_speed(const char* name, double v, const Params& p) {
  if (speed_in_range(v, p)) return true;
  std::cerr << "row areas: " << name << " = " << v << " m/s is not a speed in [0, v_max = " << p.v_max_mps << "] m/s\n";
  return false;
}

}  // namespace

void add_areas(CLI::App& app, Context& context) {
  struct Options {
    double v_ego = 20.0, v_l1 = 20.0, v_l2 = 20.0, v_f2 = 20.0;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("areas", "Print the forbidden and negotiable areas (Eq 1, 4-7) and RSS distances");
  cmd->footer(output_fields);
  const CLI::Validator speed = finite_in(0.0, Params{}.v_max_mps);
  cmd->add_option("--v-ego", options->v_ego, "speed of the merging vehicle, m/s")->capture_default_str()->check(speed);
  cmd->add_option("--v-l1", options->v_l1, "speed of the leader in the original lane, m/s")
      ->capture_default_str()
      ->check(speed);
  cmd->add_option("--v-l2", options->v_l2, "speed of the leader in the target lane, m/s")
      ->capture_default_str()
      ->check(speed);
  cmd->add_option("--v-f2", options->v_f2, "speed of the follower in the target lane, m/s")
      ->capture_default_str()
      ->check(speed);
  cmd->callback([options, &context] {
    const Params p;
    const Options& o = *options;
    if (!check_speed("--v-ego", o.v_ego, p) || !check_speed("--v-l1", o.v_l1, p) || !check_speed("--v-l2", o.v_l2, p) ||
        !check_speed("--v-f2", o.v_f2, p)) {
      context.exit_code = to_int(ExitCode::usage);
      return;
    }
    // Every value below exists: the speeds were checked above.
    const double f_l2 = *forbidden_l2(o.v_ego, o.v_l2, p);
    const double f_f2 = *forbidden_f2(o.v_ego, o.v_f2, p);
    const double fn_f2 = *negotiable_boundary_f2(o.v_ego, o.v_f2, p);
    const double rss_l2 = *rss_front(o.v_ego, o.v_l2, p);
    const double rss_f2 = *rss_rear(o.v_ego, o.v_f2, p);
    nlohmann::ordered_json j;
    j["v_ego_mps"] = o.v_ego;
    j["v_l1_mps"] = o.v_l1;
    j["v_l2_mps"] = o.v_l2;
    j["v_f2_mps"] = o.v_f2;
    j["a_ego_brake_mps2"] = *braking_deceleration(o.v_ego, p);
    j["a_f2_brake_mps2"] = *braking_deceleration(o.v_f2, p);
    j["forbidden_l1"] = *forbidden_l1(o.v_ego, o.v_l1, p);
    j["forbidden_l2"] = f_l2;
    j["forbidden_f2"] = f_f2;
    j["negotiable_boundary_f2"] = fn_f2;
    j["negotiable_f2"] = *negotiable_area_f2(o.v_ego, o.v_f2, p);
    j["rss_front_l1"] = *rss_front(o.v_ego, o.v_l1, p);
    j["rss_front_l2"] = rss_l2;
    j["rss_rear"] = rss_f2;
    j["gap_new_negotiated"] = f_l2 + p.vehicle_length_m + f_f2;
    j["gap_new_direct"] = f_l2 + p.vehicle_length_m + fn_f2;
    j["gap_rss"] = rss_l2 + p.vehicle_length_m + rss_f2;
    std::cout << j.dump(2) << '\n';
  });
}

}  // namespace row::cli
