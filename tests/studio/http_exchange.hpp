// One HTTP/1.1 request over a connected socket (kept open), with exactly the headers given, and its answer:
// what the studio's tests (studio_client.hpp, test_studio_guard.cpp) and its bench
// (bench/studio_timing.cpp) send to a real server on 127.0.0.1. Blocking: the caller bounds the
// socket's timeouts.
#pragma once

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include <string>
#include <utility>
#include <vector>

namespace mnemo::testing {

struct HttpReply {
  int status = 0;
  std::string body, content_type, set_cookie;
};

using HttpHeaders = std::vector<std::pair<std::string, std::string>>;

inline HttpReply http_exchange(boost::asio::ip::tcp::socket& socket, const std::string& method, const std::string& target,
                               const HttpHeaders& headers, const std::string& body = "") {
  namespace http = boost::beast::http;
  http::request<http::string_body> request(http::string_to_verb(method), target, 11);
  for (const auto& [name, value] : headers) request.set(name, value);
  request.body() = body;
  request.prepare_payload();
  http::write(socket, request);
  boost::beast::flat_buffer buffer;
  http::response_parser<http::string_body> parser;
  parser.body_limit(64 << 20);
  http::read(socket, buffer, parser);
  auto response = parser.release();
  return {static_cast<int>(response.result_int()), response.body(), std::string(response[http::field::content_type]),
          std::string(response[http::field::set_cookie])};
}

}  // namespace mnemo::testing
