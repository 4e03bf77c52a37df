// The children's side of studio/child_process.hpp: `mnemo studio-child KIND --parent PID --memory
// BYTES` reads its framed input on standard input and answers on standard output (one socket).
//
//   synthesize  input: synthesis_input(...); compiles the task again from the same request (the
//               folder's files, the edited texts) and runs synthesis_work (studio/synthesis_job.hpp);
//               answers "R" and the work's bytes, or "E" and why it failed (ChildJob reads them)
//   symbolic    input: the symbolic controller in synth/result_codec's bytes; then answers
//               SymbolicChild's requests, a JSON line each (studio/symbolic_child.hpp)
//   echo        answers "R" and its input; hold: reads its input and waits to be killed (the runner's
//               own tests: its deadline, cancel, a child killed mid-work)
//
// Before any work the child bounds its memory (studio/child_memory.hpp) and watches its parent: it
// ends itself within 0.1 s of the server's end, whichever thread started it.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>

#include "studio/compile_view.hpp"
#include "studio/synthesis_job.hpp"
#include "studio/task_folder.hpp"

namespace mnemo::studio {

// The input of a `synthesize` child.
// `repairs`: an unrealizable answer lists the repairs of the request's text, compiled as it asks
// (synthesis_work's RepairRequest).
std::string synthesis_input(const TaskFolder& folder, const TaskRequest& request, bool with_controller, bool symbolic = false,
                            std::size_t max_controller = kMaxLiveController, bool repairs = false);

// The whole life of a child; returns its exit code.
int studio_child_main(const std::string& kind, pid_t parent, std::size_t memory_bytes);

}  // namespace mnemo::studio
