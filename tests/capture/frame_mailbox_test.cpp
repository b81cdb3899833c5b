#include "capture/frame_mailbox.h"

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

namespace dockring {

TEST_CASE("with a slow consumer the newest value wins and overwrites are counted", "[mailbox]") {
  Mailbox<int> box(/*newestWins=*/true);
  std::vector<int> taken;
  std::thread consumer([&] {
    while (std::optional<int> v = box.take()) {
      taken.push_back(*v);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  const int kPuts = 200;
  for (int i = 0; i < kPuts; ++i) {
    REQUIRE(box.put(i));
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  box.close();
  consumer.join();
  REQUIRE(!taken.empty());
  CHECK(taken.back() == kPuts - 1);  // the last value is never lost
  for (size_t i = 1; i < taken.size(); ++i) CHECK(taken[i] > taken[i - 1]);
  CHECK(box.overwritten() == kPuts - static_cast<int64_t>(taken.size()));
  CHECK(box.overwritten() > kPuts / 2);
}

TEST_CASE("a newest-wins mailbox of two slots keeps two unread values and drops the oldest",
          "[mailbox]") {
  Mailbox<int> box(/*newestWins=*/true, /*slots=*/2);
  REQUIRE(box.put(1));
  REQUIRE(box.put(2));
  CHECK(box.overwritten() == 0);  // a single slot would have dropped 1 here
  REQUIRE(box.put(3));
  CHECK(box.overwritten() == 1);
  CHECK(box.take() == std::optional<int>(2));  // oldest first, 1 the one dropped
  CHECK(box.take() == std::optional<int>(3));
  box.close();
  CHECK_FALSE(box.take());
}

TEST_CASE("a lossless mailbox hands over every value in order", "[mailbox]") {
  Mailbox<int> box(/*newestWins=*/false);
  std::vector<int> taken;
  std::thread consumer([&] {
    while (std::optional<int> v = box.take()) {
      taken.push_back(*v);
      if (taken.size() % 10 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  for (int i = 0; i < 500; ++i) REQUIRE(box.put(i));
  box.close();
  consumer.join();
  REQUIRE(taken.size() == 500);
  for (int i = 0; i < 500; ++i) CHECK(taken[i] == i);
  CHECK(box.overwritten() == 0);
}

TEST_CASE("closing wakes a waiting producer and consumer", "[mailbox]") {
  Mailbox<int> box(false);
  REQUIRE(box.put(1));
  std::atomic<bool> putReturned{false}, putResult{true};
  std::thread producer([&] {
    putResult = box.put(2);  // waits: the slot is full
    putReturned = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  CHECK_FALSE(putReturned);
  box.close();
  producer.join();
  CHECK_FALSE(putResult);
  CHECK(box.take() == std::optional<int>(1));  // what was there is still taken
  CHECK_FALSE(box.take());
}

}  // namespace dockring
