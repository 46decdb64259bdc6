// Every input of the console fuzzer's corpus (tests/fuzz/corpus/console), replayed through the
// fuzz target in the normal build, so what the fuzzer found once stays fixed.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

TEST(ConsoleFuzzCorpus, EveryInputRunsCleanly) {
  const std::filesystem::path corpus =
      std::filesystem::path(HANDGRID_SOURCE_DIR) / "tests/fuzz/corpus/console";
  std::size_t inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(corpus)) {
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
    EXPECT_EQ(
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
        0)
        << entry.path();
    ++inputs;
  }
  EXPECT_GE(inputs, 8u) << "the corpus in " << corpus << " is missing";
}
