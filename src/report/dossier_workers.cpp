#include "report/dossier_workers.h"

#include <cstdlib>
#include <exception>
#include <string_view>
#include <system_error>

#include "core/bytes.h"
#include "core/machine.h"
#include "report/dossier_subject.h"

namespace adam::report {

namespace {

// a dossier may take minutes on a slow machine; a worker that takes longer has hung
constexpr double kDossierTimeLimit = 600.0;

void write_diagnostics(core::ByteWriter& out, const core::Diagnostics& all) {
  out.u32(static_cast<std::uint32_t>(all.size()));
  for (const core::Diagnostic& d : all) {
    out.u8(static_cast<std::uint8_t>(d.severity));
    out.str(d.file);
    out.i32(d.line);
    out.i32(d.column);
    out.str(d.message);
  }
}

core::Diagnostics read_diagnostics(core::ByteReader& in) {
  constexpr std::size_t kLeast = 17;  // bytes of a diagnostic with empty texts
  const std::uint32_t count = in.u32();
  if (count > in.remaining() / kLeast) in.fail();
  core::Diagnostics all;
  for (std::uint32_t k = 0; k < count && in.ok(); ++k) {
    core::Diagnostic d;
    const std::uint8_t severity = in.u8();
    if (severity > static_cast<std::uint8_t>(core::Severity::note)) in.fail();
    d.severity = static_cast<core::Severity>(severity);
    d.file = in.str();
    d.line = in.i32();
    d.column = in.i32();
    d.message = in.str();
    all.push_back(std::move(d));
  }
  return all;
}

// the worker's side: a job is the robot's id and the dossier's folder, its reply the
// dossier's numbers and notes, or why it failed
std::string serve(const runs::RunFolder& folder, std::string_view job) {
  ::setenv("LP_NUM_THREADS", "0", 0);  // before the worker's first drawing creates llvmpipe
  core::ByteReader in(job);
  const std::uint64_t id = in.u64();
  const std::string dir = in.str();
  core::ByteWriter out;
  core::Result<MadeDossier> made = core::error_at(dir, 0, 0, "a malformed dossier job");
  if (in.ok() && in.at_end()) {
    try {
      auto robot = run_robot(folder, id);
      made = robot ? make_dossier(*robot, dir) : core::Result<MadeDossier>(robot.diagnostics());
    } catch (const std::exception& e) {
      made = core::error_at(dir, 0, 0, std::string("the dossier failed: ") + e.what());
    }
  }
  out.u8(made ? 1 : 0);
  if (made) {
    out.str(made->index);
    out.f64(made->distance);
    out.u64(made->bytes);
    write_diagnostics(out, made->notes);
  } else {
    write_diagnostics(out, made.diagnostics());
  }
  return out.take();
}

}  // namespace

DossierWorkers::DossierWorkers(const runs::RunFolder& folder, int workers)
    : m_pool([folder](std::string_view job) { return serve(folder, job); }, {workers, kDossierTimeLimit, false}) {}

std::unique_ptr<DossierWorkers> DossierWorkers::start(const runs::RunFolder& folder) {
  const int processors = core::processor_count();
  if (processors < 2 || core::thread_count() != 1) return nullptr;
  try {
    return std::make_unique<DossierWorkers>(folder, processors);
  } catch (const std::system_error&) {
    return nullptr;  // no processes to be had: the dossiers are made here instead
  }
}

std::vector<core::Result<MadeDossier>> DossierWorkers::make(const std::vector<DossierJob>& jobs,
                                                             const std::function<bool()>& stop) {
  std::vector<std::string> bytes;
  for (const DossierJob& j : jobs) {
    core::ByteWriter out;
    out.u64(j.id);
    out.str(j.dir);
    bytes.push_back(out.take());
  }
  const std::vector<farm::Reply> replies = m_pool.run(bytes, stop);
  std::vector<core::Result<MadeDossier>> out;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const farm::Reply& r = replies[k];
    const auto failed = [&](const std::string& why) {
      return core::error_at(jobs[k].dir, 0, 0, "the dossier of robot " + std::to_string(jobs[k].id) + ": " + why);
    };
    if (!r.failure.empty()) {
      out.emplace_back(failed(r.failure));
      continue;
    }
    core::ByteReader in(r.bytes);
    const bool ok = in.u8() == 1;
    MadeDossier made;
    core::Diagnostics why;
    if (ok) {
      made.index = in.str();
      made.distance = in.f64();
      made.bytes = in.u64();
      made.notes = read_diagnostics(in);
    } else {
      why = read_diagnostics(in);
    }
    if (!in.ok() || !in.at_end()) out.emplace_back(failed("the worker sent a malformed reply"));
    else if (ok) out.emplace_back(std::move(made));
    else out.emplace_back(std::move(why));
  }
  return out;
}

}  // namespace adam::report
