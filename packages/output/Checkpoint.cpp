#include "output/Checkpoint.hpp"

#include "fracas/Errors.hpp"
#include "output/AtomicFile.hpp"
#include "output/CheckpointFiles.hpp"
#include "output/FieldTransfer.hpp"
#include "output/Hdf5Io.hpp"
#include "output/RunOnRoot.hpp"
#include "output/SnapshotLayout.hpp"

#include <Teuchos_CommHelpers.hpp>

#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace fracas {
namespace fs = std::filesystem;
namespace {

std::vector<const FieldEntry*> checkpointFields(const StateRegistry& registry) {
  std::vector<const FieldEntry*> fields;
  for (const auto& f : registry.fields())
    if (f.checkpoint) fields.push_back(&f);
  return fields;
}

std::string shapeText(long long rows, long long cols) { return std::to_string(rows) + " x " + std::to_string(cols); }

// Temporaries left by a run that was interrupted while writing a checkpoint.
void removeUnfinished(const fs::path& directory) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("checkpoint_", 0) == 0 && name.size() > 7 && name.compare(name.size() - 7, 7, ".h5.tmp") == 0)
      fs::remove(entry.path(), error);
  }
}

void removeAllButNewest(const fs::path& directory, int keep) {
  auto checkpoints = listCheckpoints(directory);
  for (size_t i = 0; i + keep < checkpoints.size(); ++i) {
    std::error_code error;
    fs::remove(checkpoints[i].path, error);
    if (error)
      std::cerr << "fracas: warning: could not remove the old checkpoint " << checkpoints[i].path.string() << ": "
                << error.message() << "\n";
  }
}

void writeFile(const std::string& path, const Discretization& disc, const std::vector<const FieldEntry*>& fields,
               const std::vector<std::vector<double>>& values, long step, double time) {
  hdf5::File file(path, hdf5::File::Mode::Create);
  {
    const hdf5::Object& root = file.root();
    root.setAttribute("step", static_cast<long long>(step));
    root.setAttribute("time", time);
    root.setAttribute("num_nodes", disc.numGlobalNodes());
    root.setAttribute("num_elements", disc.numGlobalElements());
    const hdf5::Object group = root.createGroup("fields");
    for (size_t f = 0; f < fields.size(); ++f) {
      const FieldEntry& field = *fields[f];
      const hdf5::Object dataset = group.writeMatrix(field.name, values[f], globalEntityCount(disc, field.location),
                                                     field.numComponents());
      dataset.setAttribute("location", locationName(field.location));
      dataset.setAttribute("components", field.components);
      dataset.setAttribute("unit", field.unit);
    }
  }
  file.close();
}

// Reads the checkpoint's fields on rank 0 after checking that they fit this mesh and registry.
std::vector<std::vector<double>> readFile(const std::string& path, const Discretization& disc,
                                          const std::vector<const FieldEntry*>& fields, CheckpointInfo& info) {
  hdf5::File file(path, hdf5::File::Mode::ReadOnly);
  std::vector<std::vector<double>> values;
  {
    const hdf5::Object& root = file.root();
    const long long nodes = root.int64Attribute("num_nodes"), elements = root.int64Attribute("num_elements");
    if (nodes != disc.numGlobalNodes() || elements != disc.numGlobalElements())
      throw InputError("checkpoint " + path + " was written for a different mesh (" + std::to_string(nodes) +
                       " nodes, " + std::to_string(elements) + " elements; this mesh has " +
                       std::to_string(disc.numGlobalNodes()) + " and " + std::to_string(disc.numGlobalElements()) +
                       ")");
    info.step = static_cast<long>(root.int64Attribute("step"));
    info.time = root.doubleAttribute("time");
    const hdf5::Object group = root.openGroup("fields");
    for (const FieldEntry* field : fields) {
      if (!group.contains(field->name))
        throw InputError("checkpoint " + path + " lacks the state field '" + field->name + "'");
      const hdf5::Object dataset = group.openDataset(field->name);
      const hdf5::Shape shape = dataset.shape();
      const long long rows = globalEntityCount(disc, field->location), cols = field->numComponents();
      const std::string location = dataset.stringAttribute("location");
      if (location != locationName(field->location) || static_cast<long long>(shape.rows) != rows ||
          static_cast<long long>(shape.cols) != cols)
        throw InputError("checkpoint " + path + " holds the state field '" + field->name + "' as " + location +
                         " values of shape " + shapeText(shape.rows, shape.cols) + ", but this run has " +
                         locationName(field->location) + " values of shape " + shapeText(rows, cols));
      values.push_back(dataset.readDoubles());
    }
  }
  file.close();
  return values;
}

}  // namespace

void writeCheckpoint(const std::string& checkpointDir, const Discretization& disc, const StateRegistry& registry,
                     long step, double time, int keep) {
  if (keep < 1) throw std::invalid_argument("writeCheckpoint: keep must be at least 1");
  if (step < 0) throw std::invalid_argument("writeCheckpoint: negative step");
  const auto fields = checkpointFields(registry);
  std::vector<std::vector<double>> values;
  for (const FieldEntry* field : fields) values.push_back(gatherFieldToRoot(disc, *field));

  runOnRoot(*disc.comm(), [&] {
    std::error_code error;
    fs::create_directories(checkpointDir, error);
    if (error) throw RunError("cannot create the checkpoint directory " + checkpointDir + ": " + error.message());
    removeUnfinished(checkpointDir);
    const std::string path = (fs::path(checkpointDir) / checkpointFileName(step)).string();
    const std::string temporary = path + ".tmp";
    try {
      writeFile(temporary, disc, fields, values, step, time);
      renameDurably(temporary, path);
    } catch (...) {
      fs::remove(temporary, error);
      throw;
    }
    removeAllButNewest(checkpointDir, keep);
  });
}

CheckpointInfo readLatestCheckpoint(const std::string& checkpointDir, const Discretization& disc,
                                    const StateRegistry& registry) {
  const auto fields = checkpointFields(registry);
  CheckpointInfo info{0, 0.0, ""};
  std::vector<std::vector<double>> values;
  runOnRoot(*disc.comm(), [&] {
    const auto checkpoints = listCheckpoints(checkpointDir);
    if (checkpoints.empty()) throw InputError("there is no checkpoint in " + checkpointDir);
    info.file = checkpoints.back().path.string();
    values = readFile(info.file, disc, fields, info);
  });
  Teuchos::broadcast(*disc.comm(), 0, &info.step);
  Teuchos::broadcast(*disc.comm(), 0, &info.time);
  broadcastFromRoot(*disc.comm(), info.file);
  if (disc.rank() != 0) values.assign(fields.size(), {});
  for (size_t f = 0; f < fields.size(); ++f) restoreFieldFromRoot(disc, *fields[f], values[f]);
  return info;
}

}  // namespace fracas
