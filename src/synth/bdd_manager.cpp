#include "synth/bdd_manager.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace mnemo {

namespace {

bool g_alive = false;
int g_reorderings = 0;
int g_collections = 0;
int g_peak_table = 0;

// BuDDy calls these from inside its operations; they only count, never print.
void on_collection(int pre, bddGbcStat* /*stat*/) {
  if (pre) ++g_collections;
}
void on_reorder(int pre) {
  if (pre) ++g_reorderings;
}
void on_resize(int /*old_size*/, int new_size) { g_peak_table = std::max(g_peak_table, new_size); }
// The default handler prints and calls exit(); a library must not.
void on_error(int code) { throw BddError(std::string("BuDDy: ") + bdd_errstring(code)); }

int knob(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}
const int kInitialNodes = knob("MNEMO_NODES", 5000);
const int kCacheSize = knob("MNEMO_CACHE", 50000);
const int kMaxIncrease = knob("MNEMO_MAXINC", 1 << 20);
const int kMinFree = knob("MNEMO_MINFREE", 50);
const int kCacheRatio = knob("MNEMO_CACHERATIO", 0);
const int kBlockFixed = knob("MNEMO_FIXED", 1);

}  // namespace

BddManager::BddManager(int num_props) {
  if (g_alive) throw std::logic_error("BddManager: BuDDy is already initialized");
  int rc = bdd_init(kInitialNodes, kCacheSize);
  if (rc < 0) throw BddError(std::string("BuDDy: ") + bdd_errstring(rc));
  g_alive = true;
  g_reorderings = g_collections = 0;
  g_peak_table = bdd_getallocnum();
  bdd_error_hook(on_error);
  bdd_gbc_hook(on_collection);
  bdd_reorder_hook(on_reorder);
  bdd_resize_hook(on_resize);
  bdd_setmaxincrease(kMaxIncrease);
  bdd_setminfreenodes(kMinFree);
  if (kCacheRatio) bdd_setcacheratio(kCacheRatio);
  // BuDDy needs at least one variable; unused ones are harmless.
  bdd_setvarnum(std::max(2, 2 * num_props));
  for (int k = 0; k < num_props; ++k) bdd_intaddvarblock(unprimed(k), primed(k), kBlockFixed ? BDD_REORDER_FIXED : BDD_REORDER_FREE);
  bdd_autoreorder(BDD_REORDER_SIFT);
}

BddManager::~BddManager() {
  bdd_done();
  g_alive = false;
}

int BddManager::reorderings() const { return g_reorderings; }
int BddManager::garbage_collections() const { return g_collections; }
int BddManager::peak_table_nodes() const { return std::max(g_peak_table, bdd_getallocnum()); }

}  // namespace mnemo
