// Who may use the studio: the checks every request passes, from its headers alone, before its body
// is read and before it reaches Studio::handle or a live run's WebSocket (docs/studio-api.md,
// "Who may call").
//
// As Jupyter's server does, and webpack-dev-server and Vite since their DNS-rebinding reports:
// - Host must name the studio (127.0.0.1, localhost, [::1] or the address it listens on, with its
//   port), so that a page reached through a name that a DNS rebinding pointed at 127.0.0.1 is refused;
// - an Origin that is not the studio's own is refused (a web page the user visits may send simple
//   POSTs, form submits and WebSocket upgrades without a CORS preflight);
// - the secret of this start, printed in the studio's URL, must come with the request: as the cookie
//   the studio sets when a request carries a good `?token=` (HttpOnly, SameSite=Strict: the page keeps
//   it without seeing it), as `?token=` itself, or as the header `Authorization: token SECRET`.
// The checks are in that order; the first that fails answers 403 and nothing changes.
#pragma once

#include <string>

namespace mnemo::studio {

struct GuardOptions {
  std::string token;            // "" : no secret asked (mnemo studio --no-token)
  std::string host = "127.0.0.1";  // the address listened on
  unsigned short port = 0;
};

// The headers the guard reads ("" when absent).
struct GuardRequest {
  std::string target;  // path and query
  std::string host, origin, authorization, cookie;
};

struct GuardVerdict {
  int status = 0;           // 0: allowed; else 403
  std::string message;      // why not
  std::string set_cookie;   // a Set-Cookie value to answer with ("" when none is needed)
  bool allowed() const { return status == 0; }
};

class RequestGuard {
 public:
  explicit RequestGuard(GuardOptions options);
  GuardVerdict check(const GuardRequest& request) const;
  const std::string& cookie_name() const { return cookie_; }

 private:
  bool host_allowed(const std::string& host) const;
  bool token_given(const GuardRequest& request, bool& in_query) const;

  GuardOptions options_;
  std::string cookie_;
  bool any_ip_ = false;  // listening on 0.0.0.0 or ::: any address literal names the studio
};

// A fresh secret: 24 random bytes (the system's getrandom, through std::random_device), in hex.
std::string new_token();
// 127.0.0.0/8, ::1 and localhost.
bool loopback_host(const std::string& host);

}  // namespace mnemo::studio
