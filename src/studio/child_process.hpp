// How the studio starts a child process: posix_spawn of the mnemo binary with the hidden
// subcommand `mnemo studio-child KIND` (studio/child_main.hpp), never fork.
//
// The server is threaded: a fork copies one thread and every lock the others held (the allocator's
// under AddressSanitizer: a forked child hung on one), so the studio's children are new programs
// instead. Each gets one end of a socket pair as its standard input and output, and nothing else
// of the server's (every other descriptor is closed in the child: its sockets would keep the port
// bound and connections open). The input is sent framed (`frame`), so that a child may answer on
// the same socket after reading it.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <string>

namespace mnemo::studio {

// The program the children run: /proc/self/exe (mnemo itself) unless a test program, which is not
// mnemo, names the built binary before any child starts.
void set_child_binary(std::string path);
std::string child_binary();

struct SpawnedChild {
  pid_t pid = -1;
  int socket = -1;  // ours of the pair: the child's standard input and output
};

// Starts `mnemo studio-child KIND --parent PID --memory BYTES`; throws std::system_error.
SpawnedChild spawn_child(const std::string& kind, std::size_t memory_bytes);

// "<length>\n<bytes>": how a child's input is sent (read back by child_main's read_frame).
std::string frame(const std::string& bytes);

// Sends everything (MSG_NOSIGNAL: a child that is gone is an error, not a SIGPIPE); false if the
// peer is gone.
bool send_fully(int fd, const std::string& data);

}  // namespace mnemo::studio
