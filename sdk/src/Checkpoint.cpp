// Checkpoints: what a run needs, besides the body arrays, to continue bit for
// bit: the contact history by body ids, and the counters. The neighbour lists
// and the body order are not saved: with checkpointing on, the round after
// every output step rebuilds and re-sorts them from positions and ids alone,
// in the run that writes the checkpoint as in the run restored from it.
#include "vedo/Error.hpp"
#include "vedo/Simulation.hpp"

#include <unordered_set>

namespace vedo {

std::vector<GroupHistory> Simulation::history() const {
  std::vector<GroupHistory> out(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const InteractionGroup& G = groups[g];
    if (G.stateSize == 0) continue;
    if (!G.bonded) {
      out[g] = collectHistory(g);
      continue;
    }
    // Bonds keep their slots in bondIds order across rebuilds.
    const std::size_t mp = G.maxPoints, block = mp * G.stateSize;
    GroupHistory& h = out[g];
    h.width = G.historyWidth();
    h.rows.reserve(G.bondIds.size() * h.width);
    for (std::size_t p = 0; p < G.bondIds.size(); ++p) {
      h.rows.insert(h.rows.end(), G.state.begin() + std::ptrdiff_t(p * block),
                    G.state.begin() + std::ptrdiff_t((p + 1) * block));
      for (std::size_t m = 0; m < mp; ++m) h.rows.push_back(G.live[p * mp + m]);
    }
  }
  return out;
}

RunCounters Simulation::counters() const {
  return {t_, step_, dissipated_, exchanged_, broad_.rebuilds(), removed_};
}

void Simulation::restore(const RunCounters& c, std::vector<GroupHistory> history,
                         const std::vector<BodyId>& removed) {
  if (history.size() != groups.size())
    throw Error("checkpoint: " + std::to_string(history.size()) +
                " interaction groups in the file, the scenario has " +
                std::to_string(groups.size()));
  if (!removed.empty()) {
    const std::unordered_set<BodyId> gone(removed.begin(), removed.end());
    std::vector<Index> keep;
    for (std::size_t k = 0; k < bodies.size(); ++k)
      if (!gone.count(bodies.id[k])) keep.push_back(Index(k));
    keepBodies(keep);
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    InteractionGroup& G = groups[g];
    GroupHistory& h = history[g];
    const std::size_t mp = G.maxPoints, block = mp * G.stateSize;
    if (G.stateSize == 0) continue;
    const std::size_t rows = G.bonded ? G.bondIds.size() : h.keys.size();
    if (h.width != G.historyWidth() || h.rows.size() != rows * h.width)
      throw Error("checkpoint: the contact history of group '" + G.name +
                  "' does not fit its law (" + std::to_string(h.width) + " values per pair, the " +
                  "law keeps " + std::to_string(G.historyWidth()) + ")");
    if (!G.bonded) continue; // searched groups: carried by the next rebuild
    G.state.assign(G.bondIds.size() * block, 0.0);
    G.live.assign(G.bondIds.size() * mp, 0);
    for (std::size_t p = 0; p < G.bondIds.size(); ++p) {
      std::copy(h.rows.begin() + std::ptrdiff_t(p * h.width),
                h.rows.begin() + std::ptrdiff_t(p * h.width + block),
                G.state.begin() + std::ptrdiff_t(p * block));
      for (std::size_t m = 0; m < mp; ++m)
        G.live[p * mp + m] = std::uint8_t(h.rows[p * h.width + block + m]);
    }
  }
  t_ = c.time;
  step_ = c.step;
  dissipated_ = c.dissipated;
  exchanged_ = c.exchanged;
  broad_.setRebuilds(c.rebuilds);
  removed_ = c.removed;
  // Searched groups' pairs refer to the order before; the next round's
  // rebuild (a checkpoint step's) remakes them and takes this history.
  for (InteractionGroup& G : groups)
    if (!G.bonded) {
      G.pairs.clear();
      G.state.clear();
      G.live.clear();
    }
  pendingHistory_ = std::move(history);
}

} // namespace vedo
