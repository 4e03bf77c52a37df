#include "robot/line_channel.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/streambuf.hpp>
#include <boost/asio/write.hpp>

#include <chrono>
#include <csignal>
#include <cstring>
#include <istream>
#include <stdexcept>
#include <thread>

namespace mnemo::robot {

namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

std::chrono::milliseconds millis(double s) { return std::chrono::milliseconds(static_cast<long long>(s * 1000)); }

}  // namespace

struct LineChannel::Impl {
  net::io_context io;
  std::optional<tcp::socket> socket;
  std::optional<net::posix::stream_descriptor> to_child, from_child;
  net::streambuf buffer;
  pid_t child = -1;

  template <class Stream>
  std::optional<std::string> exchange(Stream& out, Stream& in, const std::string& line, double timeout, std::string& error) {
    boost::system::error_code ec;
    net::write(out, net::buffer(line), ec);
    if (ec) {
      error = "cannot send to the robot: " + ec.message();
      return std::nullopt;
    }
    std::optional<std::string> got;
    bool done = false;
    net::async_read_until(in, buffer, '\n', [&](boost::system::error_code e, std::size_t) {
      done = true;
      if (e) {
        error = e == net::error::eof ? "the robot closed the connection" : "cannot read from the robot: " + e.message();
        return;
      }
      std::istream is(&buffer);
      std::string text;
      std::getline(is, text);
      got = std::move(text);
    });
    io.restart();
    io.run_for(millis(timeout));
    if (!done) {
      in.cancel();
      io.restart();
      io.run();
      error = "no answer from the robot within " + std::to_string(timeout) + " s";
      return std::nullopt;
    }
    return got;
  }

  ~Impl() {
    if (child <= 0) return;
    to_child.reset();  // closes the child's standard input: a well-behaved robot exits
    from_child.reset();
    for (int sig : {0, SIGTERM, SIGKILL}) {
      if (sig != 0) kill(child, sig);
      for (int i = 0; i < 100; ++i) {
        if (waitpid(child, nullptr, WNOHANG) != 0) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
    waitpid(child, nullptr, 0);
  }
};

LineChannel::LineChannel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) { std::signal(SIGPIPE, SIG_IGN); }
LineChannel::~LineChannel() = default;

std::unique_ptr<LineChannel> LineChannel::spawn(const std::vector<std::string>& command, const std::string& folder) {
  int in[2], out[2], status[2];  // status: exec's failure, told to the parent through a close-on-exec pipe
  if (pipe2(in, O_CLOEXEC) != 0 || pipe2(out, O_CLOEXEC) != 0 || pipe2(status, O_CLOEXEC) != 0)
    throw std::runtime_error("cannot make pipes for the robot program");
  std::vector<char*> argv;
  for (const auto& a : command) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start the robot program");
  if (pid == 0) {
    dup2(in[0], 0);
    dup2(out[1], 1);
    if (!folder.empty() && chdir(folder.c_str()) != 0) _exit(126);
    execvp(argv[0], argv.data());
    const int e = errno;
    [[maybe_unused]] auto n = write(status[1], &e, sizeof e);
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  close(status[1]);
  int e = 0;
  const bool failed = read(status[0], &e, sizeof e) == static_cast<ssize_t>(sizeof e);
  close(status[0]);
  if (failed) {
    close(in[1]);
    close(out[0]);
    waitpid(pid, nullptr, 0);
    throw std::runtime_error("cannot run '" + command[0] + "': " + std::strerror(e));
  }
  auto impl = std::make_unique<Impl>();
  impl->child = pid;
  impl->to_child.emplace(impl->io, in[1]);
  impl->from_child.emplace(impl->io, out[0]);
  return std::unique_ptr<LineChannel>(new LineChannel(std::move(impl)));
}

std::unique_ptr<LineChannel> LineChannel::connect(const std::string& host, const std::string& port, double timeout_s) {
  auto impl = std::make_unique<Impl>();
  tcp::resolver resolver(impl->io);
  boost::system::error_code ec;
  auto endpoints = resolver.resolve(host, port, ec);
  if (ec) throw std::runtime_error("cannot resolve " + host + ": " + ec.message());
  impl->socket.emplace(impl->io);
  bool done = false;
  net::async_connect(*impl->socket, endpoints, [&](boost::system::error_code e, const tcp::endpoint&) {
    done = true;
    ec = e;
  });
  impl->io.run_for(millis(timeout_s));
  if (!done) {
    impl->socket->close();
    impl->io.restart();
    impl->io.run();
    throw std::runtime_error("no connection to " + host + ":" + port + " within " + std::to_string(timeout_s) + " s");
  }
  if (ec) throw std::runtime_error("cannot connect to " + host + ":" + port + ": " + ec.message());
  impl->socket->set_option(tcp::no_delay(true));
  return std::unique_ptr<LineChannel>(new LineChannel(std::move(impl)));
}

std::optional<nlohmann::json> LineChannel::request(const nlohmann::json& request, double timeout_s, std::string& error) {
  if (broken_) {
    error = "the link to the robot is broken";
    return std::nullopt;
  }
  const std::string line = request.dump() + "\n";
  std::optional<std::string> answer = impl_->socket ? impl_->exchange(*impl_->socket, *impl_->socket, line, timeout_s, error)
                                                    : impl_->exchange(*impl_->to_child, *impl_->from_child, line, timeout_s, error);
  if (!answer) {
    broken_ = true;  // a late answer would be taken for the next request's: the conversation is over
    return std::nullopt;
  }
  nlohmann::json j = nlohmann::json::parse(*answer, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error = "the robot's answer is not a JSON object: " + answer->substr(0, 200);
    return std::nullopt;
  }
  return j;
}

}  // namespace mnemo::robot
