// The framework's GL-free helpers (common/app): F12's file names.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/app/app.hpp"

namespace fs = std::filesystem;

TEST(Screenshot, F12NamesCountUpPerScene) {
  const fs::path dir = fs::temp_directory_path() / ("lab-f12-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string d = dir.string();
  // An empty folder: the first picture is 001.
  EXPECT_EQ(lab::nextScreenshotName(d, "viewing", "perspective"), (dir / "viewing-perspective-001.png").string());
  // One past the highest of this scene; other scenes, other files and odd names do not count.
  for (const char* f : {"viewing-perspective-001.png", "viewing-perspective-007.png", "viewing-ortho-041.png",
                        "viewing-perspective-x.png", "viewing-perspective-1797511815.txt", "notes.txt"})
    std::ofstream(dir / f) << "x";
  EXPECT_EQ(lab::nextScreenshotName(d, "viewing", "perspective"), (dir / "viewing-perspective-008.png").string());
  EXPECT_EQ(lab::nextScreenshotName(d, "viewing", "ortho"), (dir / "viewing-ortho-042.png").string());
  // A folder that does not exist yet: 001 (F12 creates it).
  EXPECT_EQ(lab::nextScreenshotName((dir / "new").string(), "lighting", "spot"), (dir / "new" / "lighting-spot-001.png").string());
  fs::remove_all(dir);
}
