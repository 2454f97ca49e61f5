// The viewer's lighting rebuilds off the UI thread (environment_worker.h): a build equals
// the one the UI thread made before, a newer request replaces an older one, and a map
// that cannot be read is an error naming it, given once.
#include <gtest/gtest.h>

#include "environment_worker.h"
#include "envlight/core/error.h"
#include "scene_source.h"
#include "tests/test_paths.h"

namespace envlight::view {
namespace {

EnvironmentSettings studio() {
  EnvironmentSettings s;
  s.path = test::sourcePath("envmaps/studio.exr");
  return s;
}

TEST(EnvironmentWorker, BuildsWhatTheWindowBuiltItself) {
  EnvironmentWorker worker;
  worker.request({studio(), nullptr, nullptr});
  worker.wait();
  EXPECT_TRUE(worker.busy());  // until taken
  std::optional<BuiltEnvironment> built = worker.take();
  ASSERT_TRUE(built);
  EXPECT_FALSE(worker.busy());
  EXPECT_TRUE(built->newMap);
  EXPECT_EQ(built->settings, studio());

  std::vector<std::string> notes;
  const ImageRGB map = loadEnvironment(studio().path, notes);
  const AccuracyReference reference = computeAccuracyReference(map, studio().path);
  const EnvironmentModel model = buildEnvironment(map, studio(), reference);
  EXPECT_EQ(built->map->pixels, map.pixels);
  EXPECT_EQ(built->notes, notes);  // studio's clamped negatives
  EXPECT_FALSE(notes.empty());
  EXPECT_EQ(built->model.residual.coeffs, model.residual.coeffs);
  EXPECT_EQ(built->model.extracted.size(), model.extracted.size());
  EXPECT_EQ(built->model.accuracy.meanRelative, model.accuracy.meanRelative);
  EXPECT_FALSE(worker.take());  // taken once
}

TEST(EnvironmentWorker, ANewerRequestReplacesAnOlderOne) {
  EnvironmentWorker worker;
  EnvironmentSettings byHand = studio();
  byHand.automatic = false;
  byHand.order = 2;
  byHand.extractLights = 0;
  worker.request({studio(), nullptr, nullptr});
  worker.request({byHand, nullptr, nullptr});
  EXPECT_EQ(worker.requested(), byHand);
  worker.wait();
  std::optional<BuiltEnvironment> built = worker.take();
  ASSERT_TRUE(built);
  EXPECT_EQ(built->settings, byHand);
  EXPECT_EQ(built->model.residual.order, 2);
  EXPECT_TRUE(built->model.extracted.empty());
  EXPECT_FALSE(worker.take());

  // Other settings of the same map reuse it, unread.
  worker.request({studio(), built->map, built->reference});
  worker.wait();
  const std::optional<BuiltEnvironment> again = worker.take();
  ASSERT_TRUE(again);
  EXPECT_FALSE(again->newMap);
  EXPECT_EQ(again->map, built->map);
  EXPECT_FALSE(again->model.extracted.empty());  // auto: studio's softbox and ring light

  // Cancelled (the settings shown again): nothing comes back.
  worker.request({byHand, built->map, built->reference});
  worker.cancel();
  worker.wait();
  EXPECT_FALSE(worker.busy());
  EXPECT_FALSE(worker.take());
  EXPECT_FALSE(worker.requested());
}

TEST(EnvironmentWorker, AMapThatCannotBeReadIsAnErrorNamingIt) {
  EnvironmentWorker worker;
  EnvironmentSettings missing;
  missing.path = test::sourcePath("envmaps/no-such-map.exr");
  worker.request({missing, nullptr, nullptr});
  worker.wait();
  try {
    worker.take();
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.subject()).find("no-such-map.exr"), std::string::npos) << e.subject();
  }
  EXPECT_FALSE(worker.take());  // given once
}

}  // namespace
}  // namespace envlight::view
