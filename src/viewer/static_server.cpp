#include "nspg/viewer/static_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "nspg/error.hpp"

namespace fs = std::filesystem;

namespace nspg::viewer {
namespace {

constexpr std::size_t kMaxRequest = 16 * 1024;

/// Closes a file descriptor at scope exit.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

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

void sendAll(int fd, const std::string& data) {
  std::size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = ::send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return;  // the client went away
    sent += static_cast<std::size_t>(n);
  }
}

void respond(int fd, int status, const std::string& reason, const std::string& type,
             const std::string& body, bool head = false, const std::string& extra = "") {
  std::ostringstream h;
  h << "HTTP/1.0 " << status << " " << reason << "\r\nContent-Type: " << type
    << "\r\nContent-Length: " << body.size() << "\r\nCache-Control: no-store\r\n"
    << extra << "Connection: close\r\n\r\n";
  sendAll(fd, h.str() + (head ? std::string() : body));
}

/// Reads one request, answers it.
void handle(int fd, const std::string& root) {
  timeval tv{2, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  std::string req;
  char buf[4096];
  while (req.find("\r\n\r\n") == std::string::npos && req.size() < kMaxRequest) {
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    req.append(buf, static_cast<std::size_t>(n));
  }
  std::istringstream line(req.substr(0, req.find("\r\n")));
  std::string method, target, version;
  line >> method >> target >> version;
  if (method.empty() || target.empty())
    return respond(fd, 400, "Bad Request", "text/plain", "bad request\n");
  if (method != "GET" && method != "HEAD")
    return respond(fd, 405, "Method Not Allowed", "text/plain", "GET and HEAD only\n", false,
                   "Allow: GET, HEAD\r\n");
  const bool head = method == "HEAD";
  const std::string path = resolveRequestPath(root, target);
  if (path.empty()) return respond(fd, 403, "Forbidden", "text/plain", "forbidden\n", head);
  std::ifstream in(path, std::ios::binary);
  if (!fs::is_regular_file(path) || !in)
    return respond(fd, 404, "Not Found", "text/plain", "not found\n", head);
  std::ostringstream body;
  body << in.rdbuf();
  respond(fd, 200, "OK", contentType(path), body.str(), head);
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
  Fd server{::socket(AF_INET, SOCK_STREAM, 0)};
  if (server.fd < 0) throw Error(std::string("socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(server.fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(server.fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0)
    throw Error("127.0.0.1:" + std::to_string(port) + ": cannot listen: " + std::strerror(errno));
  if (::listen(server.fd, 16) != 0) throw Error(std::string("listen: ") + std::strerror(errno));
  socklen_t len = sizeof addr;
  ::getsockname(server.fd, reinterpret_cast<sockaddr*>(&addr), &len);
  if (on_ready) on_ready(ntohs(addr.sin_port));
  while (!stop) {
    pollfd p{server.fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, 200);
    if (ready <= 0) continue;  // timeout, or a signal: look at `stop` again
    Fd client{::accept(server.fd, nullptr, nullptr)};
    if (client.fd >= 0) handle(client.fd, root);
  }
}

}  // namespace nspg::viewer
