#include "studio/request_guard.hpp"

#include <boost/asio/ip/address.hpp>

#include <algorithm>
#include <cctype>
#include <random>

#include <fmt/format.h>

namespace mnemo::studio {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// A comparison whose time does not depend on where the texts first differ.
bool same_secret(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d |= static_cast<unsigned char>(a[i] ^ b[i]);
  return d == 0;
}

std::string bracketed(const std::string& host) { return host.find(':') != std::string::npos ? "[" + host + "]" : host; }

bool ip_literal(std::string name) {
  if (name.size() > 2 && name.front() == '[' && name.back() == ']') name = name.substr(1, name.size() - 2);
  boost::system::error_code ec;
  boost::asio::ip::make_address(name, ec);
  return !ec;
}

// The value of `key` in a query string or a Cookie header (pairs split by `separator`), or "".
std::string pair_value(const std::string& text, const std::string& key, char separator) {
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find(separator, begin);
    if (end == std::string::npos) end = text.size();
    std::string pair = text.substr(begin, end - begin);
    std::size_t first = pair.find_first_not_of(' ');
    if (first != std::string::npos) pair = pair.substr(first);
    if (pair.starts_with(key + "=")) return pair.substr(key.size() + 1);
    begin = end + 1;
  }
  return {};
}

}  // namespace

std::string new_token() {
  std::random_device random;
  std::string out;
  for (int i = 0; i < 6; ++i) out += fmt::format("{:08x}", random());
  return out;
}

bool loopback_host(const std::string& host) {
  if (lower(host) == "localhost") return true;
  boost::system::error_code ec;
  auto address = boost::asio::ip::make_address(host, ec);
  return !ec && address.is_loopback();
}

RequestGuard::RequestGuard(GuardOptions options)
    : options_(std::move(options)), cookie_("mnemo_token_" + std::to_string(options_.port)) {
  boost::system::error_code ec;
  auto address = boost::asio::ip::make_address(options_.host, ec);
  any_ip_ = !ec && address.is_unspecified();
}

bool RequestGuard::host_allowed(const std::string& host) const {
  std::string h = lower(host);
  if (h.empty()) return false;
  std::size_t colon = h.rfind(':');
  if (colon == std::string::npos || (h.front() == '[' && h.back() == ']')) return false;  // the port is part of the name
  std::string name = h.substr(0, colon), port = h.substr(colon + 1);
  if (port != std::to_string(options_.port)) return false;
  if (name == "127.0.0.1" || name == "localhost" || name == "[::1]" || name == lower(bracketed(options_.host))) return true;
  // Beyond this machine on every address: an address literal cannot be a rebound name.
  return any_ip_ && ip_literal(name);
}

bool RequestGuard::token_given(const GuardRequest& request, bool& in_query) const {
  in_query = false;
  if (std::size_t q = request.target.find('?'); q != std::string::npos &&
                                               same_secret(pair_value(request.target.substr(q + 1), "token", '&'), options_.token)) {
    in_query = true;
    return true;
  }
  if (same_secret(pair_value(request.cookie, cookie_, ';'), options_.token)) return true;
  const std::string& a = request.authorization;
  for (const char* scheme : {"token ", "Token ", "Bearer "})
    if (a.starts_with(scheme) && same_secret(a.substr(std::char_traits<char>::length(scheme)), options_.token)) return true;
  return false;
}

GuardVerdict RequestGuard::check(const GuardRequest& request) const {
  if (!host_allowed(request.host))
    return {403, fmt::format("the Host '{}' does not name this studio (127.0.0.1:{} does): a page reached by another name "
                             "(DNS rebinding) may not use it",
                             request.host, options_.port),
            {}};
  if (!request.origin.empty() && lower(request.origin) != "http://" + lower(request.host))
    return {403, fmt::format("requests from the page at '{}' are refused: only the studio's own page (http://{}) may use it",
                             request.origin, request.host),
            {}};
  if (options_.token.empty()) return {};
  bool in_query = false;
  if (!token_given(request, in_query))
    return {403, "this request does not carry the studio's secret: open the address `mnemo studio` printed (it ends "
                 "with ?token=...), or send the header 'Authorization: token SECRET' (docs/studio-api.md)",
            {}};
  GuardVerdict ok;
  if (in_query && !same_secret(pair_value(request.cookie, cookie_, ';'), options_.token))
    ok.set_cookie = cookie_ + "=" + options_.token + "; Path=/; HttpOnly; SameSite=Strict";
  return ok;
}

}  // namespace mnemo::studio
