#include "optimize/shard.h"

#include <regex>

#include "exact/input_error.h"

namespace pbound {

Shard parse_shard(const std::string& text) {
  static const std::regex form("([0-9]{1,4})/([0-9]{1,4})");
  std::smatch m;
  if (!std::regex_match(text, m, form)) throw InputError("--shard", "must be K/N with integers 1 <= K <= N, got '" + text + "'");
  Shard s{std::stoi(m[1]), std::stoi(m[2])};
  if (s.n < 1 || s.n > 4096) throw InputError("--shard", "N must be in [1, 4096], got " + std::to_string(s.n));
  if (s.k < 1 || s.k > s.n)
    throw InputError("--shard", "K must be in [1, N = " + std::to_string(s.n) + "], got " + std::to_string(s.k));
  return s;
}

std::string shard_text(const Shard& s) { return "shard " + std::to_string(s.k) + "/" + std::to_string(s.n); }

double shard_edge(double lo, double hi, int k, int n) {
  if (k == 0) return lo;
  if (k == n) return hi;
  return lo + (hi - lo) * k / n;
}

std::pair<std::vector<double>, std::vector<double>> shard_box(const std::vector<double>& lo, const std::vector<double>& hi,
                                                              const Shard& s) {
  std::vector<double> a = lo, b = hi;
  a[0] = shard_edge(lo[0], hi[0], s.k - 1, s.n);
  b[0] = shard_edge(lo[0], hi[0], s.k, s.n);
  return {a, b};
}

}  // namespace pbound
