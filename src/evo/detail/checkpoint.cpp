#include "evo/detail/checkpoint.h"

#include <optional>

#include "core/bytes.h"
#include "robot/codec.h"

namespace adam::evo {

namespace {

constexpr std::string_view kMagic = "ADAMEVO\n";
constexpr std::size_t kHeaderBytes = 8 + 4 + 8;
constexpr std::size_t kChecksumBytes = 8;

// [config] every field, in declaration order
void write_config(core::ByteWriter& out, const Config& c) {
  out.i32(c.population);
  out.i32(c.iterations);
  out.f64(c.crossover_rate);
  const MutationConfig& m = c.mutation;
  for (double v : {m.number_rate, m.angle_sigma, m.amplitude_sigma, m.frequency_sigma, m.phase_sigma,
                   m.parent_face_rate, m.child_face_rate, m.orient_rate, m.kind_rate, m.delete_rate, m.grow_rate})
    out.f64(v);
  out.f64(c.genes.max_amplitude);
  out.f64(c.genes.min_frequency);
  out.f64(c.genes.max_frequency);
  out.i32(c.min_random_modules);
  out.i32(c.max_random_modules);
  out.i32(c.max_modules);
  out.i32(c.workers);
  out.f64(c.worker_time_limit);
  out.f64(c.geometry.edge);
  out.f64(c.geometry.cube_mass);
}

Config read_config(core::ByteReader& in) {
  Config c;
  c.population = in.i32();
  c.iterations = in.i32();
  c.crossover_rate = in.f64();
  MutationConfig& m = c.mutation;
  for (double* v : {&m.number_rate, &m.angle_sigma, &m.amplitude_sigma, &m.frequency_sigma, &m.phase_sigma,
                    &m.parent_face_rate, &m.child_face_rate, &m.orient_rate, &m.kind_rate, &m.delete_rate,
                    &m.grow_rate})
    *v = in.f64();
  c.genes.max_amplitude = in.f64();
  c.genes.min_frequency = in.f64();
  c.genes.max_frequency = in.f64();
  c.min_random_modules = in.i32();
  c.max_random_modules = in.i32();
  c.max_modules = in.i32();
  c.workers = in.i32();
  c.worker_time_limit = in.f64();
  c.geometry.edge = in.f64();
  c.geometry.cube_mass = in.f64();
  return c;
}

// [lineage] parents, operator and birth, shared by members and records
void write_ids(core::ByteWriter& out, const std::vector<std::uint64_t>& ids) {
  out.u8(static_cast<std::uint8_t>(ids.size()));
  for (auto id : ids) out.u64(id);
}

std::vector<std::uint64_t> read_ids(core::ByteReader& in) {
  const std::uint8_t n = in.u8();
  if (n > 2) in.fail();
  std::vector<std::uint64_t> ids;
  for (std::uint8_t i = 0; i < n && in.ok(); ++i) ids.push_back(in.u64());
  return ids;
}

Operator read_operator(core::ByteReader& in) {
  const std::uint8_t op = in.u8();
  if (op >= kOperatorCount) {
    in.fail();
    return Operator::random;
  }
  return static_cast<Operator>(op);
}

void write_record(core::ByteWriter& out, const Record& r) {
  out.u64(r.id);
  write_ids(out, r.parents);
  out.u8(static_cast<std::uint8_t>(r.op));
  out.i32(r.born);
  out.f64(r.fitness);
}

Record read_record(core::ByteReader& in) {
  Record r;
  r.id = in.u64();
  r.parents = read_ids(in);
  r.op = read_operator(in);
  r.born = in.i32();
  r.fitness = in.f64();
  return r;
}

void write_individual(core::ByteWriter& out, const Individual& ind) {
  write_record(out, record_of(ind));
  out.str(ind.failure);
  robot::write_robot(out, ind.robot);
}

Individual read_individual(core::ByteReader& in) {
  const Record r = read_record(in);
  Individual ind{r.id, r.parents, r.op, r.born, {}, r.fitness, {}};
  ind.failure = in.str();
  ind.robot = robot::read_robot(in);
  return ind;
}

void write_row(core::ByteWriter& out, const LogRow& row) {
  out.i32(row.iteration);
  out.i64(row.evaluations);
  for (double v : {row.best, row.median, row.mean, row.worst, row.mean_modules}) out.f64(v);
  out.i32(row.diversity);
  out.i32(row.invalid);
  out.i32(row.failed);
  out.f64(row.wall_seconds);
}

LogRow read_row(core::ByteReader& in) {
  LogRow row;
  row.iteration = in.i32();
  row.evaluations = in.i64();
  for (double* v : {&row.best, &row.median, &row.mean, &row.worst, &row.mean_modules}) *v = in.f64();
  row.diversity = in.i32();
  row.invalid = in.i32();
  row.failed = in.i32();
  row.wall_seconds = in.f64();
  return row;
}

void write_best(core::ByteWriter& out, const NewBest& b) {
  out.i32(b.iteration);
  out.u64(b.id);
  out.f64(b.fitness);
  robot::write_robot(out, b.robot);
}

NewBest read_best(core::ByteReader& in) {
  NewBest b;
  b.iteration = in.i32();
  b.id = in.u64();
  b.fitness = in.f64();
  b.robot = robot::read_robot(in);
  return b;
}

void write_failure(core::ByteWriter& out, const Failure& f) {
  out.i32(f.iteration);
  out.u64(f.id);
  out.str(f.reason);
}

Failure read_failure(core::ByteReader& in) {
  Failure f;
  f.iteration = in.i32();
  f.id = in.u64();
  f.reason = in.str();
  return f;
}

// a list: a u32 count, then the items; a count the input cannot hold is malformed
template <class T, class Read>
std::vector<T> read_list(core::ByteReader& in, std::size_t min_item_bytes, Read read) {
  const std::uint32_t n = in.u32();
  if (n > in.remaining() / min_item_bytes) {
    in.fail();
    return {};
  }
  std::vector<T> out;
  out.reserve(n);
  for (std::uint32_t i = 0; i < n && in.ok(); ++i) out.push_back(read(in));
  return out;
}

template <class T, class Write>
void write_list(core::ByteWriter& out, const std::vector<T>& items, Write write) {
  out.u32(static_cast<std::uint32_t>(items.size()));
  for (const auto& item : items) write(out, item);
}

// what the bytes cannot show: counts and ids that belong together; why they do not, if so
std::optional<std::string> inconsistency(const GaState& s) {
  if (!s.initialized) {
    if (s.iteration != 0 || !s.population.empty() || !s.log.empty()) return "an uninitialized run holds data";
    return std::nullopt;
  }
  if (static_cast<int>(s.population.size()) != s.config.population)
    return "the population has " + std::to_string(s.population.size()) + " members, the config says " +
           std::to_string(s.config.population);
  if (s.log.size() != static_cast<std::size_t>(s.iteration) + 1)
    return "the log has " + std::to_string(s.log.size()) + " rows for iteration " + std::to_string(s.iteration);
  if (s.bests.empty()) return "no best robot is recorded";
  for (std::size_t i = 1; i < s.archive.size(); ++i)
    if (s.archive[i].id <= s.archive[i - 1].id) return "the archive is out of order";
  for (const auto& ind : s.population) {
    if (ind.id >= s.next_id) return "member " + std::to_string(ind.id) + " is not born yet";
    if (ind.robot.modules.empty()) return "member " + std::to_string(ind.id) + " has no modules";
    if (ind.body_born > ind.born) return "member " + std::to_string(ind.id) + "'s body is younger than it";
  }
  return std::nullopt;
}

}  // namespace

std::string encode_checkpoint(const GaState& s) {
  core::ByteWriter payload;
  write_config(payload, s.config);
  payload.u64(s.seed);
  payload.u8(s.initialized ? 1 : 0);
  payload.i32(s.iteration);
  payload.u64(s.next_id);
  payload.i64(s.evaluations);
  write_list(payload, s.population, write_individual);
  write_list(payload, s.archive, write_record);
  write_list(payload, s.log, write_row);
  write_list(payload, s.bests, write_best);
  write_list(payload, s.failures, write_failure);
  payload.str(s.context);
  payload.i32(s.config.robust_evaluations);
  payload.i32(s.config.genes.one_frequency);
  payload.i32(s.config.protect_new_bodies);
  for (const auto& ind : s.population) payload.i32(ind.body_born);
  payload.i32(s.config.verify_top);
  for (const auto& row : s.log) payload.i32(row.verified);
  payload.f64(s.config.mutation.smallest_scale);
  for (const auto& ind : s.population) payload.u8(ind.verified ? 1 : 0);
  payload.f64(s.config.verify_agreement);
  for (const auto& ind : s.population) {
    payload.f64(ind.farthest);
    payload.f64(ind.nominal);
  }

  core::ByteWriter out;
  out.raw(kMagic);
  out.u32(kCheckpointVersion);
  out.u64(payload.bytes().size());
  out.raw(payload.bytes());
  out.u64(core::fnv1a64(out.bytes()));
  return out.take();
}

core::Result<GaState> decode_checkpoint(std::string_view bytes, const std::string& file) {
  const auto refuse = [&](const std::string& why) {
    return core::Diagnostic{core::Severity::error, file, 0, 0, "cannot resume from this checkpoint: " + why};
  };
  if (bytes.size() < kMagic.size() || bytes.substr(0, kMagic.size()) != kMagic)
    return refuse("it is not an Adam evolution checkpoint");
  if (bytes.size() < kHeaderBytes + kChecksumBytes)
    return refuse("it is truncated (" + std::to_string(bytes.size()) + " bytes)");
  core::ByteReader header(bytes.substr(kMagic.size(), kHeaderBytes - kMagic.size()));
  const std::uint32_t version = header.u32();
  const std::uint64_t size = header.u64();
  if (version < kCheckpointVersionWithoutContext || version > kCheckpointVersion)
    return refuse("version " + std::to_string(version) + " is not supported (this build reads versions " +
                  std::to_string(kCheckpointVersionWithoutContext) + " to " + std::to_string(kCheckpointVersion) + ")");
  const std::uint64_t expected = kHeaderBytes + size + kChecksumBytes;
  if (size > bytes.size() || bytes.size() < expected)
    return refuse("it is truncated (" + std::to_string(bytes.size()) + " bytes, the header announces " +
                  std::to_string(expected) + ")");
  if (bytes.size() > expected)
    return refuse("it has " + std::to_string(bytes.size() - expected) + " unexpected bytes at the end");
  core::ByteReader trailer(bytes.substr(bytes.size() - kChecksumBytes));
  if (trailer.u64() != core::fnv1a64(bytes.substr(0, bytes.size() - kChecksumBytes)))
    return refuse("its checksum does not match (the file is corrupt)");

  core::ByteReader in(bytes.substr(kHeaderBytes, size));
  GaState s;
  s.config = read_config(in);
  s.seed = in.u64();
  const std::uint8_t initialized = in.u8();
  if (initialized > 1) in.fail();
  s.initialized = initialized == 1;
  s.iteration = in.i32();
  s.next_id = in.u64();
  s.evaluations = in.i64();
  s.population = read_list<Individual>(in, 8, read_individual);
  s.archive = read_list<Record>(in, 8, read_record);
  s.log = read_list<LogRow>(in, 8, read_row);
  s.bests = read_list<NewBest>(in, 8, read_best);
  s.failures = read_list<Failure>(in, 12, read_failure);
  if (version >= kCheckpointVersionWithoutRobust) s.context = in.str();
  s.config.robust_evaluations = version >= kCheckpointVersionWithoutOneFrequency ? in.i32() : 1;
  s.config.genes.one_frequency = version >= kCheckpointVersionWithoutProtection ? in.i32() : 0;
  const bool aged = version >= kCheckpointVersionWithoutVerifyTop;
  s.config.protect_new_bodies = aged ? in.i32() : 0;
  for (auto& ind : s.population) ind.body_born = aged ? in.i32() : ind.born;
  s.config.verify_top = version >= kCheckpointVersionWithoutVerified ? in.i32() : 0;
  for (auto& row : s.log) row.verified = version >= kCheckpointVersionWithoutSmallestScale ? in.i32() : 0;
  const bool scaled = version >= kCheckpointVersionWithoutAgreement;
  s.config.mutation.smallest_scale = scaled ? in.f64() : 1.0;
  for (auto& ind : s.population) {
    const std::uint8_t verified = scaled ? in.u8() : 0;
    if (verified > 1) in.fail();
    ind.verified = verified == 1;
  }
  const bool current = version >= kCheckpointVersion;
  s.config.verify_agreement = current ? in.f64() : 0.0;
  for (auto& ind : s.population) {
    ind.farthest = current ? in.f64() : ind.fitness;
    ind.nominal = current ? in.f64() : ind.fitness;
  }
  if (!in.ok() || !in.at_end()) return refuse("its contents are malformed");
  const core::Diagnostics config_problems = validate(s.config);
  if (!config_problems.empty()) return refuse("its config is invalid: " + config_problems.front().message);
  if (const auto why = inconsistency(s)) return refuse("it is inconsistent: " + *why);
  return s;
}

}  // namespace adam::evo
