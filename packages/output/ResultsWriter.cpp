#include "fracas/output/ResultsWriter.hpp"

#include "fracas/Errors.hpp"
#include "fracas/output/AtomicFile.hpp"
#include "fracas/output/FieldTransfer.hpp"
#include "fracas/output/Hdf5Io.hpp"
#include "fracas/output/RunOnRoot.hpp"
#include "fracas/output/XdmfDocument.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

namespace fracas {
namespace {

std::vector<const FieldEntry*> outputFields(const StateRegistry& registry, const std::vector<std::string>& names) {
  std::vector<const FieldEntry*> fields;
  std::set<std::string> seen;
  for (const auto& name : names) {
    const FieldEntry* field = registry.find(name);
    if (!field || !field->output) {
      std::string available;
      for (const auto& n : registry.outputNames()) available += (available.empty() ? "" : ", ") + n;
      throw InputError("'" + name + "' is not an output field; the output fields are: " +
                       (available.empty() ? "(none)" : available));
    }
    if (!seen.insert(name).second) throw InputError("output field '" + name + "' is listed twice");
    fields.push_back(field);
  }
  return fields;
}

SnapshotField describe(const FieldEntry& field) { return {field.name, field.location, field.components}; }

// A vector (x, y) with z = 0, so that ParaView sees a 3-component vector.
std::vector<double> paddedToThree(const std::vector<double>& xy) {
  std::vector<double> xyz(xy.size() / 2 * 3, 0.0);
  for (size_t i = 0; i < xy.size() / 2; ++i) {
    xyz[3 * i] = xy[2 * i];
    xyz[3 * i + 1] = xy[2 * i + 1];
  }
  return xyz;
}

// Column c of a rows x ncomp matrix.
std::vector<double> column(const std::vector<double>& values, size_t ncomp, size_t c) {
  std::vector<double> result(values.size() / ncomp);
  for (size_t i = 0; i < result.size(); ++i) result[i] = values[i * ncomp + c];
  return result;
}

// The shapes ParaView reads (see XdmfDocument.cpp), in the snapshot's paraview/ group.
void writeParaviewCopies(const hdf5::Object& snapshot, const SnapshotField& field, const std::vector<double>& values,
                         hsize_t rows, const std::string& unit) {
  if (!isPlanarVector(field) && !isSplitIntoComponents(field)) return;
  const hdf5::Object copies =
      snapshot.contains("paraview") ? snapshot.openGroup("paraview") : snapshot.createGroup("paraview");
  if (isPlanarVector(field)) {
    copies.writeMatrix(field.name, paddedToThree(values), rows, 3).setAttribute("unit", unit);
    return;
  }
  for (size_t c = 0; c < field.components.size(); ++c)
    copies.writeMatrix(componentName(field, static_cast<int>(c)), column(values, field.components.size(), c), rows, 1)
        .setAttribute("unit", unit);
}

bool isIndexName(const std::string& name) {
  return !name.empty() && name.size() <= 18 &&
         std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isdigit(c); });
}

// What an existing snapshot group holds, read back from its attributes.
SnapshotRecord readRecord(const hdf5::Object& group, long index) {
  SnapshotRecord record;
  record.index = index;
  record.step = static_cast<long>(group.int64Attribute("step"));
  record.time = group.doubleAttribute("time");
  for (const auto& name : group.childNames()) {
    if (group.childIsGroup(name)) continue;  // the paraview/ copies
    const hdf5::Object dataset = group.openDataset(name);
    record.fields.push_back({name, locationFromName(dataset.stringAttribute("location")),
                             dataset.stringListAttribute("components")});
  }
  return record;
}

}  // namespace

ResultsWriter::ResultsWriter(const Discretization& disc, const StateRegistry& registry, const std::string& workPath,
                             const std::vector<std::string>& fieldNames, long resumeAfterStep)
    : disc_(disc), fields_(outputFields(registry, fieldNames)), workPath_(workPath), blends_(fields_.size()) {
  if (resumeAfterStep < 0) {
    runOnRoot(*disc.comm(), [&] { createFile(); });
  } else {
    runOnRoot(*disc.comm(), [&] { resumeFile(resumeAfterStep); });
    Teuchos::broadcast(*disc.comm(), 0, &nextIndex_);
  }
}

std::string ResultsWriter::h5Path() const { return workPath_ + "/" + resultsFileName; }
std::string ResultsWriter::xdmfPath() const { return workPath_ + "/" + resultsDescriptionName; }

void ResultsWriter::createFile() const {
  std::vector<double> coordinates;
  for (const auto& p : disc_.rootNodes()) coordinates.insert(coordinates.end(), p.begin(), p.end());
  std::vector<long long> triangles;
  for (const auto& t : disc_.rootTriangles()) triangles.insert(triangles.end(), t.begin(), t.end());

  hdf5::File file(h5Path(), hdf5::File::Mode::Create);
  {
    const hdf5::Object mesh = file.root().createGroup("mesh");
    mesh.writeMatrix("coordinates", coordinates, disc_.rootNodes().size(), 2).setAttribute("unit", std::string("m"));
    mesh.writeMatrix("triangles", triangles, disc_.rootTriangles().size(), 3).setAttribute("unit", std::string("1"));
    file.root().createGroup("snapshots");
  }
  file.close();
  std::error_code ignored;
  std::filesystem::remove(xdmfPath(), ignored);  // a description of older snapshots would be wrong now
}

void ResultsWriter::resumeFile(long resumeAfterStep) {
  std::error_code error;
  if (!std::filesystem::exists(h5Path(), error))
    throw InputError("cannot resume the results: " + h5Path() + " does not exist");
  hdf5::File file(h5Path(), hdf5::File::Mode::ReadWrite);
  {
    const hdf5::Object mesh = file.root().openGroup("mesh");
    const hdf5::Shape nodes = mesh.openDataset("coordinates").shape();
    const hdf5::Shape triangles = mesh.openDataset("triangles").shape();
    if (static_cast<long long>(nodes.rows) != disc_.numGlobalNodes() ||
        static_cast<long long>(triangles.rows) != disc_.numGlobalElements())
      throw InputError(h5Path() + " was written for a different mesh (" + std::to_string(nodes.rows) + " nodes, " +
                       std::to_string(triangles.rows) + " triangles; this mesh has " +
                       std::to_string(disc_.numGlobalNodes()) + " and " +
                       std::to_string(disc_.numGlobalElements()) + ")");

    const hdf5::Object snapshots = file.root().openGroup("snapshots");
    for (const auto& name : snapshots.childNames()) {
      if (!isIndexName(name)) continue;
      const hdf5::Object group = snapshots.openGroup(name);
      if (group.int64Attribute("step") > resumeAfterStep)
        snapshots.unlink(name);  // taken again by the resumed run
      else
        snapshots_.push_back(readRecord(group, std::stol(name)));
    }
  }
  file.close();
  std::sort(snapshots_.begin(), snapshots_.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
  nextIndex_ = snapshots_.empty() ? 0 : snapshots_.back().index + 1;
  writeDescription();
}

void ResultsWriter::keepForBlend() {
  for (size_t f = 0; f < fields_.size(); ++f) blends_[f].keep(gatherFieldToRoot(disc_, *fields_[f]));
}

void ResultsWriter::writeSnapshot(long step, double time, double weight) {
  std::vector<std::vector<double>> values;
  for (size_t f = 0; f < fields_.size(); ++f) values.push_back(blends_[f].blend(gatherFieldToRoot(disc_, *fields_[f]), weight));

  runOnRoot(*disc_.comm(), [&] {
    SnapshotRecord record{nextIndex_, step, time, {}};
    hdf5::File file(h5Path(), hdf5::File::Mode::ReadWrite);
    {
      const hdf5::Object group =
          file.root().openGroup("snapshots").createGroup(snapshotGroupName(record.index));
      group.setAttribute("step", static_cast<long long>(step));
      group.setAttribute("time", time);
      for (size_t f = 0; f < fields_.size(); ++f) {
        const FieldEntry& field = *fields_[f];
        const hsize_t rows = globalEntityCount(disc_, field.location), ncomp = field.numComponents();
        const hdf5::Object dataset = group.writeMatrix(field.name, values[f], rows, ncomp);
        dataset.setAttribute("unit", field.unit);
        dataset.setAttribute("components", field.components);
        dataset.setAttribute("location", locationName(field.location));
        record.fields.push_back(describe(field));
        writeParaviewCopies(group, record.fields.back(), values[f], rows, field.unit);
      }
    }
    file.close();
    snapshots_.push_back(std::move(record));
    writeDescription();
  });
  ++nextIndex_;
}

void ResultsWriter::writeDescription() const {
  if (snapshots_.empty()) {
    std::error_code ignored;
    std::filesystem::remove(xdmfPath(), ignored);
    return;
  }
  writeFileAtomically(xdmfPath(), xdmfDocument(resultsFileName, disc_.numGlobalNodes(), disc_.numGlobalElements(),
                                               snapshots_));
}

}  // namespace fracas
