// `run --detections udp://`: every detections line as one datagram on loopback, equal to the
// file's line, and lines too long for a datagram cut cleanly (whole JSON, ellipses left off).
#include "app/detections_datagrams.h"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "app/run_command.h"
#include "tests/json_lines.h"
#include "tests/scratch_dir.h"

namespace dockring {

namespace {

// A UDP socket on 127.0.0.1 and a free port, read after the run (the kernel keeps the lines).
struct Listener {
  int fd = -1;
  int port = 0;
  Listener() {
    fd = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    REQUIRE(bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    socklen_t len = sizeof a;
    getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    port = ntohs(a.sin_port);
    const int bytes = 4 << 20;
    setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes);
  }
  ~Listener() { close(fd); }
  std::vector<std::string> received() const {
    std::vector<std::string> out;
    std::vector<char> buffer(70000);
    ssize_t n;
    while ((n = recv(fd, buffer.data(), buffer.size(), MSG_DONTWAIT)) >= 0)
      out.emplace_back(buffer.data(), static_cast<size_t>(n));
    return out;
  }
};

}  // namespace

TEST_CASE("run --detections udp:// sends each line as one datagram, beside the file", "[run]") {
  Listener listener;
  RunArgs args;
  args.source = "synth:frames=40";
  args.size = "320x240";
  const std::string file = (test::scratchDir() / "udp_beside.jsonl").string();
  args.detectionsTo = {file, "udp://127.0.0.1:" + std::to_string(listener.port)};
  args.quiet = true;
  std::ostringstream out, err;
  REQUIRE(runRun(args, nullptr, out, err) == 0);
  const auto lines = test::readJsonLines(file);
  const auto datagrams = listener.received();
  REQUIRE(lines.size() == 40);
  REQUIRE(datagrams.size() == lines.size());
  for (size_t i = 0; i < lines.size(); ++i) CHECK(nlohmann::json::parse(datagrams[i]) == lines[i]);
  CHECK(out.str().find("40 lines sent, 0 not sent, 0 cut") != std::string::npos);
}

TEST_CASE("run --detections udp:// cuts a line too long for a datagram cleanly, said once",
          "[run]") {
  Listener listener;
  RunArgs args;
  args.source = "synth:frames=20";
  args.size = "320x240";
  args.all = true;  // every ellipse: long lines
  const std::string file = (test::scratchDir() / "udp_cut.jsonl").string();
  args.detectionsTo = {"udp://127.0.0.1:" + std::to_string(listener.port) + "?max_bytes=900", file};
  args.quiet = true;
  std::ostringstream out, err;
  REQUIRE(runRun(args, nullptr, out, err) == 0);
  const auto lines = test::readJsonLines(file);
  const auto datagrams = listener.received();
  REQUIRE(datagrams.size() == lines.size());
  int cut = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    INFO("frame " << i);
    CHECK(datagrams[i].size() <= 900);
    const nlohmann::json got = nlohmann::json::parse(datagrams[i]);
    const auto& all = lines[i]["ellipses"];
    const size_t kept = got["ellipses"].size();
    if (got.contains("ellipses_cut")) {
      ++cut;
      CHECK(kept + got["ellipses_cut"].get<size_t>() == all.size());
    } else {
      CHECK(kept == all.size());
    }
    for (size_t k = 0; k < kept; ++k) CHECK(got["ellipses"][k] == all[k]);
    CHECK(got["frame"] == lines[i]["frame"]);
  }
  CHECK(cut > 0);
  const std::string said = err.str();
  const std::string note = "does not fit a datagram of 900 bytes";
  REQUIRE(said.find(note) != std::string::npos);
  CHECK(said.find(note, said.find(note) + 1) == std::string::npos);
}

TEST_CASE("run --detections refuses a bad udp address and a second file", "[run]") {
  for (const std::string bad : {"udp://127.0.0.1", "udp://no.such.host.invalid:9000",
                                "udp://127.0.0.1:9000?max_bytes=10"}) {
    RunArgs args;
    args.source = "synth:frames=2";
    args.detectionsTo = {bad};
    std::ostringstream out, err;
    CHECK(runRun(args, nullptr, out, err) == 2);
    CHECK(err.str().find(bad) != std::string::npos);
  }
  RunArgs two;
  two.source = "synth:frames=2";
  two.detectionsTo = {(test::scratchDir() / "a.jsonl").string(),
                      (test::scratchDir() / "b.jsonl").string()};
  std::ostringstream out, err;
  CHECK(runRun(two, nullptr, out, err) == 2);
  CHECK(err.str().find("one file at most") != std::string::npos);
}

}  // namespace dockring
