#include "fracas/interfaces/TraceWriter.hpp"

#include "fracas/Errors.hpp"
#include "fracas/output/AtomicFile.hpp"
#include "fracas/output/Hdf5Io.hpp"
#include "fracas/output/SnapshotLayout.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <utility>

namespace fracas::interfaces {
namespace {

constexpr const char* datasetNames[] = {"points",         "segments", "interface",  "weakening_time",
                                        "break_time",     "damage",   "damage_type"};

bool isIndexName(const std::string& name) {
  return !name.empty() && name.size() <= 18 &&
         std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isdigit(c); });
}

void writeSnapshot(const hdf5::Object& group, const std::vector<Trace>& traces) {
  const size_t n = traces.size();
  std::vector<double> points, weakening, broken, damage, type;
  std::vector<long long> segments, index;
  for (size_t k = 0; k < n; ++k) {
    const Trace& t = traces[k];
    points.insert(points.end(), {t.from[0], t.from[1], t.to[0], t.to[1]});
    segments.insert(segments.end(), {static_cast<long long>(2 * k), static_cast<long long>(2 * k + 1)});
    index.push_back(t.interface);
    weakening.push_back(t.weakeningTime);
    broken.push_back(t.breakTime);
    damage.push_back(t.damage);
    type.push_back(t.damageType);
  }
  const std::string m = "m", s = "s", one = "1";
  group.writeMatrix("points", points, 2 * n, 2).setAttribute("unit", m);
  group.writeMatrix("segments", segments, n, 2).setAttribute("unit", one);
  group.writeMatrix("interface", index, n, 1).setAttribute("unit", one);
  group.writeMatrix("weakening_time", weakening, n, 1).setAttribute("unit", s);
  group.writeMatrix("break_time", broken, n, 1).setAttribute("unit", s);
  group.writeMatrix("damage", damage, n, 1).setAttribute("unit", one);
  group.writeMatrix("damage_type", type, n, 1).setAttribute("unit", one);
}

// The root's datasets and attributes: those of the latest snapshot, so that a reader of the final state needs
// to know nothing of the series.
void pointRootAt(const hdf5::Object& root, const hdf5::Object& group, const TraceSnapshot& snapshot) {
  for (const char* name : datasetNames) {
    if (root.contains(name)) root.unlink(name);
    root.link(group.openDataset(name), name);
  }
  root.setAttribute("time", snapshot.time);
  root.setAttribute("step", static_cast<long long>(snapshot.step));
}

}  // namespace

TraceWriter::TraceWriter(std::string directory, long resumeAfterStep)
    : directory_(std::move(directory)), resumeAfterStep_(resumeAfterStep) {}

std::string TraceWriter::h5Path() const { return directory_ + "/traces.h5"; }
std::string TraceWriter::xdmfPath() const { return directory_ + "/traces.xmf"; }

void TraceWriter::startFile(const std::string& temporary) {
  hdf5::File h5(temporary, hdf5::File::Mode::Create);
  h5.root().createGroup("snapshots");
  h5.close();
}

// Copies the series so far to `temporary`, where the new snapshot is added; the first time after a restart also
// drops the snapshots the resumed run takes again.
void TraceWriter::continueFile(const std::string& temporary) {
  std::error_code error;
  std::filesystem::copy_file(h5Path(), temporary, std::filesystem::copy_options::overwrite_existing, error);
  if (error) throw RunError("cannot copy " + h5Path() + " to " + temporary + ": " + error.message());
  if (started_) return;
  hdf5::File h5(temporary, hdf5::File::Mode::ReadWrite);
  {
    const hdf5::Object snapshots = h5.root().openGroup("snapshots");
    for (const auto& name : snapshots.childNames()) {
      if (!isIndexName(name)) continue;
      const hdf5::Object group = snapshots.openGroup(name);
      const long step = static_cast<long>(group.int64Attribute("step"));
      if (step > resumeAfterStep_) {
        snapshots.unlink(name);
        continue;
      }
      snapshots_.push_back({std::stol(name), step, group.doubleAttribute("time"),
                            static_cast<long long>(group.openDataset("interface").shape().rows)});
    }
  }
  h5.close();
  std::sort(snapshots_.begin(), snapshots_.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
}

void TraceWriter::write(const std::vector<Trace>& traces, double time, long step) {
  const std::string temporary = h5Path() + ".writing";
  std::error_code error;
  const bool resumes = !started_ && resumeAfterStep_ >= 0 && std::filesystem::exists(h5Path(), error);
  if (started_ || resumes)
    continueFile(temporary);
  else
    startFile(temporary);
  started_ = true;

  const TraceSnapshot snapshot{snapshots_.empty() ? 0 : snapshots_.back().index + 1, step, time,
                               static_cast<long long>(traces.size())};
  {
    hdf5::File h5(temporary, hdf5::File::Mode::ReadWrite);
    {
      const hdf5::Object group = h5.root().openGroup("snapshots").createGroup(snapshotGroupName(snapshot.index));
      group.setAttribute("time", time);
      group.setAttribute("step", static_cast<long long>(step));
      writeSnapshot(group, traces);
      pointRootAt(h5.root(), group, snapshot);
    }
    h5.close();
  }
  renameDurably(temporary, h5Path());
  snapshots_.push_back(snapshot);
  writeFileAtomically(xdmfPath(), traceDocument("traces.h5", snapshots_));
}

}  // namespace fracas::interfaces
