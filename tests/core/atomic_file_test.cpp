// The signal clean-up of multi-file outputs: what a SIGINT handler removes.
#include <gtest/gtest.h>

#include <fstream>

#include "envlight/core/atomic_file.h"
#include "tests/test_paths.h"

namespace envlight {
namespace {

TEST(RemovedOnSignal, TheSweepRemovesGuardedFilesThenTheirFolder) {
  const auto dir = test::scratchDir();
  const auto folder = dir / "bake";
  std::filesystem::create_directory(folder);
  RemovedOnSignal folderGuard(folder.string(), RemovedOnSignal::Kind::Folder);
  RemovedOnSignal a((folder / "radiance.exr").string()), b((folder / "sh.json").string());
  std::ofstream(folder / "radiance.exr") << "x";
  std::ofstream(folder / "sh.json") << "{}";
  removeTemporaryFilesForSignal();
  EXPECT_EQ(test::filesIn(dir), std::vector<std::string>{});
}

TEST(RemovedOnSignal, ReleasedGuardsAndUnguardedFilesStay) {
  const auto dir = test::scratchDir();
  RemovedOnSignal kept((dir / "kept.exr").string());
  std::ofstream(dir / "kept.exr") << "x";
  std::ofstream(dir / "other.txt") << "y";
  kept.release();
  { RemovedOnSignal gone((dir / "gone.exr").string()); }  // destroyed: no longer swept
  std::ofstream(dir / "gone.exr") << "z";
  removeTemporaryFilesForSignal();
  EXPECT_EQ(test::filesIn(dir), (std::vector<std::string>{"gone.exr", "kept.exr", "other.txt"}));
}

}  // namespace
}  // namespace envlight
