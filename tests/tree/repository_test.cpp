// Standing checks of the repository: the README's Quick start, CI running its test command, and
// the board files all describing the same things.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace {

const std::filesystem::path kSource = HANDGRID_SOURCE_DIR;

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The fenced blocks of the section titled exactly "Quick start", as (language, body) pairs.
std::vector<std::pair<std::string, std::string>> quick_start_blocks() {
  std::istringstream readme(read_text(kSource / "README.md"));
  std::vector<std::pair<std::string, std::string>> blocks;
  std::string line;
  bool in_section = false, in_block = false;
  while (std::getline(readme, line)) {
    if (line.rfind("#", 0) == 0 && !in_block) {
      in_section = line == "## Quick start";
      continue;
    }
    if (!in_section) continue;
    if (line.rfind("```", 0) == 0) {
      if (in_block) {
        in_block = false;
      } else {
        in_block = true;
        blocks.emplace_back(line.substr(3), "");
      }
      continue;
    }
    if (in_block) blocks.back().second += line + "\n";
  }
  return blocks;
}

TEST(Repository, QuickStartHasExactlyTwoShellBlocks) {
  const auto blocks = quick_start_blocks();
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].first, "sh");
  EXPECT_EQ(blocks[1].first, "sh");
  EXPECT_NE(blocks[0].second.find("handgridd"), std::string::npos);
  EXPECT_NE(blocks[1].second.find("ctest"), std::string::npos);
}

TEST(Repository, CiRunsTheQuickStartTestCommandVerbatim) {
  const auto blocks = quick_start_blocks();
  ASSERT_EQ(blocks.size(), 2u);
  std::string command = blocks[1].second;
  command.pop_back();  // the block's final newline
  EXPECT_NE(read_text(kSource / ".ci" / "run").find(command), std::string::npos)
      << ".ci/run must run: " << command;
}

std::set<std::string> key_paths(const YAML::Node& node, const std::string& prefix = "") {
  std::set<std::string> keys;
  for (const auto& entry : node) {
    const std::string key = prefix + entry.first.as<std::string>();
    keys.insert(key);
    if (entry.second.IsMap()) {
      for (const auto& inner : key_paths(entry.second, key + ".")) keys.insert(inner);
    }
  }
  return keys;
}

TEST(Repository, BoardFilesAllDescribeTheSameKeys) {
  std::set<std::string> reference;
  int boards = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSource / "board")) {
    if (entry.path().extension() != ".yaml") continue;
    const YAML::Node board = YAML::LoadFile(entry.path().string());
    EXPECT_EQ(board["board"].as<std::string>(), entry.path().stem().string()) << entry.path();
    const auto keys = key_paths(board);
    if (reference.empty()) reference = keys;
    EXPECT_EQ(keys, reference) << entry.path() << " differs in its keys from the other boards";
    ++boards;
  }
  EXPECT_EQ(boards, 4);
}

TEST(Repository, EveryTopLevelFolderSaysWhatLivesThere) {
  for (const char* folder :
       {"algorithms", "formats", "simulator", "drivers", "daemon", "cli", "base", "config", "board",
        "systemd", "toolchains", "tests", "docs", "scripts"}) {
    EXPECT_TRUE(std::filesystem::exists(kSource / folder / "README.md")) << folder;
  }
}

}  // namespace
