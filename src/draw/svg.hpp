// A minimal SVG writer: elements appended as text, attribute values and text escaped.
#pragma once

#include <string>

namespace mnemo::draw {

std::string xml_escape(const std::string& text);
std::string num(double v);  // at most two decimals, no trailing zeros
std::string rgb(int r, int g, int b);

class Svg {
 public:
  Svg(double width, double height);
  void raw(const std::string& element) { body_ += element, body_ += '\n'; }
  void text(double x, double y, const std::string& content, const std::string& attributes);
  std::string str() const;  // the whole document

 private:
  double width_, height_;
  std::string body_;
};

// Letters for the n-th event as the paper's Fig. 4 labels them: A ... Z, AA, AB, ...
std::string event_letter(std::size_t n);

}  // namespace mnemo::draw
