#include "core/io/localizer_config_yaml.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

TEST(LocalizerConfigYaml, OverridesOnlyTheGivenKeys) {
  const auto config = parse_localizer_config(
      "optimizer:\n  kind: ga\n  pso:\n    population: 50\nalm:\n  max_rotation_error_deg: 10\n"
      "seed: 99\n",
      "test.yaml", default_preset());
  ASSERT_TRUE(config.ok()) << config.error();
  EXPECT_EQ(config->optimizer.kind, OptimizerKind::kGa);
  EXPECT_EQ(config->optimizer.pso.population, 50);
  EXPECT_NEAR(config->alm.max_rotation_error_rad, deg_to_rad(10), 1e-12);
  EXPECT_EQ(config->seed, 99u);
  EXPECT_EQ(config->optimizer.stopping.max_iterations,
            default_preset().optimizer.stopping.max_iterations);  // untouched
}

TEST(LocalizerConfigYaml, PresetKeyPicksTheBase) {
  const auto config = parse_localizer_config("preset: paper\n", "p.yaml", default_preset());
  ASSERT_TRUE(config.ok()) << config.error();
  EXPECT_EQ(config->alm.check, AlmCheck::kMagnitude);
  EXPECT_EQ(config->beams.central_beams, 11);
}

TEST(LocalizerConfigYaml, ErrorsNameTheKey) {
  auto typo = parse_localizer_config("alm:\n  max_repeat: 3\n", "c.yaml", default_preset());
  ASSERT_FALSE(typo.ok());
  EXPECT_EQ(
      typo.error().rfind("c.yaml: alm.max_repeat: unknown key; did you mean alm.max_repeats", 0),
      0u)
      << typo.error();
  auto bad = parse_localizer_config("optimizer:\n  pso:\n    population: lots\n", "c.yaml",
                                    default_preset());
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error(), "c.yaml: optimizer.pso.population: expected an integer, got 'lots'");
  auto range =
      parse_localizer_config("optimizer:\n  pso:\n    population: 1\n", "c.yaml", default_preset());
  ASSERT_FALSE(range.ok());
  EXPECT_NE(range.error().find("optimizer.pso.population is 1"), std::string::npos);
  auto kind = parse_localizer_config("optimizer: {kind: annealing}\n", "c.yaml", default_preset());
  ASSERT_FALSE(kind.ok());
  EXPECT_NE(kind.error().find("optimizer.kind"), std::string::npos);
}

TEST(LocalizerConfigYaml, UnknownKeyListsCloseMatchesAndWhereTheKeysAre) {
  auto bare = parse_localizer_config("population: 40\n", "c.yaml", default_preset());
  ASSERT_FALSE(bare.ok());
  EXPECT_NE(bare.error().find("population: unknown key; did you mean "), std::string::npos)
      << bare.error();
  EXPECT_NE(bare.error().find("optimizer.pso.population"), std::string::npos) << bare.error();
  EXPECT_NE(bare.error().find("(every key: "), std::string::npos) << bare.error();
  auto unrelated = parse_localizer_config("walls: 3\n", "c.yaml", default_preset());
  ASSERT_FALSE(unrelated.ok());
  EXPECT_EQ(unrelated.error().find("did you mean"), std::string::npos) << unrelated.error();
}

TEST(LocalizerConfigYaml, SeedRefusesNegativeAndOverflow) {
  for (const char* bad : {"-3", "18446744073709551616", "1.5"}) {
    auto seed =
        parse_localizer_config(std::string("seed: ") + bad + "\n", "c.yaml", default_preset());
    ASSERT_FALSE(seed.ok()) << bad;
    EXPECT_NE(seed.error().find("c.yaml: seed: "), std::string::npos) << seed.error();
  }
  auto max = parse_localizer_config("seed: 18446744073709551615\n", "c.yaml", default_preset());
  ASSERT_TRUE(max.ok()) << max.error();
  EXPECT_EQ(max->seed, UINT64_MAX);
}

TEST(LocalizerConfigYaml, DumpReadsBackToTheSameConfig) {
  LocalizerConfig original = paper_preset();
  original.seed = 12345678901234ULL;
  original.tracking.window_m = 0.7;
  original.alm.max_rotation_error_rad = 0.3;
  const auto back = parse_localizer_config(to_yaml(original), "dump", default_preset());
  ASSERT_TRUE(back.ok()) << back.error() << "\n" << to_yaml(original);
  EXPECT_EQ(to_yaml(*back), to_yaml(original));
  EXPECT_EQ(back->seed, original.seed);
  EXPECT_NEAR(back->alm.max_rotation_error_rad, 0.3, 1e-12);
  EXPECT_EQ(back->distance.mode, DistanceMode::kEquidistantPoints);
}

TEST(LocalizerConfigYaml, EveryPresetDumpReadsBackExactly) {
  for (const LocalizerConfig& preset : {default_preset(), paper_preset(), room_preset()}) {
    const auto back = parse_localizer_config(to_yaml(preset), "dump", paper_preset());
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_TRUE(*back == preset) << to_yaml(preset);
  }
  // Degrees are written as typed: 15 deg, not 15.000000000000002.
  EXPECT_NE(to_yaml(default_preset()).find("max_rotation_error_deg: 15\n"), std::string::npos)
      << to_yaml(default_preset());
}

TEST(LocalizerConfigYaml, UnknownKeyHintNamesTheSchemaCommand) {
  auto typo = parse_localizer_config("alm:\n  max_repeat: 3\n", "c.yaml", default_preset());
  ASSERT_FALSE(typo.ok());
  EXPECT_NE(typo.error().find("psoloc config schema"), std::string::npos) << typo.error();
}

}  // namespace
}  // namespace psoloc
