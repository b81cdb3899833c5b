// Archives: several files at once, outputs whole under their names, resume after a kill,
// shards that cover the archive, and merged summaries.
#include <catch2/catch.hpp>

#include <filesystem>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "app/annotate_command.h"
#include "app/archive_inputs.h"
#include "tests/capture/test_video.h"
#include "tests/child_process.h"
#include "tests/ffprobe.h"
#include "tests/file_text.h"
#include "tests/json_lines.h"
#include "tests/scratch_dir.h"

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

const fs::path kDir = dockring::test::scratchDir() / "annotate_archive";

// Videos v0.mp4 ... of 30, 34, 38 ... frames (the length tells them apart), made once.
std::vector<std::string> archiveVideos(int count) {
  std::vector<std::string> videos;
  for (int i = 0; i < count; ++i) {
    const fs::path path = kDir / ("v" + std::to_string(i) + ".mp4");
    if (!fs::exists(path)) {
      fs::create_directories(kDir);
      REQUIRE(dockring::test::writeSynthMp4(path.string(), 30 + 4 * i, 320, 240));
    }
    videos.push_back(path.string());
  }
  return videos;
}

int framesOf(const std::string& video) {
  return 30 + 4 * (fs::path(video).stem().string()[1] - '0');
}

// A detections file without the fields that are wall-clock times.
std::vector<nlohmann::json> detectionsWithoutTimes(const fs::path& path) {
  std::vector<nlohmann::json> lines = dockring::test::readJsonLines(path);
  for (nlohmann::json& line : lines) {
    for (const char* key : {"t_capture", "t_done", "latency_ms", "ms"}) line.erase(key);
  }
  return lines;
}

std::string stemOf(const std::string& video) {
  return fs::path(video).stem().string();
}

// Every output under a final name is whole: the MP4 plays every frame, the detections file has
// a parseable line for each.
void checkFinalOutputsWhole(const std::vector<std::string>& videos, const fs::path& out) {
  for (const std::string& video : videos) {
    const fs::path mp4 = out / (stemOf(video) + ".annotated.mp4");
    const fs::path jsonl = out / (stemOf(video) + ".jsonl");
    INFO(video);
    if (fs::exists(mp4))
      CHECK(dockring::test::probeFrames(mp4) == "h264," + std::to_string(framesOf(video)));
    if (fs::exists(jsonl))
      CHECK(dockring::test::readJsonLines(jsonl).size() == static_cast<size_t>(framesOf(video)));
  }
}

void checkSameOutputs(const std::vector<std::string>& videos, const fs::path& a,
                      const fs::path& b) {
  for (const std::string& video : videos) {
    INFO(video);
    const std::string stem = stemOf(video);
    CHECK(detectionsWithoutTimes(a / (stem + ".jsonl")) ==
          detectionsWithoutTimes(b / (stem + ".jsonl")));
    CHECK(dockring::test::probeFrames(b / (stem + ".annotated.mp4")) ==
          "h264," + std::to_string(framesOf(video)));
  }
}

dockring::test::ChildProcess startAnnotate(const std::vector<std::string>& videos,
                                           const fs::path& out, const std::string& flags,
                                           const fs::path& stdoutPath) {
  std::vector<std::string> argv = {
      "bash", "-c",
      "exec " DOCKRING_BINARY " annotate --no-progress " + flags + " --out " + out.string()};
  for (const std::string& v : videos) argv[2] += " " + v;
  return dockring::test::ChildProcess(argv, stdoutPath.string(), (out.string() + ".err"));
}

}  // namespace

TEST_CASE("annotate with two jobs writes what one job writes", "[annotate][archive]") {
  const std::vector<std::string> videos = archiveVideos(4);
  const std::atomic<bool> stop{false};
  dockring::AnnotateArgs args;
  args.videos = videos;
  args.progressBar = false;
  args.jobs = 1;
  args.outDir = (kDir / "one_job").string();
  std::ostringstream out, err;
  REQUIRE(dockring::runAnnotate(args, &stop, out, err) == 0);
  args.jobs = 2;
  args.outDir = (kDir / "two_jobs").string();
  REQUIRE(dockring::runAnnotate(args, &stop, out, err) == 0);
  checkSameOutputs(videos, kDir / "one_job", kDir / "two_jobs");
  // The summary lists every file, finished, with its frames, in JSON and in CSV.
  const nlohmann::json summary =
      nlohmann::json::parse(dockring::test::readFile(kDir / "two_jobs" / "annotate-summary.json"));
  REQUIRE(summary["files"].size() == 4);
  for (const nlohmann::json& f : summary["files"]) {
    CHECK(f["result"] == "ok");
    CHECK(f["frames"] == framesOf(f["input"]));
  }
  CHECK(summary["totals"]["finished"] == 4);
  const std::string csv = dockring::test::readFile(kDir / "two_jobs" / "annotate-summary.csv");
  CHECK(csv.rfind("input,frames,found_share,mean_ms,worst_ms,seconds,result\n", 0) == 0);
  CHECK(csv.find(videos[3] + ",42,") != std::string::npos);
}

TEST_CASE("resume skips what is up to date and redoes a changed input or changed settings",
          "[annotate][archive]") {
  const std::vector<std::string> videos = archiveVideos(2);
  const fs::path dir = kDir / "resume";
  const std::atomic<bool> stop{false};
  dockring::AnnotateArgs args;
  args.videos = videos;
  args.outDir = dir.string();
  args.progressBar = false;
  std::ostringstream out1, err;
  REQUIRE(dockring::runAnnotate(args, &stop, out1, err) == 0);
  args.resume = true;
  std::ostringstream out2;
  REQUIRE(dockring::runAnnotate(args, &stop, out2, err) == 0);
  CHECK(out2.str().find(videos[0] + ": up to date, skipped") != std::string::npos);
  CHECK(out2.str().find(videos[1] + ": up to date, skipped") != std::string::npos);
  // A newer input is annotated again, the other is not.
  fs::last_write_time(videos[1], fs::file_time_type::clock::now());
  std::ostringstream out3;
  REQUIRE(dockring::runAnnotate(args, &stop, out3, err) == 0);
  CHECK(out3.str().find(videos[0] + ": up to date, skipped") != std::string::npos);
  CHECK(out3.str().find(videos[1] + " -> ") != std::string::npos);
  // Other detector settings: both again.
  const fs::path config = dir / "config.json";
  std::ofstream(config) << R"({"edges": {"canny_low": 30}})";
  args.config = config.string();
  std::ostringstream out4;
  REQUIRE(dockring::runAnnotate(args, &stop, out4, err) == 0);
  CHECK(out4.str().find("up to date") == std::string::npos);
}

TEST_CASE(
    "annotate killed at random moments never leaves a partial file under a final name, "
    "and resume finishes only the rest",
    "[annotate][archive][faults]") {
  const std::vector<std::string> videos = archiveVideos(6);
  const fs::path reference = kDir / "kill_reference", out = kDir / "kill_out";
  const auto start = std::chrono::steady_clock::now();
  {
    dockring::test::ChildProcess plain =
        startAnnotate(videos, reference, "--jobs 1", kDir / "ref.out");
    REQUIRE(plain.wait(300s) == 0);
  }
  const double wholeRun =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The first kill at a random moment early on; the next ones a random moment after one or two
  // more files are finished, so that some files are done and some not when the last run starts.
  std::mt19937 random(20261216);
  std::uniform_real_distribution<double> moment(0.0, 0.1);
  std::uniform_int_distribution<size_t> moreFiles(1, 2);
  auto finishedFiles = [&] {
    std::set<std::string> done;
    for (const std::string& video : videos) {
      if (fs::exists(out / (stemOf(video) + ".annotate.json"))) done.insert(video);
    }
    return done;
  };
  for (int kill = 0; kill < 3; ++kill) {
    const size_t target = kill == 0 ? 0 : finishedFiles().size() + moreFiles(random);
    dockring::test::ChildProcess run =
        startAnnotate(videos, out, "--jobs 2 --resume", kDir / "killed.out");
    REQUIRE(run.started());
    while (finishedFiles().size() < target && run.running()) std::this_thread::sleep_for(2ms);
    std::this_thread::sleep_for(std::chrono::duration<double>(moment(random) * wholeRun));
    run.signal(SIGKILL);
    run.wait(30s);
    checkFinalOutputsWhole(videos, out);
  }
  const std::set<std::string> finished = finishedFiles();
  CHECK(finished.size() > 0);
  CHECK(finished.size() < videos.size());
  const fs::path lastOut = kDir / "last.out";
  dockring::test::ChildProcess last = startAnnotate(videos, out, "--jobs 2 --resume", lastOut);
  REQUIRE(last.wait(300s) == 0);
  const std::string said = dockring::test::readFile(lastOut);
  INFO(said);
  for (const std::string& video : videos) {
    const bool skipped = said.find(video + ": up to date, skipped") != std::string::npos;
    const bool redone = said.find(video + " -> ") != std::string::npos;
    CHECK(skipped == (finished.count(video) == 1));
    CHECK(redone == !skipped);
  }
  checkSameOutputs(videos, reference, out);
}

TEST_CASE("a stopped annotate keeps its work under partial names only", "[annotate][archive]") {
  const std::vector<std::string> videos = {archiveVideos(6)[5]};
  const fs::path dir = kDir / "stopped";
  std::atomic<bool> stop{false};
  dockring::AnnotateArgs args;
  args.videos = videos;
  args.outDir = dir.string();
  args.progressBar = false;
  std::thread stopper([&] {
    const fs::path part = dir / "v5.jsonl.part";
    while (!fs::exists(part) || fs::file_size(part) == 0) std::this_thread::sleep_for(1ms);
    stop = true;
  });
  std::ostringstream out, err;
  CHECK(dockring::runAnnotate(args, &stop, out, err) == 1);
  stopper.join();
  CHECK_FALSE(fs::exists(dir / "v5.annotated.mp4"));
  CHECK_FALSE(fs::exists(dir / "v5.jsonl"));
  CHECK_FALSE(fs::exists(dir / "v5.annotate.json"));
  CHECK(fs::exists(dir / "v5.partial.jsonl"));
  CHECK(err.str().find("v5.mp4: stopped; what was done is in") != std::string::npos);
  const nlohmann::json summary =
      nlohmann::json::parse(dockring::test::readFile(dir / "annotate-summary.json"));
  CHECK(summary["files"][0]["result"] == "interrupted");
}

TEST_CASE("the shards of an archive cover every input once in any input order",
          "[annotate][archive]") {
  std::vector<std::string> inputs;
  for (int i = 0; i < 11; ++i)
    inputs.push_back("cam" + std::to_string(i % 3) + "/f" + std::to_string(i) + ".mp4");
  std::vector<std::string> shuffled = inputs;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(7));
  shuffled.push_back(inputs[4]);  // given twice: still annotated once
  std::multiset<std::string> covered;
  for (int k = 0; k < 3; ++k) {
    const auto share = dockring::shardInputs(inputs, {k, 3});
    CHECK(share == dockring::shardInputs(shuffled, {k, 3}));
    CHECK(share.size() >= 3);
    covered.insert(share.begin(), share.end());
  }
  CHECK(covered == std::multiset<std::string>(inputs.begin(), inputs.end()));
  dockring::Shard shard;
  std::string error;
  CHECK(dockring::parseShard("2/3", &shard, &error));
  CHECK((shard.index == 2 && shard.count == 3));
  for (const char* bad : {"3/3", "-1/3", "1/0", "1", "1/3x"}) {
    CHECK_FALSE(dockring::parseShard(bad, &shard, &error));
    CHECK(error == std::string("--shard ") + bad + ": expected K/N with 0 <= K < N");
  }
}

TEST_CASE("the shards' summaries merge into the whole archive's and a missing shard is said",
          "[annotate][archive]") {
  const std::vector<std::string> videos = archiveVideos(4);
  const fs::path dir = kDir / "shards";
  const std::atomic<bool> stop{false};
  dockring::AnnotateArgs args;
  args.videos = videos;
  args.outDir = dir.string();
  args.progressBar = false;
  std::vector<std::string> summaries;
  for (int k = 0; k < 3; ++k) {
    args.shard = std::to_string(k) + "/3";
    std::ostringstream out, err;
    REQUIRE(dockring::runAnnotate(args, &stop, out, err) == 0);
    summaries.push_back((dir / ("annotate-summary-" + std::to_string(k) + "-of-3.json")).string());
  }
  std::ostringstream out, err;
  const std::string merged = (dir / "merged.json").string();
  REQUIRE(dockring::runAnnotateMerge(summaries, merged, out, err) == 0);
  const nlohmann::json j = nlohmann::json::parse(dockring::test::readFile(merged));
  REQUIRE(j["files"].size() == 4);
  for (size_t i = 0; i < 4; ++i) CHECK(j["files"][i]["input"] == videos[i]);
  CHECK(fs::exists(dir / "merged.csv"));
  summaries.pop_back();
  CHECK(dockring::runAnnotateMerge(summaries, merged, out, err) == 1);
  CHECK(err.str().find("shard 2/3's summary is missing") != std::string::npos);
}

TEST_CASE("annotate refuses two inputs whose outputs would share a name", "[annotate][archive]") {
  dockring::AnnotateArgs args;
  args.videos = {"cam1/a.mp4", "cam2/a.mp4"};
  args.outDir = (kDir / "collide").string();
  const std::atomic<bool> stop{false};
  std::ostringstream out, err;
  CHECK(dockring::runAnnotate(args, &stop, out, err) == 2);
  CHECK(err.str() ==
        "dockring annotate: cam1/a.mp4 and cam2/a.mp4 would both write a.annotated.mp4; annotate "
        "them into separate --out folders\n");
}
