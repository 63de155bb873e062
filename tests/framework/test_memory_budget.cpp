// The memory preflight (framework/util/memory_budget.h).
#include <catch2/catch.hpp>

#include "framework/util/error.h"
#include "framework/util/memory_budget.h"

using namespace stenomap;

TEST_CASE("memory sizes parse in binary units and bad ones are usage errors", "[memory]") {
  CHECK(parse_memory_size("1000000") == 1000000);
  CHECK(parse_memory_size("64k") == 64 * 1024);
  CHECK(parse_memory_size("512M") == 512ull << 20);
  CHECK(parse_memory_size("16G") == 16ull << 30);
  CHECK(parse_memory_size("16GB") == 16ull << 30);
  CHECK(parse_memory_size("2.5G") == (5ull << 30) / 2);
  CHECK(parse_memory_size("1T") == 1ull << 40);
  CHECK(parse_memory_size("0") == 0);
  for (const char* bad : {"", "G", "2x", "-1G", "nan", "1e30", "16 G", "16GiBs"}) {
    CAPTURE(bad);
    try {
      parse_memory_size(bad);
      FAIL("accepted");
    } catch (const Error& e) {
      CHECK(e.exit_code() == 2);
      CHECK(e.subject() == "--max-memory");
    }
  }
  CHECK(format_bytes(512) == "512 bytes");
  CHECK(format_bytes(1536) == "1.5 kB");
  CHECK(format_bytes(61.0 * (1ull << 30)) == "61.0 GB");
}

TEST_CASE("the preflight compares voxels x bytes with the budget", "[memory]") {
  // This machine: some memory is free, and it is not absurd.
  set_memory_budget(std::nullopt);
  const auto room = available_memory_bytes();
  REQUIRE(room.has_value());
  CHECK(*room > (16ull << 20));
  CHECK(*room < (1ull << 50));
  set_memory_budget(1ull << 20);  // 1 MB
  CHECK(available_memory_bytes() == (1ull << 20));
  CHECK_NOTHROW(check_memory("a.mha", {64, 64, 16}, 16.0, "x"));  // exactly 1 MB
  try {
    check_memory("a.mha", {64, 64, 17}, 16.0, "`stenomap map`");
    FAIL("accepted");
  } catch (const Error& e) {
    CHECK(e.exit_code() == 1);
    CHECK(e.subject() == "a.mha");
    CHECK(e.reason().find("`stenomap map` needs about 1.1 MB (64x64x17 voxels x 16 bytes), 1.0 MB is available") == 0);
  }
  set_memory_budget(0);  // --max-memory 0: no check
  CHECK_NOTHROW(check_memory("a.mha", {100000, 100000, 100000}, 16.0, "x"));
  set_memory_budget(std::nullopt);
}
