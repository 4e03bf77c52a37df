#include "diag/diagnostic.hpp"

#include <algorithm>
#include <cctype>

namespace mnemo {

namespace {

const char* severity_word(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                  std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string render(const Diagnostic& d, std::string_view tool) {
  std::string out;
  const SourceLocation& w = d.where;
  if (w.file.empty() && !tool.empty()) {
    out += tool;
    out += ": ";
  } else if (!w.file.empty()) {
    out += w.file;
    if (w.line > 0) {
      out += ':';
      out += std::to_string(w.line);
      if (w.column > 0) {
        out += ':';
        out += std::to_string(w.column);
      }
    }
    out += ": ";
  }
  out += severity_word(d.severity);
  out += ": ";
  out += d.message;
  out += "\n";
  if (!w.text.empty()) {
    // Very long lines (slugs' generated formulas run to megabytes) are shown as a window around the
    // column, so the caret stays on screen.
    std::string text = w.text;
    int column = w.column;
    constexpr int kWindow = 120;
    if (static_cast<int>(text.size()) > kWindow) {
      int start = std::max(0, column - kWindow / 2);
      std::string lead = start > 0 ? "..." : "";
      text = lead + text.substr(static_cast<std::size_t>(start), kWindow) +
             (start + kWindow < static_cast<int>(w.text.size()) ? "..." : "");
      column = column - start + static_cast<int>(lead.size());
    }
    out += "    " + text + "\n";
    if (column > 0) {
      std::string caret = "    ";
      // Keep tabs so the caret lines up under tab-indented source.
      for (int i = 0; i + 1 < column && i < static_cast<int>(text.size()); ++i)
        caret += (text[static_cast<std::size_t>(i)] == '\t') ? '\t' : ' ';
      caret += '^';
      for (int i = 1; i < w.length; ++i) caret += '~';
      out += caret + "\n";
    }
  }
  for (const std::string& n : d.notes) out += "note: " + n + "\n";
  return out;
}

InputError::InputError(Diagnostic d) : std::runtime_error(d.message), diag_(std::move(d)) {}

InputError::InputError(SourceLocation where, std::string message, std::vector<std::string> notes)
    : InputError(Diagnostic{Severity::Error, std::move(where), std::move(message), std::move(notes)}) {}

std::string closest_name(const std::string& name, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, name.size() / 3) + 1;
  for (const std::string& k : known) {
    std::size_t dist = edit_distance(name, k);
    if (dist < best_d) {
      best_d = dist;
      best = k;
    }
  }
  return best;
}

}  // namespace mnemo
