#include "core/text.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace dpm {

namespace {
// Edit cost in half units: a change of case only costs half an edit, so that 'mmm' is closer to 'mm'
// than to 'Mm' (units are case-sensitive), while 'Plane' still matches 'plane'.
int halfEditDistance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = 2 * static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = 2 * static_cast<int>(j);
  auto cost = [](char x, char y) { return x == y ? 0 : (std::tolower(x) == std::tolower(y) ? 1 : 2); };
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min({d[i - 1][j] + 2, d[i][j - 1] + 2, d[i - 1][j - 1] + cost(a[i - 1], b[j - 1])});
      if (i > 1 && j > 1 && cost(a[i - 1], b[j - 2]) == 0 && cost(a[i - 2], b[j - 1]) == 0)
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 2);
    }
  }
  return d[n][m];
}
}  // namespace

int editDistance(const std::string& a, const std::string& b) { return (halfEditDistance(a, b) + 1) / 2; }

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  int bestDistance = 1 << 30;
  for (const auto& c : candidates) {
    const int dist = halfEditDistance(word, c);
    if (dist < bestDistance) {
      bestDistance = dist;
      best = c;
    }
  }
  // A suggestion is only useful when it is plausibly a typo: one edit for short words, then about one
  // edit per three letters, at least two ('plain' -> 'plane').
  const int allowed = word.size() <= 3 ? 1 : std::max(2, static_cast<int>(word.size()) / 3);
  return bestDistance <= 2 * allowed ? best : std::string();
}

std::string quotedList(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out += ", ";
    out += "'" + items[i] + "'";
  }
  return out.empty() ? "(none)" : out;
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string formatVector(const Vec3& v) {
  return "(" + formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " + formatNumber(v.z()) + ")";
}

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return {};
  const auto end = s.find_last_not_of(" \t\r\n");
  return s.substr(begin, end - begin + 1);
}

}  // namespace dpm
