// The detections lines sent over the network: udp://HOST:PORT[?max_bytes=N], one datagram per
// line, for an operator's station. Sending never waits; a line the socket cannot take now is
// counted, not retried. A line longer than a datagram may be is cut cleanly: ellipses are left
// off its end (the number in "ellipses_cut") until it fits, so every datagram is whole JSON.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

namespace dockring {

class DetectionsDatagrams {
 public:
  // Resolves HOST (a name, IPv4 or [IPv6]) and opens the socket; null with `error` when the
  // URI or the host is bad. max_bytes: 512..65507, default 65507 (the most UDP over IPv4 holds).
  static std::unique_ptr<DetectionsDatagrams> open(const std::string& uri, std::string* error);
  ~DetectionsDatagrams();

  // Sends `line` (one detections line); returns a note the first time a line had to be cut,
  // else an empty string.
  std::string send(nlohmann::ordered_json line);

  const std::string& uri() const { return uri_; }
  // "udp://127.0.0.1:9000: 240 lines sent, 0 not sent, 3 cut to fit".
  std::string summary() const;

 private:
  DetectionsDatagrams() = default;
  bool sendText(const std::string& text);

  std::string uri_;
  int socket_ = -1;
  size_t maxBytes_ = 65507;
  std::vector<unsigned char> address_;  // the resolved sockaddr
  int64_t sent_ = 0, notSent_ = 0, cut_ = 0;
};

}  // namespace dockring
