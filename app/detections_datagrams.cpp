#include "app/detections_datagrams.h"

#include <fcntl.h>
#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <vector>

namespace dockring {

namespace {

constexpr size_t kMaxDatagram = 65507;
constexpr size_t kMinDatagram = 512;

// Splits udp://HOST:PORT[?max_bytes=N]; false with `error` when it is not that.
bool parseUri(const std::string& uri, std::string* host, std::string* port, size_t* maxBytes,
              std::string* error) {
  const std::string scheme = "udp://";
  std::string rest = uri.substr(scheme.size());
  if (const size_t q = rest.find('?'); q != std::string::npos) {
    const std::string query = rest.substr(q + 1);
    rest = rest.substr(0, q);
    const std::string key = "max_bytes=";
    char* end = nullptr;
    const unsigned long value =
        query.rfind(key, 0) == 0 ? std::strtoul(query.c_str() + key.size(), &end, 10) : 0;
    if (end == nullptr || *end != '\0' || value < kMinDatagram || value > kMaxDatagram) {
      *error = uri + ": expected ?max_bytes=N, N in " + std::to_string(kMinDatagram) + ".." +
               std::to_string(kMaxDatagram);
      return false;
    }
    *maxBytes = value;
  }
  size_t colon = rest.rfind(':');
  if (!rest.empty() && rest[0] == '[') {
    const size_t close = rest.find(']');
    colon = close == std::string::npos ? std::string::npos : rest.find(':', close);
    *host = close == std::string::npos ? "" : rest.substr(1, close - 1);
  } else if (colon != std::string::npos) {
    *host = rest.substr(0, colon);
  }
  if (colon == std::string::npos || host->empty() || colon + 1 == rest.size()) {
    *error = uri + ": expected udp://HOST:PORT";
    return false;
  }
  *port = rest.substr(colon + 1);
  return true;
}

}  // namespace

std::unique_ptr<DetectionsDatagrams> DetectionsDatagrams::open(const std::string& uri,
                                                               std::string* error) {
  std::unique_ptr<DetectionsDatagrams> d(new DetectionsDatagrams());
  d->uri_ = uri;
  std::string host, port;
  if (!parseUri(uri, &host, &port, &d->maxBytes_, error)) return nullptr;
  addrinfo hints{};
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* found = nullptr;
  if (const int rc = getaddrinfo(host.c_str(), port.c_str(), &hints, &found); rc != 0) {
    *error = uri + ": " + gai_strerror(rc);
    return nullptr;
  }
  d->socket_ = socket(found->ai_family, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (d->socket_ < 0) {
    *error = uri + ": " + std::strerror(errno);
    freeaddrinfo(found);
    return nullptr;
  }
  const auto* bytes = reinterpret_cast<const unsigned char*>(found->ai_addr);
  d->address_.assign(bytes, bytes + found->ai_addrlen);
  freeaddrinfo(found);
  return d;
}

DetectionsDatagrams::~DetectionsDatagrams() {
  if (socket_ >= 0) ::close(socket_);
}

bool DetectionsDatagrams::sendText(const std::string& text) {
  // MSG_DONTWAIT: a full send buffer costs this line, never the detector's time.
  const ssize_t n = sendto(socket_, text.data(), text.size(), MSG_DONTWAIT | MSG_NOSIGNAL,
                           reinterpret_cast<const sockaddr*>(address_.data()),
                           static_cast<socklen_t>(address_.size()));
  return n == static_cast<ssize_t>(text.size());
}

std::string DetectionsDatagrams::send(nlohmann::ordered_json line) {
  std::string text = line.dump();
  std::string note;
  if (text.size() > maxBytes_) {
    size_t dropped = 0;
    // Looked up each time: adding "ellipses_cut" to the ordered object moves its members.
    while (text.size() > maxBytes_ && line["ellipses"].is_array() && !line["ellipses"].empty()) {
      line["ellipses"].erase(line["ellipses"].size() - 1);
      line["ellipses_cut"] = ++dropped;
      text = line.dump();
    }
    if (cut_++ == 0) {
      note = uri_ + ": a line of frame " + line.value("frame", nlohmann::json()).dump() +
             " does not fit a datagram of " + std::to_string(maxBytes_) +
             " bytes; such lines are sent with their last ellipses left off (\"ellipses_cut\")";
    }
  }
  if (text.size() <= maxBytes_ && sendText(text)) {
    ++sent_;
  } else {
    ++notSent_;
  }
  return note;
}

std::string DetectionsDatagrams::summary() const {
  return uri_ + ": " + std::to_string(sent_) + " lines sent, " + std::to_string(notSent_) +
         " not sent, " + std::to_string(cut_) + " cut to fit";
}

}  // namespace dockring
