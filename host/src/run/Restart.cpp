#include "run/Restart.hpp"

#include "output/H5File.hpp"
#include "vedo/Error.hpp"
#include "vedo/Simulation.hpp"

#include <cmath>

namespace vedo::host {

namespace {

[[noreturn]] void bad(const std::string& path, const std::string& why) {
  throw InputError(SourceLoc{path, 0, 0}, "cannot restart from this file: " + why);
}

h5::File openResult(const std::string& path) {
  try {
    return h5::File::open(path);
  } catch (const std::exception& e) {
    bad(path, std::string("not a readable HDF5 file (") + e.what() + ")");
  }
}

Vec3 row3(const std::vector<double>& a, std::size_t r) {
  return Vec3(a[3 * r], a[3 * r + 1], a[3 * r + 2]);
}

} // namespace

RestartSource readRestartSource(const std::string& path) {
  h5::File f = openResult(path);
  if (!f.exists("meta")) bad(path, "no /meta group (not a vedo-sim result file)");
  h5::Group meta = f.openGroup("meta");
  if (!meta.hasAttribute("format") || meta.stringAttribute("format") != "vedo-results")
    bad(path, "not a vedo-sim result file");
  return {meta.stringAttribute("scenario"), meta.stringAttribute("scenario_file")};
}

std::uint64_t restoreCheckpoint(Simulation& sim, const std::string& path, long long frame) {
  h5::File f = openResult(path);
  if (!f.exists("checkpoint"))
    bad(path, "it holds no checkpoints (write them with system.output: {checkpoint: true})");
  h5::Group cp = f.openGroup("checkpoint");
  const auto valid = cp.openDataset("valid").read<std::uint8_t>();
  std::uint64_t at = 0;
  if (frame < 0) {
    long long last = -1;
    for (std::size_t k = 0; k < valid.size(); ++k)
      if (valid[k]) last = (long long)k;
    if (last < 0) bad(path, "it has no restart point (no output step was written)");
    at = std::uint64_t(last);
  } else {
    if (std::uint64_t(frame) >= valid.size())
      bad(path, "frame " + std::to_string(frame) + " does not exist (frames 0.." +
                    std::to_string(valid.size()) + ")");
    if (!valid[std::size_t(frame)])
      bad(path, "frame " + std::to_string(frame) +
                    " was written at an interrupt, not at an output step; restart points: "
                    "frames with /checkpoint/valid = 1");
    at = std::uint64_t(frame);
  }

  const auto ids = f.openGroup("static").openDataset("id").read<std::uint64_t>();
  const std::size_t made = sim.bodies.size() + sim.pendingCount();
  if (ids.size() != made)
    bad(path, std::to_string(ids.size()) + " bodies in the file, " + std::to_string(made) +
                  " made by its scenario now");
  // Insertion: the bodies each rule had placed by this frame enter first
  // (their state is read below with the others').
  const std::size_t rules = sim.insertions.size();
  if (rules > 0 || cp.exists("inserted")) {
    if (!cp.exists("inserted"))
      bad(path, "its scenario inserts bodies but the file records no insertion state");
    const auto row = cp.openDataset("inserted").readRows<std::uint64_t>(at, 1);
    if (row.size() != 2 * rules)
      bad(path, "the file records " + std::to_string(row.size() / 2) +
                    " insert rules, its scenario has " + std::to_string(rules));
    try {
      sim.restoreInsertions({row.begin(), row.begin() + std::ptrdiff_t(rules)},
                            {row.begin() + std::ptrdiff_t(rules), row.end()});
    } catch (const Error& e) {
      bad(path, e.what());
    }
  }
  h5::Group fr = f.openGroup("frames");
  const auto x = fr.openDataset("position").readRows<double>(at, 1);
  const auto v = fr.openDataset("velocity").readRows<double>(at, 1);
  const auto w = fr.openDataset("angular_velocity").readRows<double>(at, 1);
  const auto q = fr.openDataset("orientation").readRows<double>(at, 1);
  const auto force = cp.openDataset("force").readRows<double>(at, 1);
  const auto torque = cp.openDataset("torque").readRows<double>(at, 1);
  const auto x0 = cp.openDataset("reference_position").readRows<double>(at, 1);
  const auto counters = cp.openDataset("counters").readRows<double>(at, 1);

  std::vector<BodyId> removed;
  BodyStore& b = sim.bodies;
  for (std::size_t r = 0; r < ids.size(); ++r) {
    const Index k = sim.indexOf(ids[r]);
    if (k == kNoIndex && sim.pendingRow(ids[r]) != kNoIndex) continue; // not in yet
    if (k == kNoIndex || k >= b.size() || b.id[k] != ids[r])
      bad(path, "body id " + std::to_string(ids[r]) + " is not made by its scenario now");
    if (std::isnan(x[3 * r])) { // removed by the zone of interest before this frame
      removed.push_back(ids[r]);
      continue;
    }
    b.x[k] = row3(x, r);
    b.v[k] = row3(v, r);
    b.w[k] = row3(w, r);
    b.q[k] = Quat(q[4 * r], q[4 * r + 1], q[4 * r + 2], q[4 * r + 3]);
    b.f[k] = row3(force, r);
    b.t[k] = row3(torque, r);
    b.x0[k] = row3(x0, r);
  }

  h5::Group gs = cp.openGroup("groups");
  std::vector<GroupHistory> history(sim.groups.size());
  for (std::size_t g = 0; g < sim.groups.size(); ++g) {
    const std::string key = std::to_string(g);
    if (!gs.exists(key)) bad(path, "no history for interaction group " + key);
    h5::Group one = gs.openGroup(key);
    if (one.stringAttribute("name") != sim.groups[g].name)
      bad(path, "interaction group " + key + " is '" + one.stringAttribute("name") +
                    "' in the file, '" + sim.groups[g].name + "' in its scenario now");
    GroupHistory& h = history[g];
    h.width = std::size_t(one.attribute<std::uint64_t>("width"));
    const std::uint64_t off = one.openDataset("offset").readRows<std::uint64_t>(at, 1).at(0);
    const std::uint64_t cnt = one.openDataset("count").readRows<std::uint64_t>(at, 1).at(0);
    if (cnt > 0) {
      h.rows = one.openDataset("rows").readRows<double>(off, cnt);
      if (!sim.groups[g].bonded) h.keys = one.openDataset("keys").readRows<std::uint64_t>(off, cnt);
    }
  }
  RunCounters c;
  c.time = counters[0];
  c.step = std::uint64_t(counters[1]);
  c.dissipated = counters[2];
  c.exchanged = counters[3];
  c.rebuilds = std::uint64_t(counters[4]);
  c.removed = std::uint64_t(counters[5]);
  try {
    sim.restore(c, std::move(history), removed);
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    bad(path, e.what());
  }
  return at;
}

} // namespace vedo::host
