#pragma once
/// \file viewer/static_server.hpp
/// An HTTP server for the viewer's files: GET and HEAD only, on the loopback interface, nothing
/// outside its folder. The library behind it (cpp-httplib) stays out of this header.

#include <atomic>
#include <functional>
#include <string>

namespace nspg::viewer {

/// The file a request target names inside `root` ("/" is "/index.html"; the query is
/// ignored; %XX decoded), or "" when it is refused: not absolute, a ".." segment, a NUL,
/// or a path that leaves `root` through a symbolic link.
std::string resolveRequestPath(const std::string& root, const std::string& target);

/// Serves the files of `root` on 127.0.0.1:`port` (0: a free port) until `stop` is set.
/// `on_ready` receives the port bound. Throws nspg::Error when the socket can't be set up.
void serveDirectory(const std::string& root, int port, const std::atomic<bool>& stop,
                    const std::function<void(int)>& on_ready = {});

}  // namespace nspg::viewer
