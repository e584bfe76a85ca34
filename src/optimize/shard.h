#pragma once
// Shards: the domain box cut into N slabs along its first coordinate, so that N independent
// jobs (on any batch scheduler) certify one slab each; `pbound check` given all N proof logs
// confirms that the slabs tile the domain and takes the max of their bounds. Slab K (1-based)
// is [t_{K-1}, t_K] with t_k = lo + (hi - lo) k / N computed in double (t_0 = lo and t_N = hi
// exactly); whatever rounding gives, consecutive slabs share their edge exactly.
#include <string>
#include <utility>
#include <vector>

namespace pbound {

struct Shard {
  int k = 1, n = 1;  // 1 <= k <= n
};

// "K/N" with 1 <= K <= N <= 4096; throws InputError("--shard", ...) otherwise.
Shard parse_shard(const std::string& text);
std::string shard_text(const Shard& s);  // "shard K/N"
double shard_edge(double lo, double hi, int k, int n);
std::pair<std::vector<double>, std::vector<double>> shard_box(const std::vector<double>& lo, const std::vector<double>& hi,
                                                              const Shard& s);

}  // namespace pbound
