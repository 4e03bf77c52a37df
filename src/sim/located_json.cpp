#include "sim/located_json.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace mnemo::sim {

// Built with += because GCC 12 sees a false -Wrestrict in "/" + std::string.
std::string member_pointer(std::string pointer, const std::string& key) {
  pointer += '/';
  for (char c : key) {
    if (c == '~') pointer += "~0";
    else if (c == '/') pointer += "~1";
    else pointer += c;
  }
  return pointer;
}

class JsonReader {
 public:
  JsonReader(LocatedJson& out) : out_(out), s_(out.text_) {}

  void read() {
    skip();
    out_.value_ = value("", 0);
    skip();
    if (i_ < s_.size()) fail("unexpected text after the JSON value", {"expected the end of the file"});
  }

 private:
  [[noreturn]] void fail(const std::string& message, std::vector<std::string> notes = {}) {
    throw InputError(out_.at_offset(i_, 1), message, std::move(notes));
  }
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
  }
  void expect(char c) {
    skip();
    if (i_ >= s_.size() || s_[i_] != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }

  nlohmann::json value(const std::string& ptr, int depth) {
    if (depth > 256) fail("JSON nested too deeply", {"expected at most 256 levels of objects and arrays"});
    skip();
    if (i_ >= s_.size()) fail("unexpected end of file", {"expected a JSON value"});
    char c = s_[i_];
    if (c == '{') return object(ptr, depth);
    if (c == '[') return array(ptr, depth);
    if (c == '"') return string();
    if (c == '-' || (c >= '0' && c <= '9')) return number();
    for (const char* word : {"true", "false", "null"}) {
      std::string w(word);
      if (s_.compare(i_, w.size(), w) == 0) {
        i_ += w.size();
        if (w == "null") return nullptr;
        return w == "true";
      }
    }
    fail("unexpected character in JSON", {"expected an object, array, string, number, true, false or null"});
  }

  nlohmann::json object(const std::string& ptr, int depth) {
    ++i_;
    nlohmann::json obj = nlohmann::json::object();
    skip();
    if (i_ < s_.size() && s_[i_] == '}') return ++i_, obj;
    for (;;) {
      skip();
      if (i_ >= s_.size() || s_[i_] != '"') fail("expected a quoted key");
      std::size_t key_at = i_;
      std::string key = string();
      std::string member = member_pointer(ptr, key);
      if (obj.contains(key)) throw InputError(out_.at_offset(key_at, static_cast<int>(i_ - key_at)), "duplicate key '" + key + "'");
      out_.keys_[member] = {key_at, static_cast<int>(i_ - key_at)};
      expect(':');
      skip();
      std::size_t at = i_;
      obj[key] = value(member, depth + 1);
      out_.values_[member] = {at, static_cast<int>(std::max<std::size_t>(1, i_ - at))};
      skip();
      if (i_ < s_.size() && s_[i_] == ',') {
        ++i_;
        continue;
      }
      if (i_ < s_.size() && s_[i_] == '}') return ++i_, obj;
      fail("expected ',' or '}' in an object");
    }
  }

  nlohmann::json array(const std::string& ptr, int depth) {
    ++i_;
    nlohmann::json arr = nlohmann::json::array();
    skip();
    if (i_ < s_.size() && s_[i_] == ']') return ++i_, arr;
    for (;;) {
      skip();
      std::string element = ptr + "/" + std::to_string(arr.size());
      std::size_t at = i_;
      arr.push_back(value(element, depth + 1));
      out_.values_[element] = {at, static_cast<int>(std::max<std::size_t>(1, i_ - at))};
      skip();
      if (i_ < s_.size() && s_[i_] == ',') {
        ++i_;
        continue;
      }
      if (i_ < s_.size() && s_[i_] == ']') return ++i_, arr;
      fail("expected ',' or ']' in an array");
    }
  }

  unsigned hex4() {
    if (i_ + 4 > s_.size()) fail("incomplete \\u escape");
    unsigned v = 0;
    for (int k = 0; k < 4; ++k) {
      char h = s_[i_++];
      v *= 16;
      if (h >= '0' && h <= '9') v += static_cast<unsigned>(h - '0');
      else if (h >= 'a' && h <= 'f') v += static_cast<unsigned>(h - 'a' + 10);
      else if (h >= 'A' && h <= 'F') v += static_cast<unsigned>(h - 'A' + 10);
      else fail("bad hexadecimal digit in a \\u escape");
    }
    return v;
  }

  static void utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) out += static_cast<char>(cp);
    else if (cp < 0x800) out += static_cast<char>(0xC0 | (cp >> 6)), out += static_cast<char>(0x80 | (cp & 0x3F));
    else if (cp < 0x10000)
      out += static_cast<char>(0xE0 | (cp >> 12)), out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F)),
          out += static_cast<char>(0x80 | (cp & 0x3F));
    else
      out += static_cast<char>(0xF0 | (cp >> 18)), out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F)),
          out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F)), out += static_cast<char>(0x80 | (cp & 0x3F));
  }

  std::string string() {
    ++i_;  // the opening quote
    std::string out;
    for (;;) {
      if (i_ >= s_.size()) fail("unterminated string", {"expected a closing '\"'"});
      char c = s_[i_];
      if (c == '"') {
        ++i_;
        return out;
      }
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string", {"expected it escaped"});
      if (c != '\\') {
        out += c;
        ++i_;
        continue;
      }
      if (++i_ >= s_.size()) fail("unterminated string");
      char e = s_[i_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned cp = hex4();
          if (cp >= 0xD800 && cp < 0xDC00 && s_.compare(i_, 2, "\\u") == 0) {
            i_ += 2;
            unsigned lo = hex4();
            if (lo < 0xDC00 || lo > 0xDFFF) fail("bad surrogate pair in a \\u escape");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          }
          utf8(out, cp);
          break;
        }
        default: --i_, fail("unknown escape in a string", {"expected one of \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\u"});
      }
    }
  }

  nlohmann::json number() {
    std::size_t start = i_;
    bool integral = true;
    if (s_[i_] == '-') ++i_;
    auto digits = [&] {
      std::size_t d = i_;
      while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') ++i_;
      if (i_ == d) fail("expected a digit");
    };
    digits();
    if (i_ < s_.size() && s_[i_] == '.') ++i_, digits(), integral = false;
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      ++i_;
      if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
      digits();
      integral = false;
    }
    const char* b = s_.data() + start;
    const char* e = s_.data() + i_;
    if (integral) {
      long long v = 0;
      auto r = std::from_chars(b, e, v);
      if (r.ec == std::errc() && r.ptr == e) return v;
    }
    double d = 0;
    auto r = std::from_chars(b, e, d);
    if (r.ec != std::errc() || !std::isfinite(d)) {
      i_ = start;
      fail("number out of range");
    }
    return d;
  }

  LocatedJson& out_;
  const std::string& s_;
  std::size_t i_ = 0;
};

LocatedJson::LocatedJson(const std::string& text, const std::string& file) : text_(text), file_(file) {
  JsonReader(*this).read();
}

SourceLocation LocatedJson::at_offset(std::size_t offset, int length) const {
  offset = std::min(offset, text_.size());
  std::size_t line_start = 0;
  if (offset > 0) {
    std::size_t nl = text_.rfind('\n', offset - 1);
    if (nl != std::string::npos) line_start = nl + 1;
  }
  int line = 1;
  for (std::size_t k = 0; k < line_start; ++k) line += text_[k] == '\n';
  std::size_t line_end = text_.find('\n', line_start);
  if (line_end == std::string::npos) line_end = text_.size();
  std::string line_text = text_.substr(line_start, line_end - line_start);
  if (!line_text.empty() && line_text.back() == '\r') line_text.pop_back();
  int len = std::max(1, std::min(length, static_cast<int>(line_end - offset)));
  return {file_, line, static_cast<int>(offset - line_start) + 1, len, line_text};
}

SourceLocation LocatedJson::at(const std::string& pointer) const {
  auto it = values_.find(pointer);
  if (it == values_.end()) return SourceLocation::whole_file(file_);
  return at_offset(it->second.offset, it->second.length);
}

SourceLocation LocatedJson::key_at(const std::string& pointer) const {
  auto it = keys_.find(pointer);
  if (it == keys_.end()) return at(pointer);
  return at_offset(it->second.offset, it->second.length);
}

// Typed fields.

using nlohmann::json;

void unknown_name(const SourceLocation& where, const std::string& what, const std::string& name,
                  const std::vector<std::string>& known, std::vector<std::string> extra) {
  std::vector<std::string> notes = std::move(extra);
  const std::string near = closest_name(name, known);
  if (!near.empty()) notes.insert(notes.begin(), "did you mean '" + near + "'?");
  notes.push_back(known.empty() ? "there is no " + what + " here" : "expected one of: " + fmt::format("{}", fmt::join(known, ", ")));
  throw InputError(where, "unknown " + what + " '" + name + "'", notes);
}

void JsonFields::fail(const std::string& ptr, const std::string& message, std::vector<std::string> notes) const {
  throw InputError(doc_.at(ptr), message, std::move(notes));
}

const json& JsonFields::object(const std::string& ptr, const json& v, const std::vector<std::string>& keys) const {
  if (!v.is_object()) fail(ptr, "expected an object here");
  for (auto it = v.begin(); it != v.end(); ++it)
    if (std::find(keys.begin(), keys.end(), it.key()) == keys.end())
      unknown_name(doc_.key_at(member_pointer(ptr, it.key())), "key", it.key(), keys);
  return v;
}

double JsonFields::number(const std::string& ptr, const json& v, double min, bool strictly_above) const {
  if (!v.is_number()) fail(ptr, "expected a number");
  const double d = v.get<double>();
  if (d < min || (strictly_above && d <= min))
    fail(ptr, "value " + v.dump() + " out of range",
         {fmt::format("expected a number {} {:g}", strictly_above ? "above" : "at least", min)});
  return d;
}

double JsonFields::any_number(const std::string& ptr, const json& v) const {
  if (!v.is_number()) fail(ptr, "expected a number");
  return v.get<double>();
}

bool JsonFields::boolean(const std::string& ptr, const json& v) const {
  if (!v.is_boolean()) fail(ptr, "expected true or false");
  return v.get<bool>();
}

std::string JsonFields::string(const std::string& ptr, const json& v) const {
  if (!v.is_string() || v.get<std::string>().empty()) fail(ptr, "expected a non-empty string");
  return v.get<std::string>();
}

std::string JsonFields::one_of(const std::string& ptr, const json& v, const std::vector<std::string>& allowed) const {
  std::string s = string(ptr, v);
  if (std::find(allowed.begin(), allowed.end(), s) == allowed.end()) unknown_name(doc_.at(ptr), "value", s, allowed);
  return s;
}

}  // namespace mnemo::sim
