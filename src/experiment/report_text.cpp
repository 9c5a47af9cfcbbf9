#include "report_text.hpp"

#include <cstdio>
#include <sstream>

namespace row::experiment::text {

std::string fmt(int decimals, double x) {
  char buf[64];
  if (decimals < 0) {
    std::snprintf(buf, sizeof buf, "%g", x);
  } else {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  }
  return buf;
}

std::string arm_title(const std::string& strategy, double p) {
  return strategy == "rss" ? std::string("RSS") : "new strategy, consent p = " + fmt(-1, p);
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string terminal(int width, int height) {
  std::ostringstream os;
  os << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
     << "  set terminal pngcairo size " << width << "," << height << " noenhanced font 'Sans,13'\n"
     << "} else {\n"
     << "  set terminal png size " << width << "," << height << " noenhanced\n"
     << "}\n";
  return os.str();
}

const char* arm_colour(std::size_t i) {
  static const char* colours[] = {"#000000", "#d7301f", "#fc8d59", "#7fbf7b", "#1b7837", "#2166ac", "#762a83"};
  return colours[std::min<std::size_t>(i, 6)];
}

}  // namespace row::experiment::text
