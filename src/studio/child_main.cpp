#include "studio/child_main.hpp"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <new>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "studio/child_memory.hpp"
#include "studio/child_process.hpp"
#include "studio/symbolic_child.hpp"
#include "synth/result_codec.hpp"

namespace mnemo::studio {

using nlohmann::json;

namespace {

// One frame of child_process.hpp's `frame` from `fd`, byte for byte (nothing read past it).
std::string read_frame(int fd) {
  std::string length;
  for (char c = 0; c != '\n';) {
    ssize_t n = ::read(fd, &c, 1);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0 || length.size() > 20) throw std::runtime_error("the studio sent no input");
    if (c != '\n') length += c;
  }
  std::string bytes(std::stoull(length), '\0');
  for (std::size_t done = 0; done < bytes.size();) {
    ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error("the studio's input was cut short");
    done += static_cast<std::size_t>(n);
  }
  return bytes;
}

std::string synthesize(const std::string& input) {
  const json j = json::parse(input);
  TaskFolder folder(j.at("folder").get<std::string>());
  TaskRequest request = task_request(j.at("request"));
  std::optional<RepairRequest> repair;
  if (j.at("repairs").get<bool>()) repair = RepairRequest{request.text, request.stay_there};
  return synthesis_work(compile_request(folder, request), j.at("with_controller"), j.at("symbolic"), j.at("max_controller"),
                        std::move(repair), request.strategy)();
}

// (Appended rather than operator+: GCC 12 warns falsely of an overlapping memcpy in "R" + ...)
std::string tagged(char tag, const std::string& text) {
  std::string out(1, tag);
  out.append(text);
  return out;
}

// The answer of a one-shot child: "R" and its bytes, or "E" and why not.
std::string answer(const std::string& kind, const std::string& input, std::size_t memory_bytes) {
  try {
    if (kind == "synthesize") return tagged('R', synthesize(input));
    if (kind == "echo") return tagged('R', input);
    if (kind == "hold")
      for (;;) ::pause();
    return tagged('E', "a studio child of an unknown kind '" + kind + "'");
  } catch (const std::bad_alloc&) {
    return tagged('E', "out of memory (the limit is " + std::to_string(memory_bytes >> 20) + " MiB)");
  } catch (const std::exception& e) {
    return tagged('E', e.what());
  }
}

}  // namespace

std::string synthesis_input(const TaskFolder& folder, const TaskRequest& request, bool with_controller, bool symbolic,
                            std::size_t max_controller, bool repairs) {
  json r = {{"path", request.path}, {"text", request.text}, {"stay_there", request.stay_there},
            {"strategy", strategy_name(request.strategy)}};
  if (request.regions_text) r["regions_text"] = *request.regions_text;
  return json{{"folder", folder.root().string()}, {"request", r}, {"with_controller", with_controller}, {"symbolic", symbolic},
              {"max_controller", max_controller}, {"repairs", repairs}}
      .dump();
}

int studio_child_main(const std::string& kind, pid_t parent, std::size_t memory_bytes) {
  // Not PR_SET_PDEATHSIG: it fires when the thread that started the child ends, and a run's
  // children outlive the thread that synthesized them.
  if (::getppid() != parent) return 1;
  std::thread([parent] {
    for (;;) {
      if (::getppid() != parent) _exit(1);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }).detach();
  limit_child_memory(memory_bytes);
  std::string input;
  try {
    input = read_frame(0);
  } catch (const std::exception& e) {
    send_fully(1, tagged('E', e.what()));
    return 1;
  }
  if (kind == "symbolic") {
    try {
      SynthesisResult r = decode_result(input);
      if (!r.symbolic) throw std::runtime_error("no symbolic controller in the input");
      serve_symbolic(*r.symbolic, 0);
    } catch (const std::bad_alloc&) {
      send_fully(1, json{{"error", "out of memory"}}.dump() + "\n");
    } catch (const std::exception& e) {
      send_fully(1, json{{"error", e.what()}}.dump() + "\n");
    }
    return 0;
  }
  send_fully(1, answer(kind, input, memory_bytes));
  return 0;
}

}  // namespace mnemo::studio
