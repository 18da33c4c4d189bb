#include "nspg/viewer/static_server.hpp"

#include <httplib.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "nspg/core/error.hpp"

namespace fs = std::filesystem;

namespace nspg::viewer {
namespace {

std::string contentType(const fs::path& p) {
  const std::string ext = p.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".css") return "text/css";
  return "application/octet-stream";
}

/// %XX sequences decoded; false on a malformed one.
bool percentDecode(const std::string& in, std::string& out) {
  out.clear();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '%') {
      out += in[i];
      continue;
    }
    if (i + 2 >= in.size() || !std::isxdigit(static_cast<unsigned char>(in[i + 1])) ||
        !std::isxdigit(static_cast<unsigned char>(in[i + 2])))
      return false;
    out += static_cast<char>(std::stoi(in.substr(i + 1, 2), nullptr, 16));
    i += 2;
  }
  return true;
}

/// Answers every request itself (cpp-httplib's routing and file serving are not used: the
/// request target is checked by resolveRequestPath, undecoded by the library).
httplib::Server::HandlerResponse answer(const std::string& root, const httplib::Request& req,
                                        httplib::Response& res) {
  res.set_header("Cache-Control", "no-store");
  const auto text = [&](int status, const char* body) {
    res.status = status;
    res.set_content(body, "text/plain");
    return httplib::Server::HandlerResponse::Handled;
  };
  if (req.method != "GET" && req.method != "HEAD") {
    res.set_header("Allow", "GET, HEAD");
    return text(405, "GET and HEAD only\n");
  }
  const std::string path = resolveRequestPath(root, req.target);
  if (path.empty()) return text(403, "forbidden\n");
  std::ifstream in(path, std::ios::binary);
  if (!fs::is_regular_file(path) || !in) return text(404, "not found\n");
  std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  res.status = 200;
  res.set_content(std::move(body), contentType(path).c_str());
  return httplib::Server::HandlerResponse::Handled;
}

}  // namespace

std::string resolveRequestPath(const std::string& root, const std::string& target) {
  std::string raw = target.substr(0, target.find_first_of("?#"));
  std::string decoded;
  if (raw.empty() || raw[0] != '/' || !percentDecode(raw, decoded)) return "";
  if (decoded.find('\0') != std::string::npos || decoded.find('\\') != std::string::npos) return "";
  if (decoded == "/") decoded = "/index.html";
  for (const auto& part : fs::path(decoded.substr(1)))
    if (part == "..") return "";
  std::error_code ec;
  const fs::path base = fs::canonical(root, ec);
  if (ec) return "";
  const fs::path full = fs::weakly_canonical(base / decoded.substr(1), ec);
  if (ec) return "";
  const std::string b = base.string(), f = full.string();
  if (f.size() <= b.size() || f.compare(0, b.size(), b) != 0 || f[b.size()] != '/') return "";
  return f;
}

void serveDirectory(const std::string& root, int port, const std::atomic<bool>& stop,
                    const std::function<void(int)>& on_ready) {
  if (!fs::is_directory(root)) throw Error(root + ": not a folder");
  httplib::Server server;
  server.set_pre_routing_handler([root](const httplib::Request& req, httplib::Response& res) {
    return answer(root, req, res);
  });
  // Loopback only; the library sets SO_REUSEADDR.
  errno = 0;
  const int bound = port == 0 ? server.bind_to_any_port("127.0.0.1")
                              : (server.bind_to_port("127.0.0.1", port) ? port : -1);
  if (bound < 0)
    throw Error("127.0.0.1:" + std::to_string(port) + ": cannot listen" +
                (errno ? std::string(": ") + std::strerror(errno) : std::string()));
  if (on_ready) on_ready(bound);
  // `stop` is set from a signal handler: a watcher polls it and stops the server, once,
  // after it has started (a stop() before listen_after_bind() runs would be lost).
  std::atomic<bool> done{false};
  std::thread watcher([&] {
    using namespace std::chrono_literals;
    while (!stop && !done) std::this_thread::sleep_for(100ms);
    while (!done && !server.is_running()) std::this_thread::sleep_for(10ms);
    if (!done) server.stop();
  });
  const bool ok = server.listen_after_bind();
  done = true;
  watcher.join();
  if (!ok && !stop) throw Error("127.0.0.1:" + std::to_string(bound) + ": the server failed");
}

}  // namespace nspg::viewer
