// Issue #31's figures for `mnemo explain --fix`: on the unrealizable tasks of the corpus and the
// examples, and on realizable ones made unrealizable by deleting one assumption (every assumption
// sentence of every such task, one at a time), how often a checked repair is found, how often it is
// the deleted assumption or a weaker one (the deleted one implies it), and the time the repair
// search takes (after explain). Prints a Markdown table, then a summary line.
//
//   mnemo-repair-bench [TASK ...]   default: the corpus under MNEMO_SHARED_DIR (and the cases of its
//                                   unsynth_simple.spec, cut) and the examples
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "analysis/checks/game_support.hpp"
#include "analysis/explain.hpp"
#include "analysis/game_checks.hpp"
#include "analysis/repair.hpp"
#include "diag/diagnostic.hpp"
#include "io/text_file.hpp"
#include "unsynth_cases.hpp"

namespace fs = std::filesystem;
using namespace mnemo;
using namespace mnemo::analysis;

namespace {

std::vector<std::string> default_tasks() {
  std::vector<std::string> out;
  auto add_under = [&](const fs::path& root) {
    std::error_code ec;
    if (!fs::is_directory(root, ec)) return;
    for (const auto& e : fs::recursive_directory_iterator(root, ec)) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".spec" || ext == ".slugsin")) out.push_back(e.path().string());
    }
  };
  add_under(fs::path(MNEMO_SHARED_DIR) / "corpus" / "ltlmop");
  add_under(fs::path(MNEMO_SOURCE_DIR) / "examples");
  std::sort(out.begin(), out.end());
  // LTLMoP's unsynth_simple.spec holds one case uncommented and the others commented out: each case
  // is a task of its own too (as tests/analysis cuts them).
  const fs::path unsynth = fs::path(MNEMO_SHARED_DIR) / "corpus" / "ltlmop" / "unsynth" / "unsynth_simple.spec";
  std::error_code ec;
  if (fs::is_regular_file(unsynth, ec)) {
    const fs::path folder = fs::temp_directory_path() / ("mnemo-repair-bench-" + std::to_string(::getpid()));
    fs::create_directories(folder);
    for (const auto& c : testing::cut_unsynth_cases(unsynth.string(), folder)) out.push_back(c.path);
  }
  return out;
}

// Whether the deleted sentence's requirements imply the repair's assumptions (same kind only).
bool deleted_or_weaker(const Problem& with, int deleted, const Repair& r) {
  if (r.kind != Repair::Kind::Assumption) return false;
  SentenceGame sg(with);
  bdd safety = bddtrue, liveness = bddtrue;
  bool has_safety = false, has_liveness = false;
  for (Part part : {Part::EnvTrans, Part::EnvLiveness})
    for (std::size_t q = 0; q < with.spec[part].size(); ++q)
      if (with.spec[part][q].origin == deleted) {
        (part == Part::EnvTrans ? safety : liveness) &= sg.requirement(part, q);
        (part == Part::EnvTrans ? has_safety : has_liveness) = true;
      }
  bool ok = true;
  for (const MinedAssumption& a : r.assumptions) {
    if (a.liveness ? !has_liveness : !has_safety) return false;
    ok = ok && ((a.liveness ? liveness : safety) & !assumption_bdd(with, a)) == bddfalse;
  }
  return ok;
}

struct Row {
  std::string task, how;
  bool found = false, assumption = false, same_or_weaker = false, any_same_or_weaker = false;
  std::string first;
  double seconds = 0;
  std::vector<Repair> repairs;
};

Row repair_row(const Problem& p, const std::string& text, std::string task, std::string how) {
  Row row;
  row.task = std::move(task);
  row.how = std::move(how);
  const Explanation e = explain(p);
  const auto start = std::chrono::steady_clock::now();
  const RepairReport report = find_repairs(p, e, text, reread_as_file(p));
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  row.found = !report.repairs.empty();
  if (row.found) {
    const Repair& best = report.repairs.front();
    row.repairs = report.repairs;
    row.assumption = best.kind == Repair::Kind::Assumption;
    row.first = (row.assumption ? "" : "leave out: ") + best.sentences.front() + (best.sentences.size() > 1 ? " (+1)" : "");
  } else {
    row.first = report.assumptions_cannot_help ? "none: the robot's sentences conflict" : "none found";
  }
  return row;
}

std::string without_line(const std::string& text, int line) {
  std::istringstream in(text);
  std::string out;
  int n = 0;
  for (std::string l; std::getline(in, l);)
    if (++n != line) out += l + "\n";
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> tasks(argv + 1, argv + argc);
  if (tasks.empty()) tasks = default_tasks();
  std::vector<Row> rows;
  for (const std::string& task : tasks) {
    try {
      const Problem p = load_problem(task);
      const std::string text = read_text_file(task);
      const std::string name = fs::path(task).filename().string();
      bool real = false;
      {
        SentenceGame sg(p);
        real = realizable(sg.game(), p.semantics);
      }
      if (!real) {
        rows.push_back(repair_row(p, text, name, "unrealizable as written"));
        std::cerr << name << ": " << rows.back().first << "\n";
        continue;
      }
      const std::vector<bool> env = sentences_of(p, Side::Environment), sys = sentences_of(p, Side::System);
      for (int s = 0; s < p.num_sentences(); ++s) {
        if (!env[static_cast<std::size_t>(s)] || sys[static_cast<std::size_t>(s)]) continue;
        const int line = p.sentences[static_cast<std::size_t>(s)].where.line;
        const Problem q = problem_from_text(without_line(text, line), p.file, p.semantics);
        bool still = false;
        {
          SentenceGame sg(q);
          still = realizable(sg.game(), q.semantics);
        }
        if (still) continue;
        Row row = repair_row(q, without_line(text, line), name, fmt::format("without line {}", line));
        // The deleted sentence, for the comparison: the original task has it.
        for (std::size_t k = 0; k < row.repairs.size(); ++k) {
          const bool weaker = deleted_or_weaker(p, s, row.repairs[k]);
          if (k == 0) row.same_or_weaker = weaker;
          row.any_same_or_weaker = row.any_same_or_weaker || weaker;
        }
        std::cerr << name << " -" << line << ": " << row.first << "\n";
        rows.push_back(std::move(row));
      }
    } catch (const InputError& e) {
      std::cerr << task << ": skipped: " << e.what() << "\n";
    }
  }
  std::cout << "| task | made unrealizable | first repair | the deleted one or weaker: first / any shown | repairs | seconds |\n"
               "|---|---|---|---|---|---|\n";
  int found = 0, deleted_rows = 0, weaker = 0, any_weaker = 0;
  std::vector<double> times;
  for (const Row& r : rows) {
    const bool deleted = r.how != "unrealizable as written";
    std::string first = "`" + r.first + "`";
    for (std::size_t at = first.find('|'); at != std::string::npos; at = first.find('|', at + 2)) first.replace(at, 1, "\\|");
    std::cout << fmt::format("| {} | {} | {} | {} | {} | {:.2f} |\n", r.task, r.how, first,
                             deleted ? fmt::format("{} / {}", r.same_or_weaker ? "yes" : "no", r.any_same_or_weaker ? "yes" : "no") : "",
                             r.repairs.size(), r.seconds);
    found += r.found;
    deleted_rows += deleted;
    weaker += r.same_or_weaker;
    any_weaker += r.any_same_or_weaker;
    times.push_back(r.seconds);
  }
  std::sort(times.begin(), times.end());
  std::cout << fmt::format("\n{} tasks: a checked repair for {}; of the {} made by deleting an assumption, {} got it "
                           "back or a weaker one as the first repair, {} among the repairs shown; median {:.2f} s, max {:.2f} s\n",
                           rows.size(), found, deleted_rows, weaker, any_weaker, times.empty() ? 0 : times[times.size() / 2],
                           times.empty() ? 0 : times.back());
}
