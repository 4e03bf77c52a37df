#include "synth/bdd_manager.hpp"

#include <algorithm>
#include <ctime>
#include <stdexcept>
#include <string>

namespace mnemo {

namespace {

bool g_alive = false;
int g_reorderings = 0;
int g_collections = 0;
int g_peak_table = 0;
double g_reorder_seconds = 0;
std::clock_t g_reorder_start = 0;

// BuDDy calls these from inside its operations; they only count, never print.
void on_collection(int pre, bddGbcStat* /*stat*/) {
  if (pre) ++g_collections;
}
void on_reorder(int pre) {
  if (pre) {
    ++g_reorderings;
    g_reorder_start = std::clock();
  } else {
    g_reorder_seconds += static_cast<double>(std::clock() - g_reorder_start) / CLOCKS_PER_SEC;
  }
}
void on_resize(int /*old_size*/, int new_size) { g_peak_table = std::max(g_peak_table, new_size); }
// The default handler prints and calls exit(); a library must not.
void on_error(int code) { throw BddError(std::string("BuDDy: ") + bdd_errstring(code)); }

// Measured on the slugsin corpus (bench/, CPU seconds): a table of 20 000 nodes beat 5 000 on the
// cinderella and factory specs (n6c2_13 >30 -> 0.8 s, n6c2_14 2.8 -> 0.6 s, factory 7x3_1_0 2.9 ->
// 0.4 s, n5c2_7 0.9 -> 0.1 s) at a small cost on amba_04 (1.0 -> 1.3 s). The operation cache follows
// the table (one entry per 2 nodes after each resize, starting at 50 000): a fixed 50 000 thrashed
// on the big tables of amba_05/07, moving_obstacle_32x32_12 and factory_5x5_2_1 (no verdict in the
// time limit before, 5-12 s now); 10 000 fixed thrashed everywhere. Growing the table when less than
// half of it is free after a collection means fewer collections, each of which clears the caches.
constexpr int kInitialNodes = 20000;
constexpr int kCacheSize = 50000;
constexpr int kCacheRatio = 2;
constexpr int kMaxIncrease = 1 << 20;
constexpr int kMinFreePercent = 50;

// Each proposition's pair of levels where `order` puts it; variables past the propositions (BuDDy's
// minimum of two) stay last.
void set_initial_order(const std::vector<int>& order, int num_props) {
  std::vector<char> placed(static_cast<std::size_t>(num_props), 0);
  bool permutation = static_cast<int>(order.size()) == num_props;
  for (int k : order) permutation = permutation && k >= 0 && k < num_props && !placed[static_cast<std::size_t>(k)]++;
  if (!permutation) throw std::invalid_argument("BddManager: the order is not a permutation of the propositions");
  std::vector<int> levels;
  for (int k : order) {
    levels.push_back(BddManager::unprimed(k));
    levels.push_back(BddManager::primed(k));
  }
  while (static_cast<int>(levels.size()) < bdd_varnum()) levels.push_back(static_cast<int>(levels.size()));
  bdd_setvarorder(levels.data());
}

}  // namespace

BddManager::BddManager(int num_props, const std::vector<int>& order, int initial_nodes) {
  if (g_alive) throw std::logic_error("BddManager: BuDDy is already initialized");
  int rc = bdd_init(std::max(kInitialNodes, initial_nodes), kCacheSize);
  if (rc < 0) throw BddError(std::string("BuDDy: ") + bdd_errstring(rc));
  g_reorderings = g_collections = 0;
  g_reorder_seconds = 0;
  g_peak_table = bdd_getallocnum();
  // bdd_init installs BuDDy's default hooks, so ours come after it.
  bdd_error_hook(on_error);
  bdd_gbc_hook(on_collection);
  bdd_reorder_hook(on_reorder);
  bdd_resize_hook(on_resize);
  try {
    bdd_setmaxincrease(kMaxIncrease);
    bdd_setminfreenodes(kMinFreePercent);
    bdd_setcacheratio(kCacheRatio);
    // BuDDy needs at least one variable; unused ones are harmless.
    bdd_setvarnum(std::max(2, 2 * num_props));
    // Before the blocks: BuDDy refuses a new order once there are any.
    if (!order.empty()) set_initial_order(order, num_props);
    for (int k = 0; k < num_props; ++k) bdd_intaddvarblock(unprimed(k), primed(k), BDD_REORDER_FIXED);
    bdd_autoreorder(BDD_REORDER_SIFT);
  } catch (...) {
    bdd_done();
    throw;
  }
  g_alive = true;
}

BddManager::~BddManager() {
  bdd_done();
  g_alive = false;
}

int BddManager::reorderings() const { return g_reorderings; }
double BddManager::reorder_seconds() const { return g_reorder_seconds; }
int BddManager::garbage_collections() const { return g_collections; }
int BddManager::peak_table_nodes() const { return std::max(g_peak_table, bdd_getallocnum()); }
long BddManager::produced_nodes() const {
  bddStat stat;
  bdd_stats(&stat);
  return stat.produced;
}

}  // namespace mnemo
