#include "fracas/faults/FaultRecorder.hpp"

#include "fracas/Errors.hpp"

#include <hdf5.h>

#include <filesystem>

namespace fracas::faults {

namespace {

const char* const seriesNames[] = {"slip", "slip_rate", "shear_traction", "normal_traction"};

void check(herr_t status, const std::string& what, const std::string& file) {
  if (status < 0) throw RunError("HDF5 failed to " + what + " in " + file);
}

hid_t checkId(hid_t id, const std::string& what, const std::string& file) {
  if (id < 0) throw RunError("HDF5 failed to " + what + " in " + file);
  return id;
}

// A dataset of `cols` columns that grows by rows.
void createSeries(hid_t group, const char* name, hsize_t cols, const std::string& file) {
  const int rank = cols > 0 ? 2 : 1;
  hsize_t dims[2] = {0, cols}, maxDims[2] = {H5S_UNLIMITED, cols}, chunk[2] = {16, cols > 0 ? cols : 1};
  if (rank == 1) chunk[0] = 256;
  const hid_t space = checkId(H5Screate_simple(rank, dims, maxDims), "create a dataspace", file);
  const hid_t properties = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(properties, rank, chunk);
  const hid_t set = checkId(H5Dcreate2(group, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, properties, H5P_DEFAULT),
                            std::string("create ") + name, file);
  H5Dclose(set);
  H5Pclose(properties);
  H5Sclose(space);
}

// Appends one row (or one value for 1-D) to a growing dataset.
void appendRow(hid_t group, const char* name, const double* values, hsize_t cols, const std::string& file) {
  const hid_t set = checkId(H5Dopen2(group, name, H5P_DEFAULT), std::string("open ") + name, file);
  hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 0};
  const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
  H5Sclose(space);
  hsize_t grown[2] = {dims[0] + 1, cols};
  check(H5Dset_extent(set, grown), std::string("extend ") + name, file);
  space = H5Dget_space(set);
  hsize_t start[2] = {dims[0], 0}, count[2] = {1, cols};
  H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr);
  const hid_t memory = H5Screate_simple(rank, count, nullptr);
  check(H5Dwrite(set, H5T_NATIVE_DOUBLE, memory, space, H5P_DEFAULT, values), std::string("write ") + name, file);
  H5Sclose(memory);
  H5Sclose(space);
  H5Dclose(set);
}

void truncateRows(hid_t group, const char* name, hsize_t rows, hsize_t cols, const std::string& file) {
  const hid_t set = checkId(H5Dopen2(group, name, H5P_DEFAULT), std::string("open ") + name, file);
  hsize_t dims[2] = {rows, cols};
  check(H5Dset_extent(set, dims), std::string("truncate ") + name, file);
  H5Dclose(set);
}

void writeFixed(hid_t group, const char* name, const std::vector<double>& values, hsize_t rows, hsize_t cols,
                const std::string& file) {
  if (H5Lexists(group, name, H5P_DEFAULT) > 0) H5Ldelete(group, name, H5P_DEFAULT);
  const int rank = cols > 0 ? 2 : 1;
  hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(rank, dims, nullptr);
  const hid_t set = checkId(H5Dcreate2(group, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                            std::string("create ") + name, file);
  check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), std::string("write ") + name,
        file);
  H5Dclose(set);
  H5Sclose(space);
}

hid_t openFile(const std::string& file) {
  const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_file_locking(access, false, true);  // a reader (ParaView, h5py) must not stop the run
  hid_t id = std::filesystem::exists(file) ? H5Fopen(file.c_str(), H5F_ACC_RDWR, access)
                                           : H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
  H5Pclose(access);
  return checkId(id, "open the file", file);
}

}  // namespace

FaultRecorder::FaultRecorder(const std::string& file, const std::string& fault, const std::vector<FaultNode>& nodes,
                             double ruptureThreshold, long resumeAfterStep)
    : file_(file), group_(fault), numNodes_(nodes.size()) {
  const hid_t f = openFile(file_);
  const hsize_t n = numNodes_;
  if (resumeAfterStep < 0 || H5Lexists(f, group_.c_str(), H5P_DEFAULT) <= 0) {
    if (H5Lexists(f, group_.c_str(), H5P_DEFAULT) > 0) H5Ldelete(f, group_.c_str(), H5P_DEFAULT);
    const hid_t g = checkId(H5Gcreate2(f, group_.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create group", file_);
    std::vector<double> xyz;
    for (const auto& node : nodes) xyz.insert(xyz.end(), {node.position[0], node.position[1], node.along});
    writeFixed(g, "nodes", xyz, n, 3, file_);
    createSeries(g, "time", 0, file_);
    createSeries(g, "step", 0, file_);
    for (const char* name : seriesNames) createSeries(g, name, n, file_);
    const hid_t scalar = H5Screate(H5S_SCALAR);
    const hid_t attribute = H5Acreate2(g, "rupture_threshold", H5T_NATIVE_DOUBLE, scalar, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attribute, H5T_NATIVE_DOUBLE, &ruptureThreshold);
    H5Aclose(attribute);
    H5Sclose(scalar);
    H5Gclose(g);
  } else {
    // Keep the records up to the restart step.
    const hid_t g = checkId(H5Gopen2(f, group_.c_str(), H5P_DEFAULT), "open group", file_);
    const hid_t set = H5Dopen2(g, "step", H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    hsize_t rows = 0;
    H5Sget_simple_extent_dims(space, &rows, nullptr);
    std::vector<double> steps(rows);
    if (rows) H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, steps.data());
    H5Sclose(space);
    H5Dclose(set);
    hsize_t keep = 0;
    while (keep < rows && steps[keep] <= resumeAfterStep) ++keep;
    truncateRows(g, "time", keep, 0, file_);
    truncateRows(g, "step", keep, 0, file_);
    for (const char* name : seriesNames) truncateRows(g, name, keep, n, file_);
    H5Gclose(g);
  }
  H5Fclose(f);
}

void FaultRecorder::append(long step, double time, const std::vector<double>& values,
                           const std::vector<double>& ruptureTime) {
  const hid_t f = openFile(file_);
  const hid_t g = checkId(H5Gopen2(f, group_.c_str(), H5P_DEFAULT), "open group", file_);
  const double stepValue = static_cast<double>(step);
  appendRow(g, "time", &time, 0, file_);
  appendRow(g, "step", &stepValue, 0, file_);
  std::vector<double> column(numNodes_);
  for (int c = 0; c < 4; ++c) {
    for (size_t i = 0; i < numNodes_; ++i) column[i] = values[4 * i + c];
    appendRow(g, seriesNames[c], column.data(), numNodes_, file_);
  }
  writeFixed(g, "rupture_time", ruptureTime, numNodes_, 0, file_);
  H5Gclose(g);
  H5Fclose(f);
}

}  // namespace fracas::faults
