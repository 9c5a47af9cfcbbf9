#pragma once
// Text helpers of the experiments' reports and plot scripts (internal to row::experiment): number formats, the
// arms' titles and colours, gnuplot quoting and terminal.

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace row::experiment::text {

/// @return `x` with `decimals` fixed decimals, or in %g form for decimals < 0.
std::string fmt(int decimals, double x);

/// @return "RSS" or "new strategy, consent p = P".
std::string arm_title(const std::string& strategy, double p);

/// @return `s` as a gnuplot single-quoted string.
std::string quoted(const std::string& s);

/// @return the gnuplot lines choosing a PNG terminal of `width` x `height` (pngcairo when there is one).
std::string terminal(int width, int height);

/// @return the colour of arm `i`: RSS black, the new strategy from red (p = 0) to blue (p = 1).
const char* arm_colour(std::size_t i);

/// @return the rows grouped by arm in first-seen order (RSS first, then the new strategy by consent probability).
template <class Row>
std::vector<std::pair<std::string, std::vector<Row>>> by_arm(const std::vector<Row>& rows) {
  std::vector<std::pair<std::string, std::vector<Row>>> out;
  for (const auto& r : rows) {
    const std::string key = arm_title(r.strategy, r.consent_probability);
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& g) { return g.first == key; });
    if (it == out.end()) {
      out.push_back({key, {}});
      it = out.end() - 1;
    }
    it->second.push_back(r);
  }
  return out;
}

}  // namespace row::experiment::text
