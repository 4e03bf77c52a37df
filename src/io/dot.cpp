#include "io/dot.hpp"

#include <algorithm>

namespace mnemo {

namespace {

// Graphviz HTML labels: names are the user's, so escape what HTML would read as markup.
std::string html_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string true_names(const Controller& c, const ControllerState& s, std::size_t from, std::size_t to) {
  std::string out;
  for (std::size_t v = from; v < to && v < s.valuation.size(); ++v) {
    if (!s.valuation[v]) continue;
    if (!out.empty()) out += ", ";
    out += html_escaped(c.variables[v]);
  }
  return out.empty() ? "-" : out;
}

}  // namespace

std::string write_dot(const Controller& controller) {
  std::string out = "digraph controller {\n  node [shape=box, fontname=\"Helvetica\"];\n";
  std::size_t inputs = std::min(controller.num_inputs, controller.variables.size());
  for (std::size_t s = 0; s < controller.states.size(); ++s) {
    const ControllerState& state = controller.states[s];
    bool initial = std::find(controller.initial.begin(), controller.initial.end(), static_cast<int>(s)) !=
                   controller.initial.end();
    std::string label = "<b>" + std::to_string(s) + "</b> (rank " + html_escaped(state.rank.empty() ? "0" : state.rank) + ")";
    std::size_t n = controller.variables.size();
    if (inputs > 0) {
      label += "<br/><font color=\"blue\">in: " + true_names(controller, state, 0, inputs) + "</font>";
      label += "<br/>out: " + true_names(controller, state, inputs, n);
    } else {
      label += "<br/>" + true_names(controller, state, 0, n);
    }
    out += "  s" + std::to_string(s) + " [label=<" + label + ">" + (initial ? ", penwidth=3" : "") + "];\n";
    if (initial) {
      out += "  init" + std::to_string(s) + " [shape=point, style=invis];\n";
      out += "  init" + std::to_string(s) + " -> s" + std::to_string(s) + ";\n";
    }
  }
  for (std::size_t s = 0; s < controller.states.size(); ++s)
    for (int t : controller.states[s].successors) out += "  s" + std::to_string(s) + " -> s" + std::to_string(t) + ";\n";
  out += "}\n";
  return out;
}

}  // namespace mnemo
