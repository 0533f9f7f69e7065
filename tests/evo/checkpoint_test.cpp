#include "evo/detail/checkpoint.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/bytes.h"
#include "evo/evolution.h"
#include "evo_test_util.h"
#include "robot/codec.h"

namespace adam::evo {
namespace {

using testing::analytic_fitness;
using testing::small_config;

// `bytes` as an older version wrote them: without the last `dropped` bytes of the payload,
// with that version's number, size and checksum
std::string as_older(std::string bytes, std::size_t dropped, std::uint32_t version) {
  bytes = bytes.substr(0, bytes.size() - dropped - 8);
  bytes[8] = static_cast<char>(version);
  core::ByteWriter size;
  size.u64(bytes.size() - 20);  // the payload after magic, version and size
  bytes.replace(12, 8, size.bytes());
  core::ByteWriter sum;
  sum.u64(core::fnv1a64(bytes));
  return bytes + sum.bytes();
}

// the population as a version without farthest and nominal distances reads it: each its
// fitness
std::vector<Individual> without_farthest(std::vector<Individual> population) {
  for (auto& ind : population) ind.farthest = ind.nominal = ind.fitness;
  return population;
}

// the population as a version without verified flags reads it: none verified (nor any
// farthest distance)
std::vector<Individual> unverified(std::vector<Individual> population) {
  for (auto& ind : population) ind.verified = false;
  return without_farthest(population);
}

// the population as a version without body ages reads it: each body as old as its member
// (and none verified)
std::vector<Individual> bodies_born_with_members(std::vector<Individual> population) {
  for (auto& ind : population) ind.body_born = ind.born;
  return unverified(population);
}

Evolution started(const Config& c, std::uint64_t seed, Evaluator& e, int iterations) {
  auto run = Evolution::create(c, seed);
  EXPECT_TRUE(run.ok());
  run->initialize(e);
  for (int i = 0; i < iterations && !run->finished(); ++i) run->step(e);
  return std::move(run).value();
}

TEST(Checkpoint, RoundTripIsExact) {
  FunctionEvaluator eval(analytic_fitness);
  Evolution run = started(small_config(10, 5), 11, eval, 3);
  run.set_wall_seconds(0.1);
  const std::string bytes = run.checkpoint();
  const auto restored = Evolution::restore(bytes);
  ASSERT_TRUE(restored.ok()) << core::format_all(restored.diagnostics());
  EXPECT_TRUE(restored->state() == run.state());
  EXPECT_EQ(restored->checkpoint(), bytes);
  EXPECT_EQ(restored->log().back().wall_seconds, 0.1);
}

TEST(Checkpoint, AResumedRunEndsBitIdenticalToAnUninterruptedOne) {
  FunctionEvaluator eval(analytic_fitness);
  const Config c = small_config(12, 8);
  const Evolution whole = started(c, 21, eval, 8);
  ASSERT_TRUE(whole.finished());
  for (int stop_after : {0, 1, 4, 7}) {
    const Evolution first = started(c, 21, eval, stop_after);
    auto resumed = Evolution::restore(first.checkpoint());
    ASSERT_TRUE(resumed.ok());
    while (!resumed->finished()) resumed->step(eval);
    EXPECT_EQ(resumed->checkpoint(), whole.checkpoint()) << "stopped after " << stop_after;
    EXPECT_EQ(resumed->log(), whole.log());
  }
  // even before the first population
  auto fresh = Evolution::create(c, 21);
  auto resumed = Evolution::restore(fresh->checkpoint());
  ASSERT_TRUE(resumed.ok());
  EXPECT_FALSE(resumed->initialized());
  resumed->initialize(eval);
  while (!resumed->finished()) resumed->step(eval);
  EXPECT_EQ(resumed->checkpoint(), whole.checkpoint());
}

TEST(Checkpoint, TruncatedCheckpointsAreRefused) {
  FunctionEvaluator eval(analytic_fitness);
  const std::string bytes = started(small_config(6, 3), 31, eval, 2).checkpoint();
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    const auto r = decode_checkpoint(std::string_view(bytes).substr(0, size), "run/checkpoint.bin");
    ASSERT_FALSE(r.ok()) << size;
    ASSERT_EQ(r.diagnostics().size(), 1u);
    const std::string message = r.diagnostics()[0].format();
    EXPECT_EQ(message.rfind("run/checkpoint.bin: error: cannot resume from this checkpoint: ", 0), 0u) << message;
    if (size >= 8) {
      EXPECT_NE(message.find("truncated"), std::string::npos) << message;
    }
  }
}

TEST(Checkpoint, EveryFlippedByteIsRefused) {
  FunctionEvaluator eval(analytic_fitness);
  const std::string bytes = started(small_config(4, 2), 41, eval, 2).checkpoint();
  ASSERT_TRUE(decode_checkpoint(bytes).ok());
  for (std::size_t i = 0; i < bytes.size(); ++i)
    for (int mask : {0x01, 0x80}) {
      std::string bad = bytes;
      bad[i] = static_cast<char>(bad[i] ^ mask);
      ASSERT_FALSE(decode_checkpoint(bad).ok()) << "byte " << i;
    }
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  EXPECT_EQ(decode_checkpoint(flipped).diagnostics()[0].message,
            "cannot resume from this checkpoint: its checksum does not match (the file is corrupt)");
}

TEST(Checkpoint, OtherFilesAndVersionsAreRefusedByName) {
  EXPECT_EQ(decode_checkpoint("robot walker\nbody { module m0 rigid }\n").diagnostics()[0].message,
            "cannot resume from this checkpoint: it is not an Adam evolution checkpoint");
  FunctionEvaluator eval(analytic_fitness);
  std::string bytes = started(small_config(4, 1), 51, eval, 0).checkpoint();
  EXPECT_NE(decode_checkpoint(bytes + "x").diagnostics()[0].message.find("1 unexpected bytes at the end"),
            std::string::npos);
  const auto next = static_cast<char>(kCheckpointVersion + 1);
  bytes[8] = next;  // the version field, little-endian
  const auto refused = decode_checkpoint(bytes);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.diagnostics()[0].message, "cannot resume from this checkpoint: version " +
                                                  std::to_string(kCheckpointVersion + 1) +
                                                  " is not supported (this build reads versions " +
                                                  std::to_string(kCheckpointVersionWithoutContext) + " to " +
                                                  std::to_string(kCheckpointVersion) + ")");
}

TEST(Checkpoint, TheContextTravelsAndAVersion2CheckpointStillReads) {
  FunctionEvaluator eval(analytic_fitness);
  Evolution run = started(small_config(4, 2), 52, eval, 1);
  run.set_context("seed = 52\n");
  const auto back = Evolution::restore(run.checkpoint());
  ASSERT_TRUE(back.ok()) << core::format_all(back.diagnostics());
  EXPECT_EQ(back->context(), "seed = 52\n");
  EXPECT_EQ(back->checkpoint(), run.checkpoint());

  // the same state as version 2 wrote it: no context after the failures
  GaState old = back->state();
  old.context.clear();
  // without the empty context (4 bytes), robust_evaluations (4), one_frequency (4),
  // protect_new_bodies (4), the four members' body_born (4 each), verify_top (4) and each
  // log row's verified (4 each), smallest_scale (8), the members' verified flags (1 each),
  // verify_agreement (8) and the members' farthest and nominal distances (16 each)
  const auto read =
      decode_checkpoint(as_older(encode_checkpoint(old), 52 + 4 * old.log.size() + 17 * old.population.size(), kCheckpointVersionWithoutContext));
  ASSERT_TRUE(read.ok()) << core::format_all(read.diagnostics());
  EXPECT_TRUE(read->context.empty());
  EXPECT_EQ(read->config.robust_evaluations, 1);  // what a run of that version evaluated with
  EXPECT_EQ(read->config.genes.one_frequency, 0);  // and how it drew frequencies
  EXPECT_EQ(read->config.protect_new_bodies, 0);   // and how it ranked
  EXPECT_EQ(read->population, bodies_born_with_members(old.population));
}

TEST(Checkpoint, AVersion4CheckpointDrewAFrequencyPerModule) {
  FunctionEvaluator eval(analytic_fitness);
  Config c = small_config(4, 2);
  c.robust_evaluations = 3;
  c.genes.one_frequency = 1;
  const GaState now = started(c, 53, eval, 1).state();
  const auto read =
      decode_checkpoint(as_older(encode_checkpoint(now), 44 + 4 * now.log.size() + 17 * now.population.size(), kCheckpointVersionWithoutOneFrequency));
  ASSERT_TRUE(read.ok()) << core::format_all(read.diagnostics());
  EXPECT_EQ(read->config.genes.one_frequency, 0);
  EXPECT_EQ(read->config.robust_evaluations, 3);
  EXPECT_EQ(read->population, bodies_born_with_members(now.population));
}

TEST(Checkpoint, BodyAgesTravelAndAVersion5CheckpointRankedByFitnessAlone) {
  FunctionEvaluator eval(analytic_fitness);
  Config c = small_config(20, 8);
  c.protect_new_bodies = 1;
  const GaState now = started(c, 66, eval, 8).state();
  // some member keeps a body older than itself, or the test would show nothing
  ASSERT_TRUE(std::any_of(now.population.begin(), now.population.end(),
                          [](const Individual& ind) { return ind.body_born < ind.born; }));
  const auto back = decode_checkpoint(encode_checkpoint(now));
  ASSERT_TRUE(back.ok()) << core::format_all(back.diagnostics());
  EXPECT_EQ(back->population, now.population);
  EXPECT_EQ(back->config.protect_new_bodies, 1);

  // without protect_new_bodies (4 bytes), the 20 body_born (4 each), verify_top (4), the log
  // rows' verified (4 each), smallest_scale (8), the verified flags (1 each),
  // verify_agreement (8) and the farthest and nominal distances (16 each)
  const auto read =
      decode_checkpoint(as_older(encode_checkpoint(now), 104 + 4 * now.log.size() + 17 * now.population.size(), kCheckpointVersionWithoutProtection));
  ASSERT_TRUE(read.ok()) << core::format_all(read.diagnostics());
  EXPECT_EQ(read->config.protect_new_bodies, 0);
  EXPECT_EQ(read->config.genes.one_frequency, now.config.genes.one_frequency);
  EXPECT_EQ(read->population, bodies_born_with_members(now.population));
}

TEST(Checkpoint, VerifyTopAndTheVerifiedCountTravelAndOlderCheckpointsVerifiedNoChild) {
  FunctionEvaluator eval(analytic_fitness, one_part(analytic_fitness));
  Config c = small_config(6, 3);
  c.verify_top = 2;
  const GaState now = started(c, 67, eval, 2).state();
  const auto back = decode_checkpoint(encode_checkpoint(now));
  ASSERT_TRUE(back.ok()) << core::format_all(back.diagnostics());
  EXPECT_EQ(back->config.verify_top, 2);
  EXPECT_TRUE(*back == now);
  // some child was verified, and the count travels with the log
  ASSERT_TRUE(std::any_of(now.log.begin(), now.log.end(), [](const LogRow& r) { return r.verified > 0; }));
  EXPECT_EQ(back->log, now.log);
  // without verify_top (4 bytes), the log rows' verified (4 each), smallest_scale (8), the
  // verified flags (1 each), verify_agreement (8) and the farthest and nominal distances (16 each)
  const auto read =
      decode_checkpoint(as_older(encode_checkpoint(now), 20 + 4 * now.log.size() + 17 * now.population.size(), kCheckpointVersionWithoutVerifyTop));
  ASSERT_TRUE(read.ok()) << core::format_all(read.diagnostics());
  EXPECT_EQ(read->config.verify_top, 0);
  EXPECT_EQ(read->config.protect_new_bodies, now.config.protect_new_bodies);
  EXPECT_EQ(read->population, unverified(now.population));
  for (const auto& row : read->log) EXPECT_EQ(row.verified, 0);
  // a version 7 checkpoint had verify_top but no count of verified children
  const auto seven =
      decode_checkpoint(as_older(encode_checkpoint(now), 16 + 4 * now.log.size() + 17 * now.population.size(), kCheckpointVersionWithoutVerified));
  ASSERT_TRUE(seven.ok()) << core::format_all(seven.diagnostics());
  EXPECT_EQ(seven->config.verify_top, 2);
  for (const auto& row : seven->log) EXPECT_EQ(row.verified, 0);
}

TEST(Checkpoint, SmallestScaleTravelsAndAVersion8CheckpointMutatedAtTheFullSigmas) {
  FunctionEvaluator eval(analytic_fitness);
  Config c = small_config(6, 3);
  c.mutation.smallest_scale = 0.1;
  const GaState now = started(c, 68, eval, 2).state();
  const auto back = decode_checkpoint(encode_checkpoint(now));
  ASSERT_TRUE(back.ok()) << core::format_all(back.diagnostics());
  EXPECT_EQ(back->config.mutation.smallest_scale, 0.1);
  EXPECT_TRUE(*back == now);
  // without smallest_scale (8 bytes), the members' verified flags (1 each),
  // verify_agreement (8) and the farthest and nominal distances (16 each)
  const auto eight = decode_checkpoint(as_older(encode_checkpoint(now), 16 + 17 * now.population.size(), kCheckpointVersionWithoutSmallestScale));
  ASSERT_TRUE(eight.ok()) << core::format_all(eight.diagnostics());
  EXPECT_EQ(eight->config.mutation.smallest_scale, 1.0);
  EXPECT_EQ(eight->log, now.log);
  for (const auto& ind : eight->population) EXPECT_FALSE(ind.verified);
}

TEST(Checkpoint, TheAgreementAndTheDistancesItJudgesTravelAndAVersion9CheckpointFailedNoneForIt) {
  // the reference conditions go farther than the nominal ones or less far, so the farthest
  // and the nominal distances differ from the fitness
  FunctionEvaluator eval(analytic_fitness, one_part([](const robot::Robot& r) {
                           Evaluation e = analytic_fitness(r);
                           e.fitness *= r.modules.size() % 2 == 0 ? 1.2 : 0.9;
                           return e;
                         }));
  Config c = small_config(6, 3);
  c.verify_top = 6;  // all of them
  c.verify_agreement = 0.5;
  const GaState now = started(c, 69, eval, 2).state();
  ASSERT_TRUE(std::any_of(now.population.begin(), now.population.end(),
                          [](const Individual& ind) { return ind.farthest > ind.fitness; }));
  ASSERT_TRUE(std::any_of(now.population.begin(), now.population.end(),
                          [](const Individual& ind) { return ind.nominal > ind.fitness; }));
  const auto back = decode_checkpoint(encode_checkpoint(now));
  ASSERT_TRUE(back.ok()) << core::format_all(back.diagnostics());
  EXPECT_EQ(back->config.verify_agreement, 0.5);
  EXPECT_TRUE(*back == now);
  // without verify_agreement (8 bytes) and the farthest and nominal distances (16 each)
  const auto nine = decode_checkpoint(as_older(encode_checkpoint(now), 8 + 16 * now.population.size(), kCheckpointVersionWithoutAgreement));
  ASSERT_TRUE(nine.ok()) << core::format_all(nine.diagnostics());
  EXPECT_EQ(nine->config.verify_agreement, 0.0);
  EXPECT_EQ(nine->config.mutation.smallest_scale, now.config.mutation.smallest_scale);
  EXPECT_EQ(nine->population, without_farthest(now.population));
}

TEST(Checkpoint, AConsistentlyForgedStateIsStillChecked) {
  // a checksum can be recomputed; the contents are checked as well
  FunctionEvaluator eval(analytic_fitness);
  GaState s = started(small_config(4, 3), 61, eval, 1).state();
  s.population.pop_back();
  EXPECT_EQ(decode_checkpoint(encode_checkpoint(s)).diagnostics()[0].message,
            "cannot resume from this checkpoint: it is inconsistent: the population has 3 members, the config says 4");
  s = started(small_config(4, 3), 61, eval, 1).state();
  s.population[1].body_born = s.population[1].born + 1;
  EXPECT_EQ(decode_checkpoint(encode_checkpoint(s)).diagnostics()[0].message,
            "cannot resume from this checkpoint: it is inconsistent: member " + std::to_string(s.population[1].id) +
                "'s body is younger than it");
  s = started(small_config(4, 3), 61, eval, 1).state();
  s.config.crossover_rate = 2;
  EXPECT_EQ(decode_checkpoint(encode_checkpoint(s)).diagnostics()[0].message,
            "cannot resume from this checkpoint: its config is invalid: crossover_rate 2 outside [0, 1]");
}

TEST(Checkpoint, EveryConfigFieldSurvives) {
  Config c;
  c.population = 7;
  c.iterations = 9;
  c.crossover_rate = 0.25;
  c.mutation = {.number_rate = 0.5,
                .angle_sigma = 0.11,
                .amplitude_sigma = 0.12,
                .frequency_sigma = 0.13,
                .phase_sigma = 0.14,
                .smallest_scale = 0.15,
                .parent_face_rate = 0.21,
                .child_face_rate = 0.22,
                .orient_rate = 0.23,
                .kind_rate = 0.24,
                .delete_rate = 0.31,
                .grow_rate = 0.32};
  c.genes = {45, 0.75, 1.5, 1};
  c.min_random_modules = 3;
  c.max_random_modules = 5;
  c.max_modules = 11;
  c.robust_evaluations = 3;
  c.protect_new_bodies = 1;
  c.workers = 4;
  c.worker_time_limit = 12.5;
  c.geometry = {0.05, 0.2};
  ASSERT_TRUE(validate(c).empty());
  GaState s;
  s.config = c;
  s.seed = 0xfedcba9876543210ULL;
  const auto r = decode_checkpoint(encode_checkpoint(s));
  ASSERT_TRUE(r.ok()) << core::format_all(r.diagnostics());
  EXPECT_TRUE(r->config == c);
  EXPECT_EQ(r->seed, s.seed);
}

TEST(RobotCodec, RoundTripIsBitExact) {
  robot::Robot r;
  r.name = "codec";
  r.modules.resize(3);
  r.modules[0].angle = -0.0;
  r.modules[0].kind = robot::Kind::powered;
  r.modules[0].amplitude = 0.1 + 0.2;
  r.modules[0].phase = 359.99999999999994;
  r.modules[1] = {robot::Kind::elastic, 1e-300, 0, 1, 0, 0, 9, 4, 3};
  r.modules[2] = {robot::Kind::rigid, 90, 0, 1, 0, 1, 5, 0, 1};
  const auto back = robot::decode_robot(encode_robot(r));
  ASSERT_TRUE(back.has_value());
  EXPECT_TRUE(robot::identical(*back, r));
  EXPECT_TRUE(std::signbit(back->modules[0].angle));
  // malformed: cut short, or a module hung on a later one
  const std::string bytes = robot::encode_robot(r);
  EXPECT_FALSE(robot::decode_robot(std::string_view(bytes).substr(0, bytes.size() - 1)).has_value());
  robot::Robot bad = r;
  bad.modules[1].parent = 2;
  EXPECT_FALSE(robot::decode_robot(encode_robot(bad)).has_value());
  bad = r;
  bad.modules[2].orient = 4;
  EXPECT_FALSE(robot::decode_robot(encode_robot(bad)).has_value());
}

}  // namespace
}  // namespace adam::evo
