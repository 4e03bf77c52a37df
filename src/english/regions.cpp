#include "english/regions.hpp"

#include <algorithm>

namespace mnemo::english {

namespace {

void collect(const ExprPtr& e, std::vector<decompose::Locative>& out) {
  if (!e) return;
  if (e->kind == Expr::Locative && std::find(out.begin(), out.end(), e->locative) == out.end())
    out.push_back(e->locative);
  collect(e->a, out);
  collect(e->b, out);
}

}  // namespace

std::vector<decompose::Locative> collect_locatives(const std::vector<Sentence>& sentences) {
  std::vector<decompose::Locative> out;
  for (const auto& s : sentences) {
    for (const ExprPtr& e : {s.cond, s.cond2, s.req.expr, s.init_region, s.init_with}) collect(e, out);
    for (const ExprPtr& e : s.member_exprs) collect(e, out);  // a group's locative members
    for (const ExprPtr& e : s.places) collect(e, out);        // a mission pattern's places
  }
  return out;
}

bool decompose_option(const ltlmop::SpecFile& file) {
  auto it = file.compile_options.find("decompose");
  if (it == file.compile_options.end()) return true;
  return !(it->second == "False" || it->second == "false" || it->second == "0");
}

NameMeanings name_meanings(const decompose::Decomposition& d, const ltlmop::RegionEncoding& encoding) {
  NameMeanings out;
  for (const auto& name : d.names) {
    std::vector<Formula> now, next;
    for (int k : name.pieces) {
      now.push_back(encoding.in_region(k));
      next.push_back(encoding.in_region(k, true));
    }
    out.now.push_back(f_or(now));
    out.next.push_back(f_or(next));
  }
  return out;
}

}  // namespace mnemo::english
